#!/usr/bin/env python3
"""Writes the two sample logs of logs/samples/ (docs/log-format.md).

mission_noisy.csv: `lblcheck mission --estimator builtin:reference` on the
paper scenario (exact times), its pings.csv rewritten as a log with Gaussian
timing noise (0.1 ms one-way, 1 sigma) and one reply in twenty missing.
harbour_outliers_gap.csv: a hand-made straight run over harbour.yaml's net
(surveyed in lat/lon) with lat,lon truth, three late replies (outliers) and a
30 s gap. Both are deterministic (fixed seeds); run from the repository root:
  python3 scripts/make-sample-logs.py build/cli/lblcheck
"""
import csv
import math
import os
import random
import subprocess
import sys
import tempfile

OUT = os.path.join("logs", "samples")


def mission_noisy(lblcheck):
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run([lblcheck, "mission", "--estimator", "builtin:reference", "-o", tmp],
                       check=True, stdout=subprocess.DEVNULL)
        with open(os.path.join(tmp, "pings.csv")) as f:
            rows = list(csv.DictReader(f))
    rng = random.Random(15)
    ids = ["B1", "B2", "B3", "B4"]
    with open(os.path.join(OUT, "mission_noisy.csv"), "w", newline="") as f:
        f.write("# lblcheck sample log: the paper's mission, 0.1 ms one-way timing noise, "
                "5 % of replies missing\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["t_s"] + [f"twtt_{i}_s" for i in ids] +
                   ["depth_m", "heading_deg", "speed_mps", "x_m", "y_m"])
        prev = None
        for r in rows:
            x, y = float(r["true_x_m"]), float(r["true_y_m"])
            heading, speed = "", ""
            if prev is not None:
                dx, dy, dt = x - prev[0], y - prev[1], float(r["t_s"]) - prev[2]
                heading = f"{math.degrees(math.atan2(dx, dy)) % 360:.1f}"
                speed = f"{math.hypot(dx, dy) / dt:.2f}"
            prev = (x, y, float(r["t_s"]))
            replies = []
            for k in range(4):
                t = float(r[f"twtt_{k + 1}_s"])
                missing = rng.random() < 0.05
                replies.append("" if missing else f"{t + 2 * rng.gauss(0, 1e-4):.7f}")
            w.writerow([r["t_s"]] + replies + ["10", heading, speed, f"{x:.3f}", f"{y:.3f}"])


def harbour():
    # harbour.yaml's net in its local frame (x east, y north, m), as
    # `lblcheck scenario show --scenario logs/samples/harbour.yaml` gives it;
    # the lat/lon truth from the WGS-84 radii of curvature at the origin
    # (within 5 cm over this 500 m track: GNSS-grade, as a truth column is).
    a, f = 6378137.0, 1 / 298.257223563
    e2, phi = f * (2 - f), math.radians(43.28)
    w2 = 1 - e2 * math.sin(phi) ** 2
    m_per_deg_lat = math.radians(a * (1 - e2) / w2 ** 1.5)
    m_per_deg_lon = math.radians(a / math.sqrt(w2) * math.cos(phi))
    beacons = [(0.0, 0.0), (495.135, 0.018), (495.099, 499.960), (0.0, 499.942)]
    z_b, depth, c, turnaround = 38.0, 10.0, 1500.0, 0.01
    rng = random.Random(7)
    with open(os.path.join(OUT, "harbour_outliers_gap.csv"), "w", newline="") as f:
        f.write("# lblcheck sample log (hand-made): a straight run north-east over harbour.yaml,\n"
                "# late replies (outliers) at t_s 20, 44 and 80, no pings from 50 to 80 s\n")
        w = csv.writer(f, lineterminator="\n")
        w.writerow(["t_s", "N1", "N2", "N3", "N4", "depth_m", "heading_deg", "speed_mps",
                    "lat", "lon"])
        t = 0.0
        while t <= 120.0:
            if 50.0 < t < 80.0:
                t += 2.0
                continue
            x, y = 100.0 + 1.5 * t * math.sin(math.radians(40)), 80.0 + 1.5 * t * math.cos(
                math.radians(40))
            replies = []
            for k, (bx, by) in enumerate(beacons):
                r = math.sqrt((x - bx) ** 2 + (y - by) ** 2 + (depth - z_b) ** 2)
                twtt = 2 * r / c + turnaround + 2 * rng.gauss(0, 2e-5)
                if t in (20.0, 44.0, 80.0) and k == int(t) % 4:
                    twtt += 0.004  # a late trigger: 3 m too long a range
                replies.append(f"{twtt:.7f}")
            lat = 43.28 + y / m_per_deg_lat
            lon = 5.35 + x / m_per_deg_lon
            w.writerow([f"{t:.1f}"] + replies + [f"{depth:.1f}", "40.0", "1.50", f"{lat:.8f}",
                                                 f"{lon:.8f}"])
            t += 2.0


if __name__ == "__main__":
    mission_noisy(sys.argv[1] if len(sys.argv) > 1 else "build/cli/lblcheck")
    harbour()
