#!/usr/bin/env python3
"""Checks that two lblcheck builds write the same outputs on the paper scenario.

A refactoring must not change behaviour: this runs the sweep, fuzz and demo
jobs with each build and compares every file they write, byte for byte, after
blanking the fields that measure time (latency, elapsed and found-after
seconds), which differ from run to run of one build, and the provenance
fields that name the run rather than its results (lblcheck_version,
command_line, date_utc: in summary.json and CSV sidecars under "provenance",
in junit.xml as <property> elements). The provenance's scenario fingerprint
and estimator name and version are compared: they follow from the inputs.

--pre-provenance compares against a build that wrote no provenance and put
CSV metadata in leading '#' lines: it drops the provenance objects and
properties, the FILE.csv.json sidecars and leading '#' lines of CSV files
from both sides, so that what remains is every result the two builds share.

Usage: scripts/same-outputs.py OLD_BIN_DIR NEW_BIN_DIR [--work DIR] [--pre-provenance]
Each BIN_DIR holds `lblcheck` and `lblcheck-plugin-host` (for example
build/cli and build/transport copied together, or a build tree).
Exit 0 when every output agrees, 1 with the differing files listed.
"""
import argparse
import difflib
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

# The jobs whose outputs must not change; each runs in its own folder.
JOBS = {
    "sweep": ["sweep", "-o", "{out}"],
    "sweep-image": ["sweep", "--times", "image", "--trigger", "0.005", "-o", "{out}"],
    "fuzz": ["fuzz", "--estimator", "builtin:paper-like", "--seed", "7",
             "--max-cases", "300", "-o", "{out}"],
    "fuzz-reference": ["fuzz", "--estimator", "builtin:reference", "--seed", "3",
                       "--max-cases", "200", "-o", "{out}"],
    "demo": ["demo", "-o", "{out}"],
}

TIMING_KEY = re.compile(r"(latency|elapsed|found_after|wall|_per_s$|resident)")
# The provenance fields that differ between runs (date, command line) and
# builds (version) of one experiment.
RUN_FIELDS = ("lblcheck_version", "command_line", "date_utc")
PROVENANCE_FIELDS = RUN_FIELDS + ("scenario_fingerprint", "estimator_name", "estimator_version")
RUN_PROPERTY = re.compile(r'(<property name="(?:%s)" value=")[^"]*(")' % "|".join(RUN_FIELDS))
PROVENANCE_PROPERTY = re.compile(
    r'\n *<property name="(?:%s)" value="[^"]*"/>' % "|".join(PROVENANCE_FIELDS))
EMPTY_PROPERTIES = re.compile(r"\n *<properties>\n *</properties>")
TIMING_TEXT = [
    # Latency figures in page tables and JUnit system-out.
    (re.compile(r"(<td>latency_[a-z0-9_]+</td><td>)[^<]*"), r"\1T"),
    (re.compile(r"[0-9.e+-]+ ms median, [0-9.e+-]+ ms p99, [0-9.e+-]+ ms max"), "T ms"),
    (re.compile(r"cases in [0-9.e+-]+ s"), "cases in T s"),
    (re.compile(r'(time=")[0-9.e+-]+(")'), r"\1T\2"),
    (re.compile(r"(found after )[0-9.e+-]+( s)"), r"\1T\2"),
]


def find_binary(bin_dir, name):
    for candidate in (os.path.join(bin_dir, name),
                      os.path.join(bin_dir, "cli", name),
                      os.path.join(bin_dir, "transport", name)):
        if os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return candidate
    sys.exit(f"same-outputs: no executable {name} in {bin_dir} (nor its cli/ or transport/)")


def blank_provenance(record, drop):
    if drop or not isinstance(record, dict):
        return None
    return {k: ("P" if k in RUN_FIELDS else v) for k, v in record.items()}


def blank_json(value, drop_provenance=False):
    if isinstance(value, dict):
        out = {}
        for k, v in value.items():
            if k == "provenance":
                v = blank_provenance(v, drop_provenance)
                if v is not None:
                    out[k] = v
            elif TIMING_KEY.search(k):
                out[k] = "T"
            else:
                out[k] = blank_json(v, drop_provenance)
        return out
    if isinstance(value, list):
        return [blank_json(v, drop_provenance) for v in value]
    return value


def normalised(path, root, drop_provenance=False):
    with open(path, "rb") as f:
        # Outputs name their own folder; the two builds write to different ones.
        data = f.read().replace(root.encode(), b"ROOT")
    if path.endswith(".json"):
        try:
            return json.dumps(blank_json(json.loads(data), drop_provenance), indent=1,
                              sort_keys=False).encode()
        except ValueError:
            return data
    if path.endswith((".html", ".xml", ".txt", ".csv", ".yaml", ".md")):
        text = data.decode("utf-8", "replace")
        for pattern, replacement in TIMING_TEXT:
            text = pattern.sub(replacement, text)
        if path.endswith(".xml"):
            if drop_provenance:
                text = EMPTY_PROPERTIES.sub("", PROVENANCE_PROPERTY.sub("", text))
            else:
                text = RUN_PROPERTY.sub(r"\1P\2", text)
        if path.endswith(".csv") and drop_provenance:
            lines = text.split("\n")
            while lines and lines[0].startswith("#"):
                lines.pop(0)
            text = "\n".join(lines)
        return text.encode()
    return data


def run_jobs(bin_dir, root):
    lblcheck = find_binary(bin_dir, "lblcheck")
    env = dict(os.environ, LBLCHECK_PLUGIN_HOST=find_binary(bin_dir, "lblcheck-plugin-host"))
    codes = {}
    for name, args in JOBS.items():
        out = os.path.join(root, name)
        cmd = [lblcheck] + [a.format(out=out) for a in args]
        done = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        codes[name] = done.returncode
    return codes


def files_under(root):
    found = set()
    for base, _, names in os.walk(root):
        for n in names:
            found.add(os.path.relpath(os.path.join(base, n), root))
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("old_bin_dir")
    parser.add_argument("new_bin_dir")
    parser.add_argument("--work", help="folder for the outputs (default: a temporary one, removed)")
    parser.add_argument("--show", type=int, default=5, help="diff lines shown per differing file")
    parser.add_argument("--pre-provenance", action="store_true",
                        help="OLD_BIN_DIR predates provenance and CSV sidecars: drop them "
                             "(and leading '#' CSV lines) from both sides before comparing")
    args = parser.parse_args()
    work = args.work or tempfile.mkdtemp(prefix="same-outputs-")
    old_root, new_root = os.path.join(work, "old"), os.path.join(work, "new")
    for r in (old_root, new_root):
        shutil.rmtree(r, ignore_errors=True)
        os.makedirs(r)
    old_codes, new_codes = run_jobs(args.old_bin_dir, old_root), run_jobs(args.new_bin_dir, new_root)
    problems = []
    for job in JOBS:
        if old_codes[job] != new_codes[job]:
            problems.append(f"{job}: exit code {old_codes[job]} before, {new_codes[job]} after")
    old_files, new_files = files_under(old_root), files_under(new_root)
    if args.pre_provenance:
        old_files = {f for f in old_files if not f.endswith(".csv.json")}
        new_files = {f for f in new_files if not f.endswith(".csv.json")}
    for rel in sorted(old_files ^ new_files):
        problems.append(f"{rel}: only {'before' if rel in old_files else 'after'}")
    compared = 0
    for rel in sorted(old_files & new_files):
        a = normalised(os.path.join(old_root, rel), old_root, args.pre_provenance)
        b = normalised(os.path.join(new_root, rel), new_root, args.pre_provenance)
        compared += 1
        if a != b:
            problems.append(f"{rel}: differs")
            if not rel.endswith(".png"):
                diff = difflib.unified_diff(a.decode("utf-8", "replace").splitlines(),
                                            b.decode("utf-8", "replace").splitlines(), lineterm="", n=0)
                for line in list(diff)[2:2 + args.show]:
                    problems.append("    " + line[:200])
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)
    print(f"same-outputs: {len(JOBS)} jobs, {compared} files compared "
          f"(exit codes {sorted(set(new_codes.values()))})")
    for p in problems:
        print("  " + p)
    print("same-outputs: identical apart from timing and run provenance fields" if not problems else
          f"same-outputs: {sum(1 for p in problems if not p.startswith('    '))} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
