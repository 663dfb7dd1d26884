#!/usr/bin/env python3
"""Reads the files lblcheck writes as a user's own tools would.

Runs the subcommands that write CSV files, summary.json and junit.xml on the
paper scenario, then:
- every CSV under the work folder: its first line is the header (no '#'
  lines), csv.DictReader gives exactly the expected columns and some rows,
  and pandas.read_csv (with --pandas) reads it with the same columns;
- every CSV sidecar and every summary.json, diff.json and junit.xml carries
  the provenance (lblcheck version from the build, never "unknown"; the
  command line; an ISO 8601 UTC date; the scenario fingerprint; the
  estimator's name and version where there is an estimator and a scenario);
- two identical sweeps compare as the same (`lblcheck diff` exit 0) though
  their provenance dates and command lines differ.

Usage: check_user_files.py LBLCHECK WORK_DIR [--pandas]
Exit 0 when every check holds, 1 with the failures listed.
"""
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET

PROVENANCE_KEYS = ("lblcheck_version", "command_line", "date_utc", "scenario_fingerprint",
                   "estimator_name", "estimator_version")
ISO_UTC = re.compile(r"^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ$")
FINGERPRINT = re.compile(r"^fnv1a64:[0-9a-f]{16}$")

# Columns of every CSV a run below writes, by file name. A CSV not listed
# here is a failure: a new writer must say what its columns are.
COLUMNS = {
    "cells.csv": "x_m,y_m,verdict,attribution,est_x_m,est_y_m,err_m,oracle_err_m,hdop,level,ix,iy",
    "pings.csv": "t_s,true_x_m,true_y_m,fix_valid,fix_x_m,fix_y_m,twtt_1_s,twtt_2_s,twtt_3_s,"
                 "twtt_4_s,fix_kind",
    "table.csv": "x_m,y_m,beacon,time_s,arrival",
    "interp_error.csv": "x_m,y_m,beacon,error_s,error_m",
    "trigger_study.csv": "level,beacon,direct_fraction,later_fraction,none_fraction,"
                         "max_range_error_m,mean_range_error_m",
    "signal.csv": "time_s,voltage",
    "model_std.csv": "receiver,beacon,x_m,y_m,range_m,std,std_rel",
    "results.csv": "line,t_s,replies,depth_m,heading_deg,speed_mps,est_status,est_flags,est_x_m,"
                   "est_y_m,est_z_m,oracle_status,oracle_class,oracle_x_m,oracle_y_m,"
                   "oracle_outlier,oracle_rms_all_m,est_minus_oracle_m,truth_x_m,truth_y_m,"
                   "est_error_m,oracle_error_m,tolerance_m,verdict,attribution,residual_B1_m,"
                   "residual_B2_m,residual_B3_m,residual_B4_m",
}
# CSVs whose metadata is in a sidecar FILE.csv.json (the others' is in the
# summary.json beside them, or they have none).
WITH_SIDECAR = {"pings.csv", "table.csv", "interp_error.csv", "trigger_study.csv", "signal.csv"}

failures = []


def fail(message):
    failures.append(message)


def run(lblcheck, args, allowed=(0,)):
    done = subprocess.run([lblcheck] + args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          text=True)
    if done.returncode not in allowed:
        fail(f"lblcheck {' '.join(args)}: exit {done.returncode}\n{done.stdout[-2000:]}")
    return done.returncode


def check_provenance(record, where, subcommand, scenario=True, estimator=True):
    if not isinstance(record, dict):
        fail(f"{where}: no provenance object")
        return
    for key in PROVENANCE_KEYS:
        if key not in record:
            fail(f"{where}: provenance lacks '{key}'")
    version = record.get("lblcheck_version", "")
    if not version or version == "unknown":
        fail(f"{where}: lblcheck_version is '{version}'")
    if not ISO_UTC.match(record.get("date_utc", "")):
        fail(f"{where}: date_utc '{record.get('date_utc')}' is not ISO 8601 UTC")
    if f" {subcommand} " not in f" {record.get('command_line', '')} ":
        fail(f"{where}: command_line '{record.get('command_line')}' lacks '{subcommand}'")
    if scenario and not FINGERPRINT.match(record.get("scenario_fingerprint", "")):
        fail(f"{where}: scenario_fingerprint '{record.get('scenario_fingerprint')}'")
    if estimator and not record.get("estimator_name"):
        fail(f"{where}: estimator_name empty")
    if estimator and not record.get("estimator_version"):
        fail(f"{where}: estimator_version empty")


def check_json(path, subcommand, **expect):
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"{path}: {e}")
        return None
    check_provenance(data.get("provenance"), path, subcommand, **expect)
    return data


def check_junit(path, subcommand, **expect):
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        fail(f"{path}: {e}")
        return
    suites = root.findall("testsuite")
    if not suites:
        fail(f"{path}: no <testsuite>")
    for suite in suites:
        props = {p.get("name"): p.get("value") for p in suite.findall("properties/property")}
        check_provenance(props, f"{path} suite {suite.get('name')}", subcommand, **expect)


def check_csv(path, use_pandas):
    name = os.path.basename(path)
    expected = COLUMNS.get(name)
    if expected is None:
        fail(f"{path}: a CSV this test does not know: add its columns to COLUMNS")
        return
    with open(path, newline="") as f:
        first = f.readline().rstrip("\r\n")
    if first != expected:
        fail(f"{path}: first line '{first[:120]}' is not the header '{expected}'")
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = list(reader)
        if reader.fieldnames != expected.split(","):
            fail(f"{path}: csv.DictReader columns {reader.fieldnames}")
    if not rows:
        fail(f"{path}: no rows")
    if any(None in r for r in rows):
        fail(f"{path}: a row with more fields than the header")
    if use_pandas:
        import pandas
        frame = pandas.read_csv(path)
        if list(frame.columns) != expected.split(","):
            fail(f"{path}: pandas columns {list(frame.columns)}")
        if len(frame) != len(rows):
            fail(f"{path}: pandas read {len(frame)} rows, csv {len(rows)}")
    sidecar = path + ".json"
    if name in WITH_SIDECAR:
        if not os.path.isfile(sidecar):
            fail(f"{path}: no sidecar {sidecar}")
    elif os.path.exists(sidecar):
        fail(f"{path}: unexpected sidecar")
    return len(rows)


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    lblcheck, work = sys.argv[1], sys.argv[2]
    use_pandas = "--pandas" in sys.argv[3:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    w = lambda *p: os.path.join(work, *p)  # noqa: E731

    # paper-like's defect is a small hole this coarse grid may miss: exit 0
    # or 1 are both verdicts.
    sweep = ["sweep", "--estimator", "builtin:paper-like", "--spacing-m", "10",
             "--refine-levels", "0"]
    run(lblcheck, sweep + ["-o", w("sweep")], (0, 1))
    run(lblcheck, sweep + ["-o", w("sweep-again")], (0, 1))
    run(lblcheck, ["fuzz", "--estimator", "builtin:reference", "--seed", "3", "--max-cases", "40",
                   "-o", w("fuzz")])
    run(lblcheck, ["mission", "--estimator", "builtin:reference", "-o", w("mission")])
    run(lblcheck, ["conform", "--estimator", "builtin:reference", "-o", w("conform")])
    run(lblcheck, ["replay-log", w("mission", "pings.csv"), "--estimator", "builtin:reference",
                   "--noise-sigma-s", "0", "-o", w("replay")], (0, 1))
    os.makedirs(w("table"))
    run(lblcheck, ["table", "--model", "image", "--trigger-v", "0.005", "--spacing-m", "10",
                   "-o", w("table", "table.csv")])
    run(lblcheck, ["interp-error", "--table", w("table", "table.csv"), "-o", w("interp")])
    run(lblcheck, ["trigger-study", "--spacing-m", "10", "-o", w("trigger")])
    run(lblcheck, ["signal", "--source", "0,0,10", "--receiver", "43.4,0,10", "-o", w("signal")])
    run(lblcheck, ["compare-models", "-o", w("models")])
    # Two runs of one experiment differ in date and command line only: the
    # diff sees nothing new, nothing fixed.
    if run(lblcheck, ["diff", w("sweep"), w("sweep-again"), "-o", w("diff")]) == 0:
        with open(w("diff", "diff.json")) as f:
            counts = json.load(f)["counts"]
        if counts.get("new") or counts.get("fixed") or counts.get("grown"):
            fail(f"diff of two identical sweeps: {counts}")

    for sub, kw in (("sweep", {}), ("fuzz", {"scenario": False}), ("mission", {}),
                    ("conform", {"scenario": False}), ("replay", {})):
        command = "replay-log" if sub == "replay" else sub
        check_json(w(sub, "summary.json"), command, **kw)
        if sub != "mission":  # a mission writes no junit.xml
            check_junit(w(sub, "junit.xml"), command, **kw)
    check_json(w("diff", "diff.json"), "diff")
    check_junit(w("diff", "junit.xml"), "diff")

    seen = set()
    for base, _, names in os.walk(work):
        for n in sorted(names):
            path = os.path.join(base, n)
            if n.endswith(".csv"):
                seen.add(n)
                check_csv(path, use_pandas)
            elif n.endswith(".csv.json"):
                sub = os.path.relpath(base, work).split(os.sep)[0]
                command = {"interp": "interp-error", "trigger": "trigger-study",
                           "models": "compare-models"}.get(sub, sub)
                data = check_json(path, command, estimator=(sub == "mission"))
                if data is not None and data.get("file") != n[:-len(".json")]:
                    fail(f"{path}: 'file' is {data.get('file')}")
    for missing in sorted(set(COLUMNS) - seen):
        fail(f"no {missing} was written")

    print(f"check_user_files: {len(seen)} kinds of CSV read with csv.DictReader"
          f"{' and pandas' if use_pandas else ''}; provenance checked")
    for f in failures:
        print("FAIL " + f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
