#!/usr/bin/env python3
"""Figure of `legik sweep`: against the planned speed, whether each walk succeeded, the distance
it covered (share of planned), its COG tracking error and its worst stance-foot slip; one colour
per controller and control mode, filled markers for walks that succeeded, crosses for falls.
Usage: plot_sweep.py OUT_DIR (reads sweep.csv, writes sweep.png)."""
import csv
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MIN_RATIO = 0.9  # the targets' success: no fall and >= 90 % of the planned distance


def number(row, key):
    try:
        v = float(row[key])
    except (KeyError, ValueError):
        return math.nan
    return v


def main(out):
    with open(f"{out}/sweep.csv") as f:
        rows = [r for r in csv.DictReader(f) if r["status"] != "refused"]
    runs = []
    for r in rows:
        key = (r["controller"], r["control"])
        if key not in runs:
            runs.append(key)
    fig, axes = plt.subplots(2, 2, figsize=(12, 8.5), sharex=True)
    panels = [
        (axes[0][0], None, "walks (1) / fails (0)"),
        (axes[0][1], "distance_ratio", "distance / planned"),
        (axes[1][0], "cog_rms_mm", "COG xy tracking RMS [mm]"),
        (axes[1][1], "stance_slip_max_mm", "largest stance-foot slip [mm]"),
    ]
    for k, (controller, control) in enumerate(runs):
        colour = f"C{k}"
        mine = [r for r in rows if r["controller"] == controller and r["control"] == control]
        for ax, key, _ in panels:
            for ok in (True, False):
                pts = [r for r in mine if (r["status"] == "walks") == ok]
                xs = [number(r, "planned_speed_cm_s") for r in pts]
                if key is None:
                    # Offset each controller a little so that overlapping outcomes stay visible.
                    ys = [(1.0 if ok else 0.0) + 0.04 * (k - len(runs) / 2) for _ in pts]
                else:
                    ys = [number(r, key) for r in pts]
                ax.scatter(xs, ys, color=colour, marker="o" if ok else "x", s=40,
                           label=f"{controller} ({control})" if (ok and key is None) else None)
    for ax, key, label in panels:
        ax.set_ylabel(label)
        ax.grid(True, alpha=0.3)
        for speed, name in ((7.2, "7.2 cm/s"), (11.2, "11.2 cm/s")):
            ax.axvline(speed, color="grey", linestyle=":", linewidth=1)
    axes[0][1].axhline(MIN_RATIO, color="grey", linestyle="--", linewidth=1)
    axes[0][0].set_yticks([0, 1])
    axes[0][0].legend(loc="center right", fontsize=8)
    for ax in axes[1]:
        ax.set_xlabel("planned speed (stride / period) [cm/s]")
    fig.suptitle("legik sweep: where each controller stops walking (o: walks, x: falls or short)")
    fig.tight_layout()
    fig.savefig(f"{out}/sweep.png", dpi=110)
    print(f"wrote {out}/sweep.png")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "out")
