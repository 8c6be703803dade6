#!/usr/bin/env python3
"""The hexapod's flat-ground walks (docs/hexapod.md): runs them, or reads their summary.json,
and prints the Markdown results table.

    scripts/hexapod_table.py [--legik build/legik] [--cycles 10] [--work DIR] [--reuse]

Each walk is `legik walk --robot robots/testbots/hexapod.robot.json --gait G --control C
--controller M --cycles N --out DIR/G_C_M --no-figures --no-physics-floor`. With --reuse, a
walk whose summary.json is already in DIR is not run again. Standard library only.
"""
import argparse
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
WALKS = [("wave", "servo", "method1"), ("wave", "servo", "method3"), ("wave", "torque", "method1"),
         ("wave", "torque", "method3"), ("tripod", "torque", "method1"), ("tripod", "torque", "method3"),
         ("tripod", "servo", "method3")]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--legik", default=os.path.join(ROOT, "build", "legik"))
    ap.add_argument("--cycles", type=int, default=10)
    ap.add_argument("--work", default="/tmp/hexapod_walks")
    ap.add_argument("--reuse", action="store_true")
    a = ap.parse_args()
    rows = ["| gait | control | method | walked / planned [m] | COG xy error rms / max [mm] | stance slip max [mm] | fell |",
            "|---|---|---|---|---|---|---|"]
    for gait, control, method in WALKS:
        out = os.path.join(a.work, f"{gait}_{control}_{method}")
        summary = os.path.join(out, "summary.json")
        if not (a.reuse and os.path.exists(summary)):
            # A fall exits non-zero after writing its summary: not an error here.
            subprocess.run([a.legik, "walk", "--robot", os.path.join(ROOT, "robots/testbots/hexapod.robot.json"),
                            "--gait", gait, "--control", control, "--controller", method, "--cycles", str(a.cycles),
                            "--out", out, "--no-figures", "--no-physics-floor"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
        s = json.load(open(summary))[0]
        fell = s["end"] if s["fell"] else "no"
        rows.append(f"| {gait} | {control} | {method} | {s['distance_m']:.3f} / {s['planned_distance_m']:.2f} | "
                    f"{1e3 * s['cog_xy_rms_m']:.2f} / {1e3 * s['cog_xy_max_m']:.2f} | {1e3 * s['stance_slip_max']:.1f} | {fell} |")
    print("\n".join(rows))


if __name__ == "__main__":
    main()
