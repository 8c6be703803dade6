#!/usr/bin/python3
"""Plot a walk over terrain written by `legik walk --terrain` (or `compare --terrain`).

Usage: /usr/bin/python3 scripts/plot_terrain.py OUTDIR

OUTDIR holds terrain.json (the planner's map) and, per controller NAME, NAME.csv and
NAME_footholds.csv. For each controller it writes
  terrain_side_NAME.png: the terrain profile under each side's feet with the planned and the
                         actual foot paths (x, z);
  terrain_top_NAME.png:  the height map seen from above with the chosen footholds and the
                         support triangles of the swings.
One line is printed per PNG written.
"""
import csv
import glob
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 110
LEGS = ["fl", "fr", "hl", "hr"]
COLORS = {"fl": "tab:blue", "fr": "tab:orange", "hl": "tab:green", "hr": "tab:red"}


def load_map(path):
    with open(path) as f:
        t = json.load(f)
    h = np.array(t["heights"], dtype=float)
    res = float(t["resolution"])
    x0, y0 = t["origin"]
    return h, res, x0, y0


def height(h, res, x0, y0, x, y):
    """Bilinear, 0 outside the grid: the format's definition."""
    u, v = (x - x0) / res, (y - y0) / res
    if u < 0 or v < 0 or u > h.shape[1] - 1 or v > h.shape[0] - 1:
        return 0.0
    j, i = min(int(u), h.shape[1] - 2), min(int(v), h.shape[0] - 2)
    a, b = u - j, v - i
    return ((1 - b) * ((1 - a) * h[i, j] + a * h[i, j + 1]) + b * ((1 - a) * h[i + 1, j] + a * h[i + 1, j + 1]))


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def side_view(name, log, terrain, out):
    h, res, x0, y0 = terrain
    fig, axes = plt.subplots(2, 1, figsize=(11, 6), sharex=True)
    for ax, side in zip(axes, (("fl", "hl"), ("fr", "hr"))):
        y = float(np.median(log[side[0] + "_y"]))
        xs = np.linspace(min(log["hl_x"].min(), log["hr_x"].min()) - 0.05,
                         max(log["fl_x"].max(), log["fr_x"].max()) + 0.05, 800)
        ax.fill_between(xs, [height(h, res, x0, y0, x, y) for x in xs], -0.12, color="0.75", label="terrain at y = %.3f m" % y)
        for leg in side:
            ax.plot(log[leg + "_x_d"], log[leg + "_z_d"], "--", color=COLORS[leg], lw=1, label=leg + " planned")
            ax.plot(log[leg + "_x"], log[leg + "_z"], "-", color=COLORS[leg], lw=1, label=leg + " actual")
        ax.set_ylabel("z [m]")
        ax.set_ylim(-0.06, max(0.14, float(h.max()) + 0.08))
        ax.set_aspect("equal", adjustable="datalim")
        ax.legend(fontsize=7, loc="upper left", ncol=3)
        ax.set_title(("left" if side[0] == "fl" else "right") + " feet (sphere centres)", fontsize=9)
    axes[-1].set_xlabel("x [m]")
    fig.suptitle("%s: foot paths over the terrain profile" % name)
    fig.tight_layout()
    path = os.path.join(out, "terrain_side_%s.png" % name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(path)


def top_view(name, log, footholds, terrain, out):
    h, res, x0, y0 = terrain
    fig, ax = plt.subplots(figsize=(11, 5))
    extent = (x0 - res / 2, x0 + (h.shape[1] - 0.5) * res, y0 - res / 2, y0 + (h.shape[0] - 0.5) * res)
    im = ax.imshow(h, origin="lower", extent=extent, cmap="terrain", interpolation="nearest")
    fig.colorbar(im, ax=ax, label="height [m]")
    # Support triangles: the stance feet at the middle of each swing.
    swing = log["swing_leg"]
    starts = [k for k in range(1, len(swing)) if swing[k] >= 0 and swing[k - 1] != swing[k]]
    for k0 in starts:
        k1 = k0
        while k1 + 1 < len(swing) and swing[k1 + 1] == swing[k0]:
            k1 += 1
        k = (k0 + k1) // 2
        legs = [leg for i, leg in enumerate(LEGS) if i != int(swing[k])]
        tri = np.array([[log[leg + "_x"][k], log[leg + "_y"][k]] for leg in legs])
        ax.add_patch(plt.Polygon(tri, fill=False, ec="k", lw=0.6, alpha=0.6))
        ax.plot(log["cog_x"][k], log["cog_y"][k], ".", color="k", ms=3)
    for i, leg in enumerate(LEGS):
        sel = footholds["leg"] == i
        ax.plot(footholds["x"][sel], footholds["y"][sel], "o", mfc="none", color=COLORS[leg], label=leg + " footholds")
    ax.set_xlim(min(log["hl_x"].min(), log["hr_x"].min()) - 0.08, max(log["fl_x"].max(), log["fr_x"].max()) + 0.08)
    ax.set_ylim(-0.2, 0.2)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.legend(fontsize=7, loc="upper left", ncol=4)
    ax.set_title("%s: height map, chosen footholds, support triangles and COG at mid-swing" % name)
    fig.tight_layout()
    path = os.path.join(out, "terrain_top_%s.png" % name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(path)


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    out = sys.argv[1]
    terrain_path = os.path.join(out, "terrain.json")
    if not os.path.exists(terrain_path):
        sys.exit("plot_terrain.py: no terrain.json in %s" % out)
    terrain = load_map(terrain_path)
    for fpath in sorted(glob.glob(os.path.join(out, "*_footholds.csv"))):
        name = os.path.basename(fpath)[: -len("_footholds.csv")]
        log_path = os.path.join(out, name + ".csv")
        if not os.path.exists(log_path):
            continue
        log = read_csv(log_path)
        footholds = read_csv(fpath)
        side_view(name, log, terrain, out)
        top_view(name, log, footholds, terrain, out)


if __name__ == "__main__":
    main()
