#!/usr/bin/env python3
"""Figure of `legik robustness`: the largest velocity change of the centre of mass survived per
direction, one polar panel per gait phase, one curve per controller and control mode. Usage: plot_robustness.py OUT_DIR (reads robustness.json)."""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(f"{out}/robustness.json") as f:
        runs = json.load(f)
    phases = []
    for run in runs:
        for p in run["pushes"]:
            if p["phase"] not in phases:
                phases.append(p["phase"])
    fig, axes = plt.subplots(1, len(phases), subplot_kw={"projection": "polar"}, figsize=(6.5 * len(phases), 6.5))
    if len(phases) == 1:
        axes = [axes]
    for ax, phase in zip(axes, phases):
        for run in runs:
            pts = sorted((p["direction_deg"], p["largest_dv_m_s"]) for p in run["pushes"] if p["phase"] == phase)
            if not pts:
                continue
            angles = [math.radians(d) for d, _ in pts] + [math.radians(pts[0][0])]
            forces = [f for _, f in pts] + [pts[0][1]]
            ax.plot(angles, forces, marker="o", label=f"{run['controller']}, {run.get('control', 'servo')}")
        goal = [0.5] * 73
        ax.plot([math.radians(5 * k) for k in range(73)], goal, "k--", linewidth=0.8, label="target 0.5 m/s")
        duration = runs[0].get("push_duration_s", 0.05)
        ax.set_title(f"largest Δv survived [m/s], {phase.replace('_', ' ')}\n"
                     f"pushes of {duration:g} s (0° = forward, 90° = left)", pad=18)
        ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout(rect=(0, 0, 1, 0.92))  # room for the polar panels' titles
    fig.savefig(f"{out}/robustness.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
