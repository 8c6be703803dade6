#!/usr/bin/env python3
"""Runs a legik benchmark program with repetitions and prints each benchmark's median and
99th percentile (over repetitions' per-iteration means) and ratios against the peer named
in the same run.   scripts/bench_report.py BUILD/bench/kinematics_bench [--repetitions N]"""
import json, subprocess, sys, statistics, argparse

ap = argparse.ArgumentParser()
ap.add_argument("program")
ap.add_argument("--repetitions", type=int, default=15)
ap.add_argument("--min-time", default="0.1")
args = ap.parse_args()
out = subprocess.run([args.program, "--benchmark_format=json", f"--benchmark_repetitions={args.repetitions}",
                      f"--benchmark_min_time={args.min_time}"], check=True, capture_output=True, text=True).stdout
runs = {}
for b in json.loads(out)["benchmarks"]:
    if b.get("run_type") == "iteration":
        runs.setdefault(b["run_name"], []).append(b["real_time"] if b["time_unit"] == "ns" else b["real_time"] * 1e3)
def pct(xs, p):
    xs = sorted(xs); k = min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1)))); return xs[k]
medians = {name: statistics.median(ts) for name, ts in runs.items()}
print(f"{'benchmark':60s} {'median':>12s} {'p99':>12s}")
for name, ts in runs.items():
    print(f"{name:60s} {medians[name]/1e3:10.3f} µs {pct(ts, 99)/1e3:10.3f} µs")
for name in medians:
    for peer in medians:
        if name != peer and peer in (name.replace("Legik", "Mujoco"), name.replace("Legik", "Kdl")):
            print(f"ratio {name} / {peer}: {medians[name] / medians[peer]:.3f}")
