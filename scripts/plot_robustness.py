#!/usr/bin/env python3
"""Figure of `legik robustness`: the largest survivable push per direction, one polar panel per
gait phase, one curve per controller. Usage: plot_robustness.py OUT_DIR (reads robustness.json)."""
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
    fig, axes = plt.subplots(1, len(phases), subplot_kw={"projection": "polar"}, figsize=(5.5 * len(phases), 6))
    if len(phases) == 1:
        axes = [axes]
    for ax, phase in zip(axes, phases):
        for run in runs:
            pts = sorted((p["direction_deg"], p["largest_survived_N"]) for p in run["pushes"] if p["phase"] == phase)
            if not pts:
                continue
            angles = [math.radians(d) for d, _ in pts] + [math.radians(pts[0][0])]
            forces = [f for _, f in pts] + [pts[0][1]]
            ax.plot(angles, forces, marker="o", label=run["controller"])
        goal = [20.0] * 73
        ax.plot([math.radians(5 * k) for k in range(73)], goal, "k--", linewidth=0.8, label="goal 20 N")
        ax.set_title(f"largest survivable push [N], {phase.replace('_', ' ')}\n(0° = forward, 90° = left)", pad=18)
        ax.legend(loc="lower right", fontsize=8)
    fig.tight_layout()
    fig.savefig(f"{out}/robustness.png", dpi=110)


if __name__ == "__main__":
    main(sys.argv[1])
