#!/usr/bin/env python3
"""Issue 17's targets for commanded walks, measured by `legik walk` and tabulated from its JSON.

  /usr/bin/python3 scripts/command_targets.py [--legik build/legik] [--out DIR] [--only NAME,...]
                                              [--write docs/driving.md]

Runs every target walk (LittleDog, methods 1 and 3, servo and torque mode) into DIR/<walk>/,
reads each summary.json, and prints a Markdown table of target against measured; --write puts
the table into the file between the markers `<!-- command-targets:begin -->` and `:end -->`.
The numbers are the CLI's own (summary.json), so the table cannot drift from what the code does.
"""
import argparse
import json
import math
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

TURN_RATE_STATIC = 0.05  # rad/s: the 6 s static crawl's turn (90° in 31.4 s, 5.2 cycles)


def turn(rate, angle, period):
    t_end = angle / rate
    return ["--period", str(period), "--command", f"0:0,0,{rate}", "--command", f"{t_end:.4f}:0,0,0",
            "--duration", f"{t_end + 3 * period:.4f}"]


# name -> (legik walk arguments, what the target asks, how to read it)
WALKS = {}
for control in ("servo", "torque"):
    for method in ("method1", "method3"):
        base = ["--controller", method, "--control", control]
        tag = f"{method}_{control}"
        WALKS[f"turn360_{tag}"] = (base + turn(0.25, 2 * math.pi, 1.2), ("turn", 2 * math.pi))
        WALKS[f"circle_{tag}"] = (base + ["--period", "1.2", "--command", "0:0.05,0,0.25", "--duration",
                                          f"{4 * math.pi / 0.25:.4f}"], "circle")
        WALKS[f"sideways_{tag}"] = (base + ["--period", "1.2", "--command", "0:0,0.03,0", "--command",
                                            "12:0,-0.03,0", "--command", "24:0,0,0", "--duration", "27.6"],
                                    "sideways")
        WALKS[f"goal_{tag}"] = (base + ["--period", "1.2", "--goal", "1.0,0.5,1.57"], "goal")
    WALKS[f"turn90_static_method3_{control}"] = (["--controller", "method3", "--control", control] +
                                                 turn(TURN_RATE_STATIC, math.pi / 2, 6.0), ("turn", math.pi / 2))
for method in ("method1", "method3", "adaptive"):
    WALKS[f"goal_rock_field_{method}_servo"] = (["--controller", method, "--period", "1.2", "--terrain", "rock_field",
                                                 "--goal", "1.0,0.5,1.57"], "goal")
SCRIPT = ["0:0.05,0,0", "4:0,0,0", "6:0,0,0.25", "10:0,0.03,0", "14:-0.04,0,0", "18:0.05,0,-0.2",
          "22:0,-0.03,0.1", "26:0.06,0.02,0", "30:0,0,-0.25", "34:0,0,0"]
for method in ("method1", "method3"):
    args = ["--controller", method, "--period", "1.2", "--duration", "37.6"]
    for c in SCRIPT:
        args += ["--command", c]
    WALKS[f"script10_{method}_servo"] = (args, "script")
# Changes right after the hind foot's step at the paper's 6 s pace (they fell before a change
# waited for the end of the cycle under way), and a turn beyond what the static plan balances.
PAPER_PACE = ["--command", "0:0.013333,0,0"]
for control in ("servo", "torque"):
    for method in ("method1", "method3"):
        WALKS[f"stop_6s_{method}_{control}"] = (["--controller", method, "--control", control] + PAPER_PACE +
                                                ["--command", "1.5:0,0,0", "--duration", "20"], "change")
WALKS["sidestep_6s_method3_servo"] = (PAPER_PACE + ["--command", "2:0,0.01,0", "--duration", "20"], "change")
WALKS["reverse_6s_method3_servo"] = (PAPER_PACE + ["--command", "1.5:-0.01,0,0", "--duration", "20"], "change")
WALKS["turn_0.15_6s_method3_servo"] = (["--command", "0:0,0,0.15", "--duration", "30"], "clamped")
for method in ("method1", "method3", "adaptive"):
    WALKS[f"slip_{method}_servo"] = (["--controller", method], "slip")
for method in ("method1", "method3"):
    WALKS[f"slip_{method}_torque"] = (["--controller", method, "--control", "torque"], "slip")


def run(legik, out, name, args):
    folder = os.path.join(out, name)
    cmd = [legik, "walk", "--no-figures", "--no-physics-floor", "--out", folder] + args
    p = subprocess.run(cmd, capture_output=True, text=True)
    path = os.path.join(folder, "summary.json")
    if not os.path.exists(path):
        return name, None, p.stderr.strip().splitlines()[-1] if p.stderr.strip() else f"exit {p.returncode}"
    with open(path) as f:
        return name, json.load(f)[0], None


def deg(x):
    return math.degrees(x)


def judge(kind, name, s):
    """(target text, measured text, met?) of one walk's summary."""
    fell = s["fell"]
    if isinstance(kind, tuple):  # a turn of kind[1] rad: the base's yaw change against it
        drift, heading = s["base_drift_m"], abs(deg(s["turned_rad"] - kind[1]))
        return (f"turned {deg(kind[1]):.0f}° ± 5°, drift ≤ 3 cm, no fall",
                f"{deg(s['turned_rad']):.2f}° (err {heading:.2f}°), {100 * drift:.2f} cm" + (", fell" if fell else ""),
                heading <= 5 and drift <= 0.03 and not fell)
    if kind in ("circle", "sideways"):
        worst, texts = 0.0, []
        for seg in s["command_segments"]:
            c, a = seg["commanded"], seg["achieved"]
            for i, label in ((0, "vx"), (1, "vy"), (2, "wz")):
                if abs(c[i]) > 1e-9:
                    rel = abs(a[i] - c[i]) / abs(c[i])
                    worst = max(worst, rel)
                    texts.append(f"{label} {a[i]:+.4f}/{c[i]:+.3f}")
        return ("mean velocities within 10 %, no fall",
                "; ".join(texts) + f" (worst {100 * worst:.1f} %)" + (", fell" if fell else ""),
                worst <= 0.10 and not fell)
    if kind == "goal":
        d, h = s["goal_distance_m"], s["goal_heading_error_rad"]
        reached = s["goal_reached_time_s"]
        if d is None:
            return ("within 3 cm and 5°", "no goal distance" + (", fell" if fell else ""), False)
        return ("within 3 cm and 5°",
                f"{100 * d:.2f} cm, {abs(deg(h)):.2f}°" + (f", at {reached:.1f} s" if reached else "") +
                (", fell" if fell else ""),
                d <= 0.03 and abs(deg(h)) <= 5 and not fell)
    if kind == "script":
        return ("10 changes, no fall or exception", f"{s['end']}, {len(s['command_segments'])} segments",
                not fell and s["end"] == "finished")
    if kind == "change":
        return ("no fall", f"{s['end']}, {s['deferred_commands']} change(s) waited for the cycle's end",
                not fell and s["end"] == "finished")
    if kind == "clamped":
        return ("no fall; a clamp, reported", f"{s['end']}, scaled to {s['smallest_command_scale']:.3f}",
                not fell and s["end"] == "finished")
    if kind == "slip":
        slip = s["stance_slip_max"]
        return ("stance slip ≤ 2 mm (6 s pace)", f"{1e3 * slip:.2f} mm", slip <= 0.002 and not fell)
    raise ValueError(kind)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--legik", default="build/legik")
    ap.add_argument("--out", default="out/command_targets")
    ap.add_argument("--only", default="")
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--write", default="")
    a = ap.parse_args()
    names = [n for n in WALKS if not a.only or any(k in n for k in a.only.split(","))]
    with ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda n: run(a.legik, a.out, n, WALKS[n][0]), names))
    lines = ["| walk | target | measured | met |", "|---|---|---|---|"]
    for name, s, error in results:
        if s is None:
            lines.append(f"| {name} | | error: {error} | no |")
            continue
        target, measured, met = judge(WALKS[name][1], name, s)
        lines.append(f"| {name} | {target} | {measured} | {'yes' if met else '**no**'} |")
    table = "\n".join(lines)
    print(table)
    if a.write:
        with open(a.write) as f:
            text = f.read()
        begin, end = "<!-- command-targets:begin -->", "<!-- command-targets:end -->"
        i, j = text.index(begin) + len(begin), text.index(end)
        with open(a.write, "w") as f:
            f.write(text[:i] + "\n" + table + "\n" + text[j:])
    return 0


if __name__ == "__main__":
    sys.exit(main())
