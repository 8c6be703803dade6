#!/usr/bin/env python3
"""Joint limits in the solve (docs/joint-limits.md): runs the walks, or reads their summary.json,
and prints the Markdown tables.

    scripts/joint_limits_table.py [--legik build/legik] [--work DIR] [--reuse] [--only knees|hexapod|crawl]

knees:   LittleDog in torque mode on every terrain board, methods 1 and 3: the knee barrier
         (--knee-guard 0.2, the default), nothing (--knee-guard 0), the knee branch as a joint
         limit instead (--knee-guard 0 --knee-branch 0.1).
hexapod: robots/testbots/hexapod.robot.json, 10 cycles, --joint-limits off | position | all.
crawl:   LittleDog's fast crawl (0.8 s cycles of 0.1 m, 5 cycles) with --joint-limits off | position | all.
stops:   LittleDog in servo mode on every terrain board, methods 1, 3 and adaptive, --joint-limits off |
         position: the ticks with a measured joint pressed past its URDF range (joint_stop_tick_share).
Every walk is `legik walk ... --out DIR/NAME --no-figures --no-physics-floor`. Standard library only.
"""
import argparse
import json
import os
import subprocess

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BOARDS = ["flat", "slope", "steps", "rocks", "barrier", "gap", "mesa", "rock_field"]
KNEES = [("barrier 0.2 rad", ["--knee-guard", "0.2"]), ("none", ["--knee-guard", "0"]),
         ("branch limit 0.1 rad", ["--knee-guard", "0", "--knee-branch", "0.1"])]
HEXAPOD = [("wave", "servo", "method1"), ("wave", "servo", "method3"), ("tripod", "servo", "method3"),
           ("wave", "torque", "method3"), ("tripod", "torque", "method3")]
LIMITS = ["off", "position", "all"]


def walk(a, name, args):
    out = os.path.join(a.work, name)
    summary = os.path.join(out, "summary.json")
    if not (a.reuse and os.path.exists(summary)):
        # A fall exits non-zero after writing its summary: not an error here.
        subprocess.run([a.legik, "walk", *args, "--out", out, "--no-figures", "--no-physics-floor"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=False)
    return json.load(open(summary))[0]


def outcome(s):
    return (f"fell {s['end'].split('= ')[-1]} ({s['distance_m']:.2f} m)" if s["fell"]
            else f"walked ({s['distance_m']:.2f} / {s['planned_distance_m']:.2f} m)")


def held(s):
    return f"{100 * s['joint_limit_tick_share']:.1f} % / {s['joints_held_max']}"


def knees(a):
    rows = ["| board | method | " + " | ".join(k for k, _ in KNEES) + " |", "|---|---|" + "---|" * len(KNEES)]
    for board in BOARDS:
        for method in ("method1", "method3"):
            cells = [outcome(walk(a, f"knees_{board}_{method}_{i}",
                                  ["--control", "torque", "--terrain", board, "--controller", method, *extra]))
                     for i, (_, extra) in enumerate(KNEES)]
            rows.append(f"| {board} | {method} | " + " | ".join(cells) + " |")
    return rows


def hexapod(a):
    rows = ["| gait | control | method | " + " | ".join(f"`{l}`: outcome, COG rms, ticks held / most joints, servo-saturated"
                                                      for l in LIMITS) + " |",
            "|---|---|---|" + "---|" * len(LIMITS)]
    for gait, control, method in HEXAPOD:
        cells = []
        for limits in LIMITS:
            s = walk(a, f"hexapod_{gait}_{control}_{method}_{limits}",
                     ["--robot", os.path.join(ROOT, "robots/testbots/hexapod.robot.json"), "--gait", gait, "--control",
                      control, "--controller", method, "--cycles", "10", "--joint-limits", limits])
            cells.append(f"{outcome(s)}, {1e3 * s['cog_xy_rms_m']:.1f} mm, {held(s)}, {100 * s['saturated_tick_share']:.0f} %")
        rows.append(f"| {gait} | {control} | {method} | " + " | ".join(cells) + " |")
    return rows


def crawl(a):
    rows = ["| method | " + " | ".join(f"`{l}`: outcome, peak commanded q̇, ticks held / most joints" for l in LIMITS) + " |",
            "|---|" + "---|" * len(LIMITS)]
    for method in ("method1", "method3", "adaptive"):
        cells = []
        for limits in LIMITS:
            s = walk(a, f"crawl_{method}_{limits}", ["--controller", method, "--period", "0.8", "--stride", "0.1",
                                                      "--cycles", "5", "--joint-limits", limits])
            cells.append(f"{outcome(s)}, {s['peak_joint_qdot_rad_s']:.1f} rad/s, {held(s)}")
        rows.append(f"| {method} | " + " | ".join(cells) + " |")
    return rows


def stops(a):
    rows = ["| board | method | `off`: outcome, ticks with a joint at its stop, deepest | `position`: outcome, ticks at a stop, "
            "deepest, ticks held |", "|---|---|---|---|"]
    for board in BOARDS:
        for method in ("method1", "method3", "adaptive"):
            cells = []
            for limits in ("off", "position"):
                s = walk(a, f"stops_{board}_{method}_{limits}",
                         ["--terrain", board, "--controller", method, "--joint-limits", limits])
                cell = f"{outcome(s)}, {100 * s['joint_stop_tick_share']:.1f} %, {1e3 * s['max_stop_depth']:.1f} mrad"
                if limits != "off":
                    cell += f", {100 * s['joint_limit_tick_share']:.1f} %"
                cells.append(cell)
            rows.append(f"| {board} | {method} | " + " | ".join(cells) + " |")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--legik", default=os.path.join(ROOT, "build", "legik"))
    ap.add_argument("--work", default="/tmp/joint_limit_walks")
    ap.add_argument("--reuse", action="store_true")
    ap.add_argument("--only", choices=["knees", "hexapod", "crawl", "stops"])
    a = ap.parse_args()
    for name, table in (("knees", knees), ("hexapod", hexapod), ("crawl", crawl), ("stops", stops)):
        if a.only in (None, name):
            print(f"### {name}\n")
            print("\n".join(table(a)) + "\n")


if __name__ == "__main__":
    main()
