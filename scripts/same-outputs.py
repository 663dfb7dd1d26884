#!/usr/bin/env python3
"""Checks that two lblcheck builds write the same outputs on the paper scenario.

A refactoring must not change behaviour: this runs the sweep, fuzz and demo
jobs with each build and compares every file they write, byte for byte, after
blanking the fields that measure time (latency, elapsed and found-after
seconds), which differ from run to run of one build.

Usage: scripts/same-outputs.py OLD_BIN_DIR NEW_BIN_DIR [--work DIR]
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


def blank_json(value):
    if isinstance(value, dict):
        return {k: ("T" if TIMING_KEY.search(k) else blank_json(v)) for k, v in value.items()}
    if isinstance(value, list):
        return [blank_json(v) for v in value]
    return value


def normalised(path, root):
    with open(path, "rb") as f:
        # Outputs name their own folder; the two builds write to different ones.
        data = f.read().replace(root.encode(), b"ROOT")
    if path.endswith(".json"):
        try:
            return json.dumps(blank_json(json.loads(data)), indent=1, sort_keys=False).encode()
        except ValueError:
            return data
    if path.endswith((".html", ".xml", ".txt", ".csv", ".yaml", ".md")):
        text = data.decode("utf-8", "replace")
        for pattern, replacement in TIMING_TEXT:
            text = pattern.sub(replacement, text)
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
    for rel in sorted(old_files ^ new_files):
        problems.append(f"{rel}: only {'before' if rel in old_files else 'after'}")
    compared = 0
    for rel in sorted(old_files & new_files):
        a = normalised(os.path.join(old_root, rel), old_root)
        b = normalised(os.path.join(new_root, rel), new_root)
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
    print("same-outputs: identical apart from timing fields" if not problems else
          f"same-outputs: {sum(1 for p in problems if not p.startswith('    '))} differences")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
