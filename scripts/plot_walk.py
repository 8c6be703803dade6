#!/usr/bin/python3
"""Plot LittleDog walk time series written by `legik`.

Usage: /usr/bin/python3 scripts/plot_walk.py OUTDIR

OUTDIR holds method1.csv, method2.csv, method3.csv, adaptive_method3.csv
(any subset) and optionally method3_lambda<value>.csv.  Figures reproducing
the evaluation of Shkolnik & Tedrake 2007 are written into OUTDIR; one line
is printed per PNG written, figures whose inputs are missing are skipped
with a message.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

DPI = 110
LEGS = ["fl", "fr", "hl", "hr"]
LEG_NAMES = {"fl": "front-left", "fr": "front-right",
             "hl": "hind-left", "hr": "hind-right"}
LEG_COLORS = {"fl": "tab:blue", "fr": "tab:orange",
              "hl": "tab:green", "hr": "tab:red"}
LEG_MARKERS = {"fl": "o", "fr": "s", "hl": "^", "hr": "v"}
CONTROLLERS = [
    ("method1", "Method 1 (eq. 17)"),
    ("method2", "Method 2 (eq. 19)"),
    ("method3", "Method 3 (eq. 23, λ=0.05)"),
    ("adaptive_method3", "Adaptive method 3 (ours)"),
]
CTRL_COLORS = {"method1": "tab:blue", "method2": "tab:orange",
               "method3": "tab:green", "adaptive_method3": "tab:purple"}
SWITCH_WINDOW_S = 0.3


def msg(text):
    print(text, flush=True)


class Run:
    """Column store of one CSV file; missing/empty columns return None."""

    def __init__(self, path):
        self.path = path
        self.cols = {}
        with open(path, newline="") as fh:
            reader = csv.reader(fh)
            header = next(reader, None)
            if not header:
                raise ValueError("empty file")
            header = [h.strip() for h in header]
            rows = []
            for row in reader:
                if not row:
                    continue
                vals = []
                for i in range(len(header)):
                    try:
                        vals.append(float(row[i]))
                    except (IndexError, ValueError):
                        vals.append(np.nan)
                rows.append(vals)
        if not rows:
            raise ValueError("no data rows")
        arr = np.asarray(rows, dtype=float)
        for i, name in enumerate(header):
            col = arr[:, i]
            if np.all(np.isnan(col)):
                continue
            self.cols[name] = col
        self.n = arr.shape[0]

    def get(self, name):
        return self.cols.get(name)

    def has(self, *names):
        return all(n in self.cols for n in names)

    def missing(self, *names):
        return [n for n in names if n not in self.cols]


def load_runs(outdir):
    runs = {}
    for key, _ in CONTROLLERS:
        path = os.path.join(outdir, key + ".csv")
        if not os.path.isfile(path):
            msg("note: %s not found, skipping that controller" % path)
            continue
        try:
            runs[key] = Run(path)
        except Exception as exc:  # noqa: BLE001 - never crash on bad input
            msg("note: cannot read %s (%s), skipping" % (path, exc))
    return runs


def lambda_runs(outdir):
    """method3_lambda<value>.csv files -> list of (lambda float, label, Run)."""
    out = []
    try:
        names = sorted(os.listdir(outdir))
    except OSError:
        return out
    for fn in names:
        if not (fn.startswith("method3_lambda") and fn.endswith(".csv")):
            continue
        tag = fn[len("method3_lambda"):-len(".csv")].lstrip("_=")
        try:
            lam = float(tag)
        except ValueError:
            lam = float("nan")
        try:
            run = Run(os.path.join(outdir, fn))
        except Exception as exc:  # noqa: BLE001
            msg("note: cannot read %s (%s), skipping" % (fn, exc))
            continue
        out.append((lam, tag, run))
    out.sort(key=lambda x: (np.isnan(x[0]), x[0]))
    return out


def save(fig, outdir, name):
    path = os.path.join(outdir, name)
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    msg("wrote %s" % path)


def intervals(mask, t):
    """Contiguous True runs of mask -> list of (t_start, t_end, i0, i1)."""
    mask = np.asarray(mask, dtype=bool)
    if mask.size == 0:
        return []
    d = np.diff(np.concatenate(([0], mask.astype(int), [0])))
    starts = np.nonzero(d == 1)[0]
    ends = np.nonzero(d == -1)[0]  # exclusive
    dt = np.median(np.diff(t)) if t.size > 1 else 0.0
    return [(t[s], t[e - 1] + dt, s, e) for s, e in zip(starts, ends)]


def ordered(runs):
    return [(k, lbl) for k, lbl in CONTROLLERS if k in runs]


# --------------------------------------------------------------------------
# Figure 2: COG tracking
# --------------------------------------------------------------------------
def fig2(runs, outdir):
    need = ["t", "cog_x_d", "cog_y_d", "cog_x", "cog_y"]
    usable = []
    for k, lbl in ordered(runs):
        miss = runs[k].missing(*need)
        if miss:
            msg("fig2: %s lacks %s, skipping that panel" % (k, ",".join(miss)))
        else:
            usable.append((k, lbl))
    if not usable:
        msg("skip fig2_cog_tracking.png: no usable controller CSV")
        return
    n = len(usable)
    fig, axes = plt.subplots(2, n, figsize=(4.3 * n, 5.6), squeeze=False,
                             gridspec_kw={"height_ratios": [1.15, 1]})
    err_axes = axes[1]
    ymax_err = 0.0
    for j, (k, lbl) in enumerate(usable):
        r = runs[k]
        ax = axes[0, j]
        t = r.get("t")
        # footholds: foot xy at every stance onset (incl. the initial stance)
        for leg in LEGS:
            if not r.has(leg + "_x", leg + "_y", leg + "_stance"):
                continue
            st = r.get(leg + "_stance") > 0.5
            idx = [iv[2] for iv in intervals(st, t)]
            # take the position a few ticks into the stance (settled contact)
            idx = [min(i + 5, r.n - 1) for i in idx]
            ax.plot(r.get(leg + "_x")[idx], r.get(leg + "_y")[idx],
                    LEG_MARKERS[leg], color=LEG_COLORS[leg], ms=6, mfc="none",
                    mew=1.4, ls="none", label="%s foothold" % leg.upper())
        ax.plot(r.get("cog_x_d"), r.get("cog_y_d"), "k--", lw=1.2,
                label="COG desired")
        ax.plot(r.get("cog_x"), r.get("cog_y"), color=CTRL_COLORS[k], lw=1.6,
                alpha=0.85, label="COG actual")
        ax.set_title(lbl, fontsize=10)
        ax.set_xlabel("x [m]")
        if j == 0:
            ax.set_ylabel("y [m]")
        ax.grid(alpha=0.3)

        err = np.hypot(r.get("cog_x") - r.get("cog_x_d"),
                       r.get("cog_y") - r.get("cog_y_d")) * 1000.0
        ea = err_axes[j]
        ea.plot(t, err, color=CTRL_COLORS[k], lw=1.0)
        if r.has("swing_leg"):
            for (a, b, _, _) in intervals(r.get("swing_leg") >= 0, t):
                ea.axvspan(a, b, color="0.85", lw=0)
        rms = np.sqrt(np.nanmean(err ** 2))
        ea.set_title("xy error: rms %.2f mm, max %.2f mm"
                     % (rms, np.nanmax(err)), fontsize=9)
        ea.set_xlabel("time [s]")
        if j == 0:
            ea.set_ylabel("|COG_xy − desired| [mm]")
        ea.grid(alpha=0.3)
        ymax_err = max(ymax_err, np.nanmax(err))
    for ea in err_axes:
        ea.set_ylim(0, ymax_err * 1.08 if ymax_err > 0 else 1)
    # shared xy limits across the xy panels
    xs = [ax.get_xlim() for ax in axes[0]]
    ys = [ax.get_ylim() for ax in axes[0]]
    for ax in axes[0]:
        ax.set_xlim(min(x[0] for x in xs), max(x[1] for x in xs))
        ax.set_ylim(min(y[0] for y in ys) - 0.01,
                    max(y[1] for y in ys) + 0.01)
        ax.set_aspect("equal", adjustable="box")
    h, l = axes[0, 0].get_legend_handles_labels()
    fig.suptitle("Fig. 2 – COG tracking in the xy plane: desired vs actual COG "
                 "and footholds (bottom: xy error, grey = swing phases)",
                 fontsize=12)
    fig.legend(h, l, loc="upper center", ncol=len(l), fontsize=9,
               frameon=False, bbox_to_anchor=(0.5, 0.95))
    fig.tight_layout(rect=(0, 0, 1, 0.91))
    fig.subplots_adjust(hspace=0.42)
    save(fig, outdir, "fig2_cog_tracking.png")


# --------------------------------------------------------------------------
# Figure 3: left-front foot z
# --------------------------------------------------------------------------
def fig3(runs, outdir):
    need = ["t", "fl_z_d", "fl_z"]
    usable = []
    for k, lbl in ordered(runs):
        miss = runs[k].missing(*need)
        if miss:
            msg("fig3: %s lacks %s, skipping that panel" % (k, ",".join(miss)))
        else:
            usable.append((k, lbl))
    if not usable:
        msg("skip fig3_lf_foot_z.png: no usable controller CSV")
        return
    n = len(usable)
    fig, axes = plt.subplots(n, 1, figsize=(10, 2.1 * n + 0.9), sharex=True,
                             sharey=True, squeeze=False)
    for i, (k, lbl) in enumerate(usable):
        r = runs[k]
        ax = axes[i, 0]
        t = r.get("t")
        if r.has("swing_leg"):
            first = True
            for (a, b, _, _) in intervals(r.get("swing_leg") == 0, t):
                ax.axvspan(a, b, color="gold", alpha=0.3, lw=0,
                           label="FL swing" if first else None)
                first = False
        ax.plot(t, r.get("fl_z_d") * 100, "k--", lw=1.2, label="desired")
        ax.plot(t, r.get("fl_z") * 100, color=CTRL_COLORS[k], lw=1.4,
                label="actual")
        # tracking error during FL swing
        note = ""
        if r.has("swing_leg"):
            m = r.get("swing_leg") == 0
            if m.any():
                e = np.abs(r.get("fl_z")[m] - r.get("fl_z_d")[m]) * 1000
                note = "  (FL-swing |e_z|: rms %.1f mm, max %.1f mm)" % (
                    np.sqrt(np.mean(e ** 2)), e.max())
        ax.set_title(lbl + note, fontsize=10, loc="left")
        ax.set_ylabel("FL foot z [cm]")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.suptitle("Fig. 3 – left-front foot height, desired vs actual "
                 "(shaded: FL swing)", fontsize=12)
    axes[0, 0].legend(loc="upper left", ncol=3, fontsize=8)
    fig.tight_layout()
    save(fig, outdir, "fig3_lf_foot_z.png")


# --------------------------------------------------------------------------
# Figures 4/5/45: knee velocities around a 4->3 contact switch
# --------------------------------------------------------------------------
KNEES = ["qdot_%s_knee" % l for l in LEGS]  # LittleDog's; main() takes the run's own names


def knee_columns(outdir):
    """The knee columns of this run, from summary.json's knee_joints (leg order)."""
    try:
        with open(os.path.join(outdir, "summary.json")) as f:
            knees = json.load(f)[0].get("knee_joints") or []
    except (OSError, ValueError, IndexError):
        knees = []
    return ["qdot_%s" % k for k in knees if k] if len(knees) == 4 and all(knees) else KNEES


def switch_time(run, which=2):
    """Time of the `which`-th lift_off tick (fallback: the last available)."""
    if not run.has("t", "lift_off"):
        return None
    idx = np.nonzero(run.get("lift_off") > 0.5)[0]
    if idx.size == 0:
        return None
    return run.get("t")[idx[min(which, idx.size) - 1]]


def knee_panel(ax, run, ts, title, legend=True):
    t = run.get("t")
    m = (t >= ts - SWITCH_WINDOW_S) & (t <= ts + SWITCH_WINDOW_S)
    if not m.any():
        ax.text(0.5, 0.5, "no data in window", transform=ax.transAxes,
                ha="center")
        return None
    jumps = []
    i_sw = int(np.argmin(np.abs(t - ts)))
    for leg, col in zip(LEGS, KNEES):
        if col not in run.cols:
            continue
        q = run.get(col)
        ax.plot(t[m] - ts, q[m], color=LEG_COLORS[leg], lw=1.4,
                label="%s knee" % leg.upper())
        if 0 < i_sw < run.n:
            jumps.append(abs(q[i_sw] - q[i_sw - 1]))
    leg_txt = ""
    if run.has("swing_leg"):
        first = True
        for (a, b, _, _) in intervals(run.get("swing_leg")[m] >= 0, t[m]):
            ax.axvspan(a - ts, b - ts, color="0.9", lw=0, zorder=0,
                       label="3-contact (swing)" if first else None)
            first = False
        s = int(run.get("swing_leg")[min(i_sw, run.n - 1)])
        if 0 <= s < 4:
            leg_txt = " (%s lift-off)" % LEGS[s].upper()
    ax.axvline(0.0, color="k", ls=":", lw=1.3, label="4→3 switch" + leg_txt)
    ax.axhline(0.0, color="0.5", lw=0.6)
    jt = ""
    if jumps:
        jt = "\nmax one-tick jump at switch: %.3f rad/s" % max(jumps)
    ax.set_title(title + jt, fontsize=10)
    ax.set_xlabel("time relative to switch (t = %.3f s) [s]" % ts)
    ax.set_ylabel("desired knee velocity [rad/s]")
    ax.set_xlim(-SWITCH_WINDOW_S, SWITCH_WINDOW_S)
    ax.grid(alpha=0.3)
    if legend:
        ax.legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0),
                  borderaxespad=0.0)
    return max(jumps) if jumps else None


def fig45_single(runs, outdir, key, fname, label, fignum):
    if key not in runs:
        msg("skip %s: %s.csv missing" % (fname, key))
        return
    r = runs[key]
    miss = r.missing("t", "lift_off")
    if miss or not any(c in r.cols for c in KNEES):
        msg("skip %s: %s.csv lacks %s" % (
            fname, key, ",".join(miss or KNEES)))
        return
    ts = switch_time(r)
    if ts is None:
        msg("skip %s: no lift_off==1 tick in %s.csv" % (fname, key))
        return
    fig, ax = plt.subplots(figsize=(10, 4.8))
    knee_panel(ax, r, ts, "Fig. %d – desired knee velocities around a 4→3 "
               "contact switch, %s" % (fignum, label))
    fig.tight_layout()
    save(fig, outdir, fname)


def fig45_all(runs, outdir):
    fname = "fig45_knee_velocities_all.png"
    usable = [(k, l) for k, l in ordered(runs)
              if runs[k].has("t", "lift_off")
              and any(c in runs[k].cols for c in KNEES)]
    if not usable:
        msg("skip %s: no usable controller CSV" % fname)
        return
    # common switch time: from method2 (or method3, or first available)
    ts = None
    for k in ["method2", "method3"] + [k for k, _ in usable]:
        if k in runs:
            ts = switch_time(runs[k])
            if ts is not None:
                break
    if ts is None:
        msg("skip %s: no lift_off==1 tick in any file" % fname)
        return
    n = len(usable)
    ncol = 2 if n > 1 else 1
    nrow = int(np.ceil(n / ncol))
    fig, axes = plt.subplots(nrow, ncol, figsize=(6.2 * ncol, 4.0 * nrow),
                             sharex=True, sharey=True, squeeze=False)
    for a in axes.flat[n:]:
        a.set_visible(False)
    for ax, (k, lbl) in zip(axes.flat, usable):
        knee_panel(ax, runs[k], ts, lbl, legend=False)
        ax.label_outer()
        ax.xaxis.set_tick_params(labelbottom=True)
    h, l = axes.flat[0].get_legend_handles_labels()
    fig.legend(h, l, loc="upper center", ncol=len(l), fontsize=9,
               frameon=False, bbox_to_anchor=(0.5, 0.955))
    fig.suptitle("Desired knee velocities ±%.1f s around the 2nd 4→3 switch "
                 "(t = %.3f s; grey: swing)" % (SWITCH_WINDOW_S, ts),
                 fontsize=12)
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    save(fig, outdir, fname)


# --------------------------------------------------------------------------
# Figure 6: swing distortion norms
# --------------------------------------------------------------------------
def first_swing(run, leg=0):
    if not run.has("t", "swing_leg"):
        return None
    iv = intervals(run.get("swing_leg") == leg, run.get("t"))
    return iv[0] if iv else None


def fig6(runs, outdir, lam_runs):
    fname = "fig6_swing_distortion.png"
    order = ["method3"] + [k for k, _ in CONTROLLERS if k != "method3"]
    src = None
    for k in order:
        if k in runs and runs[k].has("t", "swing_leg", "E2", "E3") \
                and first_swing(runs[k]) is not None:
            src = k
            break
    if src is None:
        msg("skip %s: no file with t, swing_leg, E2, E3 and an FL swing"
            % fname)
        return
    r = runs[src]
    t = r.get("t")
    a, b, i0, i1 = first_swing(r)
    fig, ax = plt.subplots(figsize=(8.5, 4.8))
    tt = t[i0:i1] - t[i0]
    e2 = r.get("E2")[i0:i1]
    e3 = r.get("E3")[i0:i1]
    lam_txt = ""
    if r.has("lambda"):
        lam_txt = ", λ=%.3g" % np.nanmedian(r.get("lambda")[i0:i1])
    # E is sampled on a subset of ticks (NaN elsewhere): draw the sampled points only.
    m2, m3 = np.isfinite(e2), np.isfinite(e3)
    ax.plot(tt[m2], e2[m2], color="tab:red", lw=2.0,
            label="‖E₂‖_F (eq. 19 swing distortion)")
    ax.plot(tt[m3], e3[m3], color="tab:green", lw=2.0,
            label="‖E₃‖_F (eq. 23 swing distortion%s)" % lam_txt)
    cmap = plt.get_cmap("viridis")
    for j, (lam, tag, lr) in enumerate(lam_runs):
        fs = first_swing(lr)
        if fs is None or not lr.has("E3"):
            msg("fig6: %s has no FL swing / E3, skipping" %
                os.path.basename(lr.path))
            continue
        _, _, j0, j1 = fs
        lt = lr.get("t")
        le3 = lr.get("E3")[j0:j1]
        lm = np.isfinite(le3)
        ax.plot((lt[j0:j1] - lt[j0])[lm], le3[lm], lw=1.3, ls="--",
                color=cmap(j / max(1, len(lam_runs) - 1) * 0.85),
                label="‖E₃‖_F, λ=%s" % tag)
    ax.set_xlabel("time since FL lift-off (t₀ = %.3f s) [s]" % t[i0])
    ax.set_ylabel("Frobenius norm [–]")
    ax.set_ylim(bottom=0)
    ax.set_xlim(0, tt[-1] if tt.size else 1)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=9, loc="best")
    ax.set_title("Fig. 6 – swing distortion over the first left-front swing "
                 "(from %s.csv)\nmean ‖E₂‖_F = %.3f, mean ‖E₃‖_F = %.3f"
                 % (src, np.nanmean(e2), np.nanmean(e3)), fontsize=10)
    fig.tight_layout()
    save(fig, outdir, fname)


# --------------------------------------------------------------------------
# Overview dashboard for method 3
# --------------------------------------------------------------------------
def overview(runs, outdir):
    fname = "overview.png"
    key = "method3"
    if key not in runs:
        msg("skip %s: method3.csv missing" % fname)
        return
    r = runs[key]
    if not r.has("t"):
        msg("skip %s: method3.csv has no t column" % fname)
        return
    t = r.get("t")
    fig, axes = plt.subplots(2, 2, figsize=(12, 7.5), sharex=True)
    swing = r.get("swing_leg")

    def shade(ax):
        if swing is None:
            return
        for leg_i, leg in enumerate(LEGS):
            for (a, b, _, _) in intervals(swing == leg_i, t):
                ax.axvspan(a, b, color=LEG_COLORS[leg], alpha=0.08, lw=0)

    def empty(ax, what):
        ax.text(0.5, 0.5, "no data (%s)" % what, transform=ax.transAxes,
                ha="center", va="center", color="0.4")
        msg("overview: missing %s, panel left empty" % what)

    # base x
    ax = axes[0, 0]
    if r.has("base_x"):
        shade(ax)
        ax.plot(t, r.get("base_x") * 100, color="tab:green", lw=1.5,
                label="base x")
        if r.has("cog_x_d"):
            ax.plot(t, r.get("cog_x_d") * 100, "k--", lw=1.0,
                    label="COG x desired")
        ax.legend(fontsize=8, loc="upper left")
    else:
        empty(ax, "base_x")
    ax.set_ylabel("x [cm]")
    ax.set_title("Base forward progress")
    # roll / pitch
    ax = axes[0, 1]
    if r.has("roll") or r.has("pitch"):
        shade(ax)
        for c, col in [("roll", "tab:blue"), ("pitch", "tab:orange")]:
            if r.has(c):
                ax.plot(t, np.degrees(r.get(c)), color=col, lw=1.2, label=c)
        ax.legend(fontsize=8, loc="upper left")
    else:
        empty(ax, "roll/pitch")
    ax.set_ylabel("angle [deg]")
    ax.set_title("Base roll / pitch")
    # stability margin on swing ticks
    ax = axes[1, 0]
    if r.has("stability_margin") and swing is not None:
        sm = r.get("stability_margin") * 1000
        for leg_i, leg in enumerate(LEGS):
            m = swing == leg_i
            if m.any():
                y = np.where(m, sm, np.nan)
                ax.plot(t, y, color=LEG_COLORS[leg], lw=1.3,
                        label="%s swing" % leg.upper())
        m = swing >= 0
        if m.any():
            k = np.nanargmin(np.where(m, sm, np.nan))
            ax.plot(t[k], sm[k], "kx", ms=8,
                    label="min %.1f mm" % sm[k])
        ax.axhline(0, color="k", lw=0.8)
        ax.set_ylim(bottom=min(0, np.nanmin(np.where(m, sm, np.nan)) * 1.1)
                    if m.any() else 0)
        ax.set_ylim(top=np.nanmax(np.where(m, sm, np.nan)) * 1.3
                    if m.any() else 1)
        ax.legend(fontsize=8, loc="upper center", ncol=5)
    else:
        empty(ax, "stability_margin/swing_leg")
    ax.set_ylabel("support-triangle margin [mm]")
    ax.set_xlabel("time [s]")
    ax.set_title("Static stability margin (swing ticks only)")
    # contact forces
    ax = axes[1, 1]
    any_f = False
    for leg in LEGS:
        if r.has(leg + "_force"):
            ax.plot(t, r.get(leg + "_force"), color=LEG_COLORS[leg], lw=1.0,
                    label=leg.upper())
            any_f = True
    if any_f:
        ax.legend(fontsize=8, loc="upper right", ncol=4)
        ax.set_ylim(bottom=min(0, ax.get_ylim()[0]))
    else:
        empty(ax, "L_force")
    ax.set_ylabel("normal contact force [N]")
    ax.set_xlabel("time [s]")
    ax.set_title("Contact forces per leg")
    for a in axes.flat:
        a.grid(alpha=0.3)
    fig.suptitle("Overview – method 3 (eq. 23, λ=0.05); background tint = "
                 "swing leg (FL blue, FR orange, HL green, HR red)",
                 fontsize=12)
    fig.tight_layout()
    save(fig, outdir, fname)


def summary_legs(outdir, key):
    """The run's leg names (summary.json "legs"), LittleDog's when absent."""
    try:
        with open(os.path.join(outdir, "summary.json")) as f:
            for run in json.load(f):
                if run.get("controller") == key and run.get("legs"):
                    return run["legs"]
    except (OSError, ValueError):
        pass
    return LEGS


def commanded(r):
    """Whether the run was driven by commands (the paper's walk holds one forward speed)."""
    return all(r.has(c) for c in ("cmd_vx", "cmd_vy", "cmd_wz", "base_vx", "base_vy", "base_wz")) and (
        np.ptp(r.get("cmd_vx")) > 1e-9 or np.nanmax(np.abs(r.get("cmd_vy"))) > 0 or
        np.nanmax(np.abs(r.get("cmd_wz"))) > 0)


def top_view(runs, outdir):
    """Base path with heading arrows, the landed footholds, and the support polygon at each
    lift-off (issue 17), for every commanded run."""
    for key, r in runs.items():
        if not commanded(r) or not r.has("base_x", "base_y", "yaw"):
            continue
        legs = summary_legs(outdir, key)
        fig, ax = plt.subplots(figsize=(7.5, 7.5))
        x, y, yaw, t = r.get("base_x"), r.get("base_y"), r.get("yaw"), r.get("t")
        ax.plot(x, y, color="k", lw=1.2, label="base path")
        step = max(1, len(t) // 40)
        ax.quiver(x[::step], y[::step], np.cos(yaw[::step]), np.sin(yaw[::step]), angles="xy",
                  scale_units="xy", scale=40, width=0.003, color="0.3", label="heading")
        cmap = plt.get_cmap("tab10")
        feet = [(leg, r.get(leg + "_x"), r.get(leg + "_y")) for leg in legs if r.has(leg + "_x", leg + "_y")]
        lift = r.get("lift_off") if r.has("lift_off") else None
        if lift is not None and feet:
            for k in np.flatnonzero(lift > 0)[::2]:
                stance = [i for i, leg in enumerate(legs) if r.has(leg + "_stance") and r.get(leg + "_stance")[k] > 0]
                if len(stance) >= 3:
                    pts = np.array([[feet[i][1][k], feet[i][2][k]] for i in stance])
                    c = pts.mean(axis=0)
                    order = np.argsort(np.arctan2(pts[:, 1] - c[1], pts[:, 0] - c[0]))
                    poly = pts[order]
                    ax.fill(poly[:, 0], poly[:, 1], color="tab:blue", alpha=0.04, lw=0)
        path = os.path.join(outdir, key + "_footholds.csv")
        if os.path.exists(path):
            with open(path) as f:
                rows = list(csv.DictReader(f))
            for i, leg in enumerate(legs):
                pts = [(float(q["x"]), float(q["y"])) for q in rows if int(q["leg"]) == i]
                if pts:
                    p = np.array(pts)
                    ax.plot(p[:, 0], p[:, 1], LEG_MARKERS.get(leg, "o"), color=cmap(i % 10), ms=4, ls="none",
                            label="%s footholds" % leg)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
        ax.set_title("Top view – %s: base path, heading, footholds, support polygons (tint)" % key, fontsize=10)
        fig.tight_layout()
        save(fig, outdir, "top_view_%s.png" % key)


def gait_period(outdir, key):
    """A gait cycle's length from the landed steps (one leg's lift-offs), or None."""
    path = os.path.join(outdir, key + "_footholds.csv")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rows = [q for q in csv.DictReader(f) if int(q["leg"]) == 0]
    lifts = np.diff([float(q["lift_off"]) for q in rows])
    return float(np.median(lifts)) if len(lifts) else None


def command_tracking(runs, outdir):
    """Commanded (filtered, and its target) against achieved base velocity, heading frame."""
    for key, r in runs.items():
        if not commanded(r):
            continue
        t = r.get("t")
        period = gait_period(outdir, key)
        window = max(1, int(round(period / np.median(np.diff(t))))) if period else 0
        fig, axes = plt.subplots(3, 1, figsize=(10, 7.5), sharex=True)
        for ax, (c, label, unit) in zip(axes, [("vx", "forward", "m/s"), ("vy", "sideways", "m/s"),
                                                ("wz", "yaw rate", "rad/s")]):
            ax.plot(t, r.get("base_" + c), color="tab:green", lw=0.6, alpha=0.5, label="achieved (base)")
            if window > 1 and len(t) > window:
                mean = np.convolve(r.get("base_" + c), np.ones(window) / window, mode="valid")
                ax.plot(t[window // 2:window // 2 + len(mean)], mean, color="tab:red", lw=1.4,
                        label="achieved, mean over a cycle")
            ax.plot(t, r.get("cmd_" + c), color="k", lw=1.3, label="commanded (blended)")
            if r.has("cmd_%s_target" % c):
                ax.plot(t, r.get("cmd_%s_target" % c), "k--", lw=0.8, label="command target")
            ax.set_ylabel("%s [%s]" % (label, unit))
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=8, loc="upper right", ncol=3)
        axes[-1].set_xlabel("time [s]")
        fig.suptitle("Commanded vs achieved body velocity – %s" % key, fontsize=11)
        fig.tight_layout()
        save(fig, outdir, "command_tracking_%s.png" % key)


def summary_field(outdir, key, field):
    """A field of the run's summary.json entry, or None."""
    try:
        with open(os.path.join(outdir, "summary.json")) as f:
            for run in json.load(f):
                if run.get("controller") == key:
                    return run.get(field)
    except (OSError, ValueError):
        pass
    return None


def gait_timeline(runs, outdir):
    """The contact timeline (each leg's planned stance and measured contact) above the forward
    speed, for the gaits that lift more than one leg at a time (issue 19)."""
    for key, r in runs.items():
        gait = summary_field(outdir, key, "gait")
        if gait in (None, "crawl", "wave", "stand") or not r.has("t", "base_vx"):
            continue
        legs = summary_legs(outdir, key)
        t = r.get("t")
        keep = t >= 0
        t = t[keep]
        fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 5.5), sharex=True, gridspec_kw={"height_ratios": [1, 1.2]})
        cmap = plt.get_cmap("tab10")
        for i, leg in enumerate(legs):
            if not r.has(leg + "_stance", leg + "_force"):
                continue
            y = len(legs) - 1 - i
            for (a, b, _, _) in intervals(r.get(leg + "_stance")[keep] > 0.5, t):
                top.broken_barh([(a, b - a)], (y - 0.4, 0.8), color=cmap(i % 10), alpha=0.25, lw=0)
            for (a, b, _, _) in intervals(r.get(leg + "_force")[keep] > 1.0, t):
                top.broken_barh([(a, b - a)], (y - 0.2, 0.4), color=cmap(i % 10), lw=0)
        top.set_yticks(range(len(legs)))
        top.set_yticklabels(list(reversed(legs)))
        top.set_title("Contacts – %s, %s: planned stance (light), measured contact > 1 N (dark)" % (key, gait), fontsize=10)
        vx = r.get("base_vx")[keep]
        bottom.plot(t, vx, color="tab:green", lw=0.6, alpha=0.6, label="base v_x (heading frame)")
        period = gait_period(outdir, key)
        window = max(1, int(round(period / np.median(np.diff(t))))) if period else 0
        if window > 1 and len(t) > window:
            mean = np.convolve(vx, np.ones(window) / window, mode="valid")
            bottom.plot(t[window // 2:window // 2 + len(mean)], mean, color="tab:red", lw=1.4, label="mean over a cycle")
        if r.has("cmd_vx"):
            bottom.plot(t, r.get("cmd_vx")[keep], color="k", lw=1.0, label="commanded")
        speed = summary_field(outdir, key, "speed_m_s")
        if speed is not None:
            bottom.axhline(speed, color="tab:red", ls="--", lw=0.8, label="mean speed %.3f m/s" % speed)
        bottom.set_ylabel("forward speed [m/s]")
        bottom.set_xlabel("time [s]")
        bottom.grid(alpha=0.3)
        bottom.legend(fontsize=8, loc="lower right", ncol=2)
        fig.tight_layout()
        save(fig, outdir, "gait_%s.png" % key)


def main(argv):
    if len(argv) != 2:
        sys.stderr.write("usage: %s OUTDIR\n" % os.path.basename(argv[0]))
        return 2
    outdir = argv[1]
    if not os.path.isdir(outdir):
        sys.stderr.write("error: %s is not a directory\n" % outdir)
        return 2
    global KNEES
    KNEES = knee_columns(outdir)
    runs = load_runs(outdir)
    lam = lambda_runs(outdir)
    if not runs and not lam:
        msg("no controller CSV files in %s, nothing to plot" % outdir)
        return 0
    jobs = [
        ("fig2", lambda: fig2(runs, outdir)),
        ("fig3", lambda: fig3(runs, outdir)),
        ("fig4", lambda: fig45_single(
            runs, outdir, "method2", "fig4_knee_velocities_method2.png",
            "method 2 (eq. 19)", 4)),
        ("fig5", lambda: fig45_single(
            runs, outdir, "method3", "fig5_knee_velocities_method3.png",
            "method 3 (eq. 23, λ=0.05)", 5)),
        ("fig45", lambda: fig45_all(runs, outdir)),
        ("fig6", lambda: fig6(runs, outdir, lam)),
        ("overview", lambda: overview(runs, outdir)),
        ("top_view", lambda: top_view(runs, outdir)),
        ("command_tracking", lambda: command_tracking(runs, outdir)),
        ("gait_timeline", lambda: gait_timeline(runs, outdir)),
    ]
    for name, job in jobs:
        try:
            job()
        except Exception as exc:  # noqa: BLE001 - one bad figure != crash
            plt.close("all")
            msg("skip %s: error while plotting (%s: %s)"
                % (name, type(exc).__name__, exc))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
