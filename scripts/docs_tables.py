#!/usr/bin/env python3
"""The measured tables in docs/ and the README's code examples, generated rather than typed.

Each block of a Markdown file between
    <!-- BEGIN GENERATED name -->   and   <!-- END GENERATED name -->
is written here: a table from the JSON that `legik` commands write (summary.json, sweep.json,
robustness.json), run by this script, or a code example copied from a file the tests compile
and run. A table's numbers then are what the code does, not what someone once typed.

    scripts/docs_tables.py [--legik build/legik] [--check] [--work DIR] [--keep] BLOCK...
    scripts/docs_tables.py --list

BLOCK: a block's name, `fast` (the blocks the ctest docs.tables_fresh checks: about 20 s of
computing) or `all` (the slow studies too: tens of minutes on 2 cores; run them under nice).
--check renders into memory and exits 1, with a diff, when a committed block differs.
--work DIR keeps the commands' outputs there and reuses those already present (one run of a
slow study can then be re-rendered); without it they go to a temporary folder.
Standard library only; any Python 3.9+.
"""
import argparse
import difflib
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# ----------------------------------------------------------------------------- the runs
# name: the legik command line (its --out is added: WORK/name). Figures and the physics-floor
# replay (a wall-time measurement) are left out: only deterministic numbers go into tables.
QUIET = ["--no-figures", "--no-physics-floor"]
RUNS = {
    "compare": ["compare"] + QUIET,
    # The paper's claims are judged on the paper's contact model, the sphere's centre held (as the
    # tests WalkClaims.* do); the default holds its rolling contact point.
    "compare_centre": ["compare", "--contact-point", "centre"] + QUIET,
    "compare_centre_literal": ["compare", "--contact-point", "centre", "--posture", "literal"] + QUIET,
    "compare_100": ["compare", "--cycles", "100"] + QUIET,
    "robustness": ["robustness", "--controllers", "method1", "method3", "--no-figures"],
    "robustness_torque": ["robustness", "--controllers", "method1", "method3", "--control", "torque", "--no-figures"],
    "sweep_speed": ["sweep", "--periods", "4", "3", "2.5", "2", "1.5", "1.2", "1.0", "0.9", "0.8", "0.7", "0.6",
                    "--strides", "0.08", "0.09", "0.1", "0.12", "--controllers", "method1", "method2", "method3",
                    "adaptive", "--controls", "servo", "torque", "--no-figures"],
    "sweep_static": ["sweep", "--periods", "6", "4", "3", "2.5", "2", "--strides", "0.08", "--controllers", "method1",
                     "method2", "method3", "adaptive", "--controls", "servo", "torque", "--cog-plan", "static",
                     "--feedforward", "none", "--no-figures"],
}
SERVO_TORQUE = [("servo", "method1"), ("servo", "method3"), ("torque", "method1"), ("torque", "method3"),
                ("torque", "adaptive")]
for _control, _method in SERVO_TORQUE:
    RUNS[f"walk5_{_control}_{_method}"] = ["walk", "--control", _control, "--controller", _method, "--cycles", "5"] + QUIET
BOARDS = ["flat", "slope", "steps", "barrier", "gap", "mesa"]
# (label, legik walk arguments) of the terrain walks, each walked by methods 1 and 3.
TERRAIN_WALKS = ([(b, ["--terrain", b]) for b in BOARDS]
                 + [(f"rocks, seed {s}", ["--terrain", "rocks", "--seed", str(s)]) for s in range(1, 6)]
                 + [(f"rocks, seed {s}, map error 0.01", ["--terrain", "rocks", "--seed", str(s), "--map-error", "0.01"])
                    for s in range(1, 4)])


def terrain_run(label, method):
    return "terrain_" + re.sub(r"[^a-z0-9]+", "_", label) + "_" + method


for _label, _args in TERRAIN_WALKS:
    for _method in ("method1", "method3"):
        RUNS[terrain_run(_label, _method)] = ["walk"] + _args + ["--controller", _method] + QUIET
TERRAIN_SPEED_BOARDS = ["flat", "slope", "steps", "barrier", "gap", "rocks", "mesa"]
TERRAIN_PACES = [("6", "0.08"), ("2.5", "0.08"), ("1.2", "0.09")]
for _board in TERRAIN_SPEED_BOARDS:
    for _periods, _strides in ((["6", "2.5"], ["0.08"]), (["1.2"], ["0.09"])):
        RUNS[f"terrain_sweep_{_board}_{_strides[0]}"] = (
            ["sweep", "--terrain", _board, "--periods"] + _periods + ["--strides"] + _strides
            + ["--controllers", "method1", "method3", "--controls", "servo", "torque", "--no-figures"])

# The dynamic gaits (docs/gaits.md, issue 19). The trot's speed targets: torque mode with the
# friction pyramids as hard constraints, at the fastest setups measured to keep the stance slip
# within 5 mm; servo mode and the weighted cones beside them.
GAIT_ROBOTS = {"LittleDog": "robots/littledog/littledog.robot.json", "trotbot": "robots/testbots/trotbot.robot.json"}
TROT_SETUPS = {"LittleDog": ("0.3", "0.1"), "trotbot": ("0.22", "0.2")}
TROT_VARIANTS = [("torque", "method1", "pyramid"), ("torque", "method3", "pyramid"), ("torque", "method3", "weighted"),
                 ("servo", "method1", None), ("servo", "method3", None)]


def gait_run(*parts):
    return "gait_" + "_".join(re.sub(r"[^a-z0-9]+", "", str(p).lower()) for p in parts)


for _robot, (_period, _stride) in TROT_SETUPS.items():
    for _control, _method, _cone in TROT_VARIANTS:
        RUNS[gait_run("trot", _robot, _control, _method, _cone)] = (
            ["walk", "--robot", GAIT_ROBOTS[_robot], "--gait", "trot", "--control", _control, "--controller", _method,
             "--period", _period, "--stride", _stride, "--cycles", "10"]
            + (["--force-cone", _cone] if _cone else []) + QUIET)
# Trotting on commands (the trotbot, the default 0.6 s trot): turning, side steps, an arc.
GAIT_COMMANDS = [("turn 0.5 rad/s", "0:0,0,0.5"), ("turn 1.0 rad/s", "0:0,0,1.0"), ("side 0.1 m/s", "0:0,0.1,0"),
                 ("side 0.2 m/s", "0:0,0.2,0"), ("arc 0.3 m/s, 0.5 rad/s", "0:0.3,0,0.5")]
for _label, _command in GAIT_COMMANDS:
    for _method in ("method1", "method3"):
        RUNS[gait_run("command", _label, _method)] = (
            ["walk", "--robot", GAIT_ROBOTS["trotbot"], "--gait", "trot", "--control", "torque", "--controller", _method,
             "--force-cone", "pyramid", "--command", _command, "--duration", "6"] + QUIET)
# Every two-feet preset from its defaults (0.6 s cycles, the robot's stride), 10 cycles.
GAIT_PRESETS = ["trot", "walking_trot", "pace", "bound"]
for _robot in GAIT_ROBOTS:
    for _gait in GAIT_PRESETS:
        for _control in ("servo", "torque"):
            for _method in ("method1", "method3"):
                RUNS[gait_run("preset", _robot, _gait, _control, _method)] = (
                    ["walk", "--robot", GAIT_ROBOTS[_robot], "--gait", _gait, "--control", _control, "--controller",
                     _method, "--cycles", "10"] + QUIET)

# Sustained loads (issue 18, target 2): 10 % of LittleDog's weight (0.1 × 2.7464 kg × 9.81 =
# 2.694 N; 2.70 N given) on the base for 5 s from t = 1 s, from 8 directions, at the 1.2 s ZMP
# pace (10 cycles) and the paper's 6 s static pace (3 cycles).
SUSTAINED_FORCE = 2.70
SUSTAINED_PACES = [("1.2", "10"), ("6", "3")]
SUSTAINED_DIRECTIONS = [0, 45, 90, 135, 180, 225, 270, 315]


def sustained_run(period, control, method, degrees):
    return f"sustained_{period.replace('.', '_')}_{control}_{method}_{degrees}"


for _period, _cycles in SUSTAINED_PACES:
    for _control in ("servo", "torque"):
        for _method in ("method1", "method3"):
            for _deg in SUSTAINED_DIRECTIONS:
                _fx = SUSTAINED_FORCE * math.cos(math.radians(_deg))
                _fy = SUSTAINED_FORCE * math.sin(math.radians(_deg))
                RUNS[sustained_run(_period, _control, _method, _deg)] = (
                    ["walk", "--period", _period, "--cycles", _cycles, "--control", _control, "--controller", _method,
                     "--push", f"1,{_fx:.4f},{_fy:.4f},5"] + QUIET)

# The biped (issue 21): the bipedbot from its description (the walk gait, 1.6 s cycles, 0.3 m
# stride: the 20 steps of 0.15 m at 0.8 s), and at 0.25 m, 10 cycles = 20 steps.
BIPED = "robots/testbots/bipedbot.robot.json"
BIPED_WALKS = [("0.3", "torque", "method1"), ("0.3", "torque", "method3"), ("0.3", "servo", "method1"),
               ("0.3", "servo", "method3"), ("0.25", "torque", "method1"), ("0.25", "torque", "method3")]


def biped_run(stride, control, method):
    return f"biped_{stride.replace('.', '_')}_{control}_{method}"


for _stride, _control, _method in BIPED_WALKS:
    RUNS[biped_run(_stride, _control, _method)] = (
        ["walk", "--robot", BIPED, "--control", _control, "--controller", _method, "--stride", _stride, "--cycles", "10"]
        + QUIET)


def command_text(run):
    return "legik " + " ".join(RUNS[run])


# ----------------------------------------------------------------------------- formatting
def f(x, digits):
    return "–" if x is None else f"{x:.{digits}f}"


def mm(x, digits):
    return "–" if x is None else f(1e3 * x, digits)


def pct(x, digits=1):
    return "–" if x is None else f(100 * x, digits) + " %"


def table(header, rows):
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines


def by_controller(summary):
    return {m["controller"]: m for m in summary}


def pretty(controller):
    return {"method1": "method 1", "method2": "method 2", "method3": "method 3", "adaptive": "adaptive method 3",
            "adaptive_method3": "adaptive method 3"}.get(controller, controller)


def fell_text(m):
    return m["end"] if m["fell"] else "no"


# ----------------------------------------------------------------------------- the blocks
COMPARE_COLUMNS = [("method1", "method 1 (17)", ""), ("method2", "method 2 (19), literal", " (E₂)"),
                   ("method3", "method 3 (23)", " (E₃)"), ("adaptive_method3", "adaptive 3", " (E₃ at its own λ)"),
                   ("method2_joint_columns", "method 2, joint columns", " (E₂)"),
                   ("method3_lambda0.01", "method 3, λ 0.01", ""), ("method3_lambda0.1", "method 3, λ 0.1", "")]


def render_compare(out):
    runs = by_controller(out["compare"])
    cols = [(runs[key], note) for key, _, note in COMPARE_COLUMNS]
    def row(label, fn):
        return [label] + [fn(m, note) for m, note in cols]
    rows = [
        row("walked / planned [m]", lambda m, n: f"{f(m['distance_m'], 3)} / {f(m['planned_distance_m'], 2)}"),
        row("fell", lambda m, n: fell_text(m)),
        row("COG xy error rms / max [mm]", lambda m, n: f"{mm(m['cog_xy_rms_m'], 2)} / {mm(m['cog_xy_max_m'], 2)}"),
        row("min stability margin [mm]", lambda m, n: mm(m["min_stability_margin_m"], 1)),
        row("LF swing z error rms / max [mm]", lambda m, n: f"{mm(m['lf_swing_z_rms_m'], 2)} / {mm(m['lf_swing_z_max_m'], 2)}"),
        row("**4→3 knee-velocity jump, max [rad/s]**", lambda m, n: f"**{f(m['switch_knee_jump_max_rad_s'], 4)}**"),
        row("median tick change away from every switch [rad/s]", lambda m, n: f(m["median_knee_change_rad_s"], 4)),
        row("jump / median (secondary)", lambda m, n: f(m["switch_jump_ratio"], 1) + "×"),
        row("‖E‖_F mean / max over swings", lambda m, n: f"{f(m['mean_E_fro'], 3)} / {f(m['max_E_fro'], 3)}{n}"),
        row("stance foot slip (contact point), max [mm]", lambda m, n: mm(m["stance_slip_max"], 2)),
        row("stance foot centre travel (rolling), max [mm]", lambda m, n: mm(m["stance_centre_travel_max"], 2)),
        row("stance ticks unloaded", lambda m, n: pct(m["stance_contact_lost"])),
        row("final stance / height error [mm]", lambda m, n: f"{mm(m['final_stance_error'], 1)} / {mm(m['final_height_error'], 1)}"),
        row("peak \\|q̇_r\\| [rad/s] / peak \\|τ\\| [N·m]", lambda m, n: f"{f(m['peak_joint_qdot_rad_s'], 2)} / {f(m['peak_torque_nm'], 2)}"),
        row("saturated ticks", lambda m, n: pct(m["saturated_tick_share"])),
    ]
    return [f"`{command_text('compare')}` (LittleDog, 3 cycles of 6 s, stride 0.08 m, servo mode, λ = 0.05 "
            "unless the column says otherwise):", ""] + table([""] + [h for _, h, _ in COMPARE_COLUMNS], rows)


def render_claims(out):
    c = by_controller(out["compare_centre"])
    lit = by_controller(out["compare_centre_literal"])
    rolling = by_controller(out["compare"])
    m1, m2, m3, ad, jc = (c[k] for k in ("method1", "method2", "method3", "adaptive_method3", "method2_joint_columns"))
    l01, l1 = c["method3_lambda0.01"], c["method3_lambda0.1"]
    jump = lambda m: f(m["switch_knee_jump_max_rad_s"], 3)
    swing = lambda m: mm(m["lf_swing_z_rms_m"], 2)
    margin = lambda m: mm(m["min_stability_margin_m"], 1)
    walked = lambda m: f"{f(m['distance_m'], 3)} of {f(m['planned_distance_m'], 2)} m"
    fell = [k for k, m in c.items() if m["fell"]]
    ratio = lambda a, b: a["switch_knee_jump_max_rad_s"] / b["switch_knee_jump_max_rad_s"]
    def above(r):  # method 2's jump over method 3's: the paper's Figs. 4-5 show it far above
        if r > 2:
            return f"reproduced ({f(r, 1)}× method 3's)"
        return f"partly: {f(r, 1)}× method 3's, not the contrast of Figs. 4–5" if r > 1 else f"not reproduced ({f(r, 1)}×)"
    def below(r):  # method 3's jump over method 2's
        if r < 0.5:
            return f"reproduced ({f(r, 2)}× method 2's)"
        return f"partly ({f(r, 2)}× method 2's)" if r < 1 else f"not reproduced ({f(r, 2)}× method 2's)"
    margins = [m["min_stability_margin_m"] for k, m in c.items() if k != "method2"]
    rows = [
        ["all three controllers walk stably",
         f"3 cycles: {'none falls' if not fell else 'falls: ' + ', '.join(fell)}; the COG ≥ {mm(min(margins), 1)} mm inside "
         f"every support triangle but literal method 2 ({margin(m2)} mm), which walks {walked(m2)}",
         f"reproduced for methods 1 and 3; literal method 2 does not fall but covers "
         f"{f(100 * m2['distance_m'] / m2['planned_distance_m'], 0)} % of the distance"],
        ["method 1 tracks the swing foot best",
         f"LF z rms {swing(m1)} mm vs {swing(m3)} (method 3), {swing(m2)} (method 2 literal)", "reproduced"],
        ["method 2 tracks the swing foot poorly",
         f"literal: {swing(m2)} mm rms of a 25 mm lift, ‖E₂‖_F {f(m2['mean_E_fro'], 2)}; joint columns: {swing(jc)} mm, "
         f"‖E₂‖_F {f(jc['mean_E_fro'], 3)}",
         "literal: reproduced, far more strongly than Fig. 3 (the foot barely lifts); joint columns: not reproduced "
         "(it tracks like method 1)"],
        ["method 2 jumps at contact switches",
         f"{jump(m2)} rad/s (literal), {jump(jc)} (joint columns) vs {jump(m3)} (method 3) and {jump(m1)} (method 1)",
         f"literal: {above(ratio(m2, m3))}; joint columns: {above(ratio(jc, m3))}"],
        ["method 3 with λ = 0.05 is nearly smooth",
         f"{jump(m3)} rad/s, {f(ratio(m3, m1), 1)}× method 1's {jump(m1)}; with the posture level as printed "
         f"(`--posture literal`): {jump(lit['method3'])} vs method 2's {jump(lit['method2'])}",
         f"compensated posture: {below(ratio(m3, m2))}; literal posture: {below(ratio(lit['method3'], lit['method2']))}"],
        ["‖E₃‖ < ‖E₂‖", f"{f(m3['mean_E_fro'], 2)} vs {f(m2['mean_E_fro'], 2)} (literal E₂), means over the sampled swing ticks",
         "reproduced against the literal reading" if m3["mean_E_fro"] < m2["mean_E_fro"] else "not reproduced"],
        ["smaller λ → smaller ‖E₃‖",
         f"mean ‖E₃‖ {f(l01['mean_E_fro'], 3)} (λ 0.01), {f(m3['mean_E_fro'], 3)} (0.05), {f(l1['mean_E_fro'], 3)} (0.1); "
         f"swing z rms {swing(l01)}, {swing(m3)}, {swing(l1)} mm",
         "reproduced" if l01["mean_E_fro"] < m3["mean_E_fro"] < l1["mean_E_fro"] else "not reproduced"],
        ["method 3 needs a tuned λ",
         f"λ 0.01: jump {jump(l01)} rad/s, swing {swing(l01)} mm (near method 1); λ 0.1: swing {swing(l1)} mm, "
         f"margin {margin(l1)} mm", "reproduced"],
        ["varying λ would help (suggested, not done by the paper)",
         f"adaptive: swing {swing(ad)} vs {swing(m3)} mm, jump {jump(ad)} vs {jump(m3)} rad/s (constant λ 0.05)",
         "extension, measured: " + ("better on both" if ad["lf_swing_z_rms_m"] < m3["lf_swing_z_rms_m"]
                                    and ad["switch_knee_jump_max_rad_s"] < m3["switch_knee_jump_max_rad_s"]
                                    else "compare the numbers")],
        ["(the contact model) with rolling contact, the default",
         f"4→3 jumps: method 1 {jump(rolling['method1'])}, method 2 literal {jump(rolling['method2'])}, joint columns "
         f"{jump(rolling['method2_joint_columns'])}, method 3 {jump(rolling['method3'])}, adaptive "
         f"{jump(rolling['adaptive_method3'])} rad/s",
         "holding each foot sphere's rolling contact point instead of its centre changes the switches' jumps more "
         "than the controllers differ: compare the rows above"],
    ]
    return [f"From `{command_text('compare_centre')}` (the paper's contact model: each foot sphere's centre held in "
            f"stance), `{command_text('compare_centre_literal')}` and, last row, `{command_text('compare')}`:", ""] + table(
        ["claim", "our numbers", "verdict"], rows)


def render_long(out):
    runs = by_controller(out["compare_100"])
    keys = [("method1", "method 1"), ("method2", "method 2, literal"), ("method3", "method 3"),
            ("adaptive_method3", "adaptive 3"), ("method2_joint_columns", "method 2, joint columns")]
    def walked(m):
        return f(m["distance_m"], 3) + (f", falls ({m['end']})" if m["fell"] else "")
    def if_walked(text):
        return lambda m: "–" if m["fell"] else text(m)
    rows = [["walked [m]"] + [walked(runs[k]) for k, _ in keys],
            ["final stance / height error [mm]"] + [if_walked(lambda m: f"{mm(m['final_stance_error'], 1)} / {mm(m['final_height_error'], 1)}")(runs[k]) for k, _ in keys],
            ["stance slip (contact point) max [mm]"] + [if_walked(lambda m: mm(m["stance_slip_max"], 1))(runs[k]) for k, _ in keys],
            ["stance centre travel max [mm]"] + [if_walked(lambda m: mm(m["stance_centre_travel_max"], 1))(runs[k]) for k, _ in keys],
            ["targets: 100 cycles / height within 5 mm / stance within 5 mm"] + [
                " / ".join("met" if ok else "**not met**" for ok in (
                    not runs[k]["fell"] and runs[k]["distance_m"] >= 0.9 * runs[k]["planned_distance_m"],
                    not runs[k]["fell"] and abs(runs[k]["final_height_error"]) <= 0.005,
                    not runs[k]["fell"] and runs[k]["final_stance_error"] <= 0.005)) for k, _ in keys]]
    return [f"`{command_text('compare_100')}` (100 cycles, 8 m planned):", ""] + table([""] + [h for _, h in keys], rows)


def render_servo_torque(out):
    ms = [out[f"walk5_{c}_{m}"][0] for c, m in SERVO_TORQUE]
    names = {"method1": "m1", "method3": "m3", "adaptive": "adaptive"}
    header = [""] + [f"{c} {names[m]}" for c, m in SERVO_TORQUE]
    torque = [c == "torque" for c, _ in SERVO_TORQUE]
    rows = [
        ["walked / planned [m]"] + [f"{f(m['distance_m'], 3)} / {f(m['planned_distance_m'], 2)}" for m in ms],
        ["fell"] + [fell_text(m) for m in ms],
        ["COG xy error rms / max [mm]"] + [f"{mm(m['cog_xy_rms_m'], 2)} / {mm(m['cog_xy_max_m'], 2)}" for m in ms],
        ["LF swing z error rms / max [mm]"] + [f"{mm(m['lf_swing_z_rms_m'], 2)} / {mm(m['lf_swing_z_max_m'], 2)}" for m in ms],
        ["stance foot slip (contact point) max [mm]"] + [mm(m["stance_slip_max"], 2) for m in ms],
        ["4→3 torque jump max [N·m] (median change elsewhere)"] + [
            f"{f(m['switch_torque_jump_max_nm'], 3)} ({f(m['median_torque_change_nm'], 4)})" for m in ms],
        ["4→3 contact-force jump max [N]"] + [f(m["switch_force_jump_max_n"], 2) for m in ms],
        ["peak \\|τ\\| [N·m], saturated ticks"] + [f"{f(m['peak_torque_nm'], 3)}, {pct(m['saturated_tick_share'])}" for m in ms],
        ["infeasible planned forces"] + [pct(m["infeasible_force_share"]) if t else "n/a" for m, t in zip(ms, torque)],
    ]
    cmd = "legik walk --control servo|torque --controller method1|method3|adaptive --cycles 5 " + " ".join(QUIET)
    return [f"`{cmd}` (LittleDog, the default gait: stride 0.08 m, 6 s cycle):", ""] + table(header, rows)


def sweep_cell_outcome(p, planned):
    if p["status"] == "walks":
        return f"walked ({f(p['distance_ratio'] * planned, 3)})"
    if p["status"] == "falls":
        t = re.search(r"t = ([0-9.]+) s", p.get("reason", ""))
        return f"fell {t.group(1)} s" if t else "fell"
    return f"{p['status']} ({f(100 * p.get('distance_ratio', 0), 0)} %)"


def find_point(points, control, controller, period, stride):
    for p in points:
        if (p["control"] == control and p["controller"] == controller and abs(p["period_s"] - period) < 1e-9
                and abs(p["stride_m"] - stride) < 1e-9):
            return p
    raise KeyError(f"no sweep point {control} {controller} {period} x {stride}")


def render_static_periods(out):
    points = out["sweep_static"]
    cols = [(c, m) for c in ("servo", "torque") for m in ("method1", "method2", "method3", "adaptive")]
    names = {"method1": "m1", "method2": "m2", "method3": "m3", "adaptive": "adaptive"}
    rows = []
    for period in (6, 4, 3, 2.5, 2):
        cells = []
        for c, m in cols:
            p = find_point(points, c, m, period, 0.08)
            cell = sweep_cell_outcome(p, 5 * 0.08)
            cells.append(f"**{cell}**" if period == 2.5 and p["status"] == "walks" else cell)
        rows.append([f"{period:g} s"] + cells)
    return [f"`{command_text('sweep_static')}` (5 cycles, stride 0.08 m; walked: the distance of the planned "
            "0.40 m, otherwise the fall's time):", ""] + table(["period"] + [f"{c} {names[m]}" for c, m in cols], rows)


SPEED_POINTS = [(4, 0.12), (2.5, 0.08), (1.2, 0.09), (1.0, 0.1), (0.8, 0.1), (0.7, 0.12), (0.6, 0.12)]


def render_speed_points(out, control):
    points = out["sweep_speed"]
    rows = []
    for controller, label in (("method1", "method 1"), ("method3", "method 3"), ("adaptive", "adaptive")):
        for period, stride in SPEED_POINTS:
            p = find_point(points, control, controller, period, stride)
            walks = p["status"] == "walks"
            rows.append([label, f"{period:g} × {stride:g}", p["cog_plan"], f(p["planned_speed_cm_s"], 2),
                         p["status"], f(p["speed_cm_s"], 2) if walks else "–",
                         f"{f(p['cog_rms_mm'], 1)} / {f(p['cog_max_mm'], 1)}", f(p["swing_z_rms_mm"], 1),
                         f(p["stance_slip_max_mm"], 1), f(p["switch_jump_max_rad_s"], 2),
                         f(p["min_stability_margin_mm"], 1), f(100 * p["saturated_share"], 1)])
            if not walks:
                break  # the first grid point of the list that does not walk ends the controller's rows
    header = ["controller", "period × stride [s × m]", "plan", "planned [cm/s]", "outcome", "walked [cm/s]",
              "COG error RMS / max [mm]", "LF swing z RMS [mm]", "stance slip max [mm]", "4→3 knee jump max [rad/s]",
              "min COG margin [mm]", "saturated ticks [%]"]
    return [f"{control.capitalize()} mode, selected points of `{command_text('sweep_speed')}` (5 cycles; \"walks\" = "
            "no fall and ≥ 90 % of the planned distance; each controller's rows end at its first point that does not):",
            ""] + table(header, rows)


def render_speed_targets(out):
    points = out["sweep_speed"]
    cols = [(c, m) for c in ("servo", "torque") for m in ("method1", "method3", "adaptive")]
    names = {"method1": "m1", "method3": "m3", "adaptive": "adaptive"}
    rows = []
    for label, period, stride in (("(1) the user guide's crawl, 3.2 cm/s", 2.5, 0.08), ("(2) ≥ 7.2 cm/s", 1.2, 0.09)):
        cells = []
        for c, m in cols:
            p = find_point(points, c, m, period, stride)
            cells.append(f"{p['status']} ({f(100 * p.get('distance_ratio', 0), 0)} %)")
        rows.append([f"{label}: `--period {period:g} --stride {stride:g}`"] + cells)
    cells = []
    for c, m in cols:
        best, _, _, _ = fastest(points, c, m)
        cells.append("–" if best is None else
                     ("met" if best["planned_speed_cm_s"] >= 11.2 else "not met") + f", up to {f(best['speed_cm_s'], 1)} cm/s")
    rows.append(["(3) the stretch, ≥ 11.2 cm/s (the fastest walk)"] + cells)
    return [f"The speed targets, from the same sweep (`legik walk ... --cycles 5`; in brackets the share of the "
            "planned distance walked):", ""] + table(["target"] + [f"{c} {names[m]}" for c, m in cols], rows)


def fastest(points, control, controller):
    mine = [p for p in points if p["control"] == control and p["controller"] == controller]
    walking = [p for p in mine if p["status"] == "walks"]
    if not walking:
        return None, None, 0, len(mine)
    best = max(walking, key=lambda p: (p["planned_speed_cm_s"], -p["period_s"]))
    failing = [p["planned_speed_cm_s"] for p in mine if p["status"] != "walks"]
    below = [p["planned_speed_cm_s"] for p in walking if not failing or p["planned_speed_cm_s"] < min(failing)]
    return best, (max(below) if below else None), len(walking), len(mine)


def render_speed_fastest(out):
    points = out["sweep_speed"]
    rows = []
    for controller, label in (("method1", "method 1"), ("method2", "method 2"), ("method3", "method 3"),
                              ("adaptive", "adaptive method 3")):
        cells = [label]
        counts = []
        for control in ("servo", "torque"):
            best, all_up_to, n, total = fastest(points, control, controller)
            counts.append((n, total))
            if best is None:
                cells.append("none")
            else:
                text = (f"{f(best['planned_speed_cm_s'], 1)} cm/s, {best['period_s']:g} s × {best['stride_m']:g} m "
                        f"(all up to {f(all_up_to, 1) if all_up_to else '–'})")
                cells.append(text)
            if control == "servo":
                cells.append(f"`legik walk --controller {controller} --period {best['period_s']:g} --stride "
                             f"{best['stride_m']:g} --cycles 5`" if best else "–")
        cells.append(f"{counts[0][0]} / {counts[1][0]} of {counts[0][1]}")
        rows.append(cells)
    return [f"`{command_text('sweep_speed')}`: \"fastest\" is the fastest grid point that walks, \"all up to\" the "
            "speed below which every grid point walks:", ""] + table(
        ["controller", "servo: fastest (all up to)", "command", "torque: fastest (all up to)", "walks, servo / torque"], rows)


def render_robustness(out):
    reports = out["robustness"] + out["robustness_torque"]
    dirs = []
    for p in reports[0]["pushes"]:
        if p["direction_deg"] not in dirs:
            dirs.append(p["direction_deg"])
    rows = []
    for r in reports:
        for phase, label in (("mid_swing", "mid-swing"), ("four_leg_stance", "four-leg stance")):
            ps = [p for p in r["pushes"] if p["phase"] == phase]
            if ps:
                rows.append([f"{pretty(r['controller'])}, {r['control']}, {label}"] + [f(p["largest_dv_m_s"], 3) for p in ps])
    r0 = reports[0]
    lines = [f"`{command_text('robustness')}` and `{command_text('robustness_torque')}` (a push gives the {f(r0['mass_kg'], 2)} kg robot's centre of mass a "
             f"velocity change Δv over {r0['push_duration_s']:g} s, the force m Δv / d on the base; bisection to "
             "2/2⁷ = 0.016 m/s; direction 0° = forward, 90° = left):", ""]
    lines += table(["largest Δv survived [m/s]"] + [f"{d:g}°" for d in dirs], rows)
    lines += [""] + [f"- {pretty(r['controller'])}, {r['control']}: smallest over all {f(r['min_dv_m_s'], 3)} m/s "
                     f"({f(r['mass_kg'] * r['min_dv_m_s'], 3)} N·s, {f(r['min_survived_N'], 1)} N for "
                     f"{r['push_duration_s']:g} s); lowest floor friction that still walks {f(r['lowest_friction'], 3)} "
                     f"({r['walks']} walks)" for r in reports]
    return lines


def render_terrain(out):
    rows = []
    for method in ("method1", "method3"):
        for label, _ in TERRAIN_WALKS:
            m = out[terrain_run(label, method)][0]
            met = not m["fell"] and m["distance_m"] >= 0.9 * m["planned_distance_m"]
            clearance = ("–" if m["min_swing_clearance_m"] is None else
                         f"{mm(m['min_swing_clearance_m'], 1)} / {mm(m['min_planned_swing_clearance_m'], 1)}")
            rows.append([label, pretty(method), m["end"] if m["fell"] else "walked", f(m["duration_s"], 1),
                         f"{f(m['distance_m'], 3)} / {f(m['planned_distance_m'], 2)}", mm(m["stance_slip_max"], 1),
                         clearance, m["early_touchdowns"], "yes" if met else "**no**"])
    header = ["board", "controller", "result", "time [s]", "distance / planned [m]", "foot slip (contact point) max [mm]",
              "min clearance real / planned [mm]", "early touch-downs", "target met"]
    return ["`legik walk --terrain BOARD --controller method1|method3 [--seed S] [--map-error 0.01] "
            + " ".join(QUIET) + "` (LittleDog, servo mode, 6 s × 0.08 m; the cycles that cross the board; target: "
            "no fall and ≥ 90 % of the board's length):", ""] + table(header, rows)


def render_terrain_speed(out):
    rows = []
    for board in TERRAIN_SPEED_BOARDS:
        points = out[f"terrain_sweep_{board}_0.08"] + out[f"terrain_sweep_{board}_0.09"]
        for control in ("servo", "torque"):
            for controller in ("method1", "method3"):
                cells = []
                for period, stride in TERRAIN_PACES:
                    p = find_point(points, control, controller, float(period), float(stride))
                    if p["status"] == "walks":
                        cells.append(f"walks, slip {f(p['stance_slip_max_mm'], 0)} mm")
                    else:
                        cells.append(f"**{p['status']}** ({f(100 * p.get('distance_ratio', 0), 0)} %)")
                rows.append([board, control, pretty(controller)] + cells)
    header = ["board", "mode", "controller", "6 s × 0.08 m (1.3 cm/s)", "2.5 s × 0.08 m (3.2 cm/s)", "1.2 s × 0.09 m (7.5 cm/s)"]
    return ["`legik sweep --terrain BOARD --periods 6 2.5 --strides 0.08 --controllers method1 method3 --controls "
            "servo torque --no-figures` and the same with `--periods 1.2 --strides 0.09` (the cycles that cross each "
            "board, rocks seed 1; \"walks\" = no fall and ≥ 90 % of the distance; in brackets the share walked when it "
            "does not; slip: the stance contact points' sliding):", ""] + table(header, rows)


def code_block(path, language):
    """The lines of `path` between its `README example begin` and `README example end` markers."""
    def render(_):
        with open(os.path.join(ROOT, path), encoding="utf-8") as src:
            text = src.read().splitlines()
        begin = [i for i, line in enumerate(text) if "README example begin" in line]
        end = [i for i, line in enumerate(text) if "README example end" in line]
        if len(begin) != 1 or len(end) != 1 or end[0] < begin[0]:
            raise SystemExit(f"{path}: needs one 'README example begin' line and one 'README example end' line after it")
        return [f"```{language}"] + text[begin[0] + 1:end[0]] + ["```"]
    return render


def render_sustained(out):
    header = ["pace", "mode", "method"] + [f"{d}°" for d in SUSTAINED_DIRECTIONS]
    rows = []
    for period, _ in SUSTAINED_PACES:
        for control in ("servo", "torque"):
            for method in ("method1", "method3"):
                cells = []
                for deg in SUSTAINED_DIRECTIONS:
                    m = out[sustained_run(period, control, method, deg)][0]
                    share = m["distance_m"] / m["planned_distance_m"] if m["planned_distance_m"] else 0.0
                    cells.append(f"fell {m['end'].split('= ')[-1]}" if m["fell"] else f"{f(100 * share, 0)} %")
                rows.append([f"{period} s", control, pretty(method)] + cells)
    cmd = (f"legik walk --period P --cycles N --control C --controller M --push 1,FX,FY,5 "
           f"(|F| = {SUSTAINED_FORCE:.2f} N, 10 % of LittleDog's weight, for 5 s; 0° pushes forward, 90° to the left)")
    return [f"`{cmd}`; each cell the distance walked, of the planned:", ""] + table(header, rows)


def render_biped(out):
    header = ["step [m]", "mode", "method", "walked / planned [m]", "fell", "speed [m/s]", "COG xy rms [mm]",
              "stance slip max [mm]", "heading error end [°]"]
    rows = []
    for stride, control, method in BIPED_WALKS:
        m = out[biped_run(stride, control, method)][0]
        rows.append([f(float(stride) / 2, 3), control, pretty(method),
                     f"{f(m['distance_m'], 3)} / {f(m['planned_distance_m'], 2)}", fell_text(m), f(m["speed_m_s"], 3),
                     mm(m["cog_xy_rms_m"], 2), mm(m["stance_slip_max"], 1), f(m["final_heading_error_rad"] * 57.29578, 1)])
    cmd = f"legik walk --robot {BIPED} --control C --controller M --stride S --cycles 10"
    return [f"`{cmd}` (the walk gait, 1.6 s cycles: 0.8 s per step; a step is half the stride):", ""] + table(header, rows)


class Block:
    def __init__(self, name, doc, runs, render, fast):
        self.name, self.doc, self.runs, self.render, self.fast = name, doc, runs, render, fast


def render_trot_targets(out):
    header = ["robot, cycle × stride", "mode", "cones", "method", "speed [m/s]", "stance slip max [mm]",
              "cone usage max", "pyramids short", "roll / pitch rms [°]", "fell"]
    rows = []
    for robot, (period, stride) in TROT_SETUPS.items():
        for control, method, cone in TROT_VARIANTS:
            m = out[gait_run("trot", robot, control, method, cone)][0]
            torque = control == "torque"
            rows.append([f"{robot}, {period} s × {stride} m", control, cone or "–", pretty(method), f(m["speed_m_s"], 3),
                         mm(m["stance_slip_max"], 1), f(m["cone_usage_max"], 3) if torque else "–",
                         pct(m["cone_fallback_tick_share"], 2) if cone == "pyramid" else "–",
                         f"{f(m['roll_rms_rad'] * 57.29578, 1)} / {f(m['pitch_rms_rad'] * 57.29578, 1)}", fell_text(m)])
    cmd = "legik walk --robot R --gait trot --control C --controller M --period P --stride S --cycles 10 [--force-cone K]"
    return [f"`{cmd}`; speed: the mean over the cycles after the first; cone usage: max ‖f_t‖ / (μ f_n) of the planned "
            "forces over every tick; pyramids short: the ticks with three or more feet loaded whose pyramids could not "
            "carry the base's wrench (the relaxed solve's forces then, inside the pyramids):", ""] + table(header, rows)


def render_trot_commands(out):
    header = ["command", "method", "commanded (v_x, v_y, ω_z)", "achieved", "stance slip max [mm]", "fell"]
    rows = []
    for label, _ in GAIT_COMMANDS:
        for method in ("method1", "method3"):
            m = out[gait_run("command", label, method)][0]
            seg = next((g for g in m["command_segments"] if any(abs(c) > 0 for c in g["commanded"])), None)
            triple = lambda v: "(" + ", ".join(f(x, 3) for x in v) + ")"
            rows.append([label, pretty(method), triple(seg["commanded"]) if seg else "–", triple(seg["achieved"]) if seg else "–",
                         mm(m["stance_slip_max"], 1), fell_text(m)])
    cmd = ("legik walk --robot robots/testbots/trotbot.robot.json --gait trot --control torque --controller M "
           "--force-cone pyramid --command 0:VX,VY,WZ --duration 6")
    return [f"`{cmd}` (the default 0.6 s trot; achieved: the base's twist in its heading frame, averaged over whole "
            "cycles after the command's blend):", ""] + table(header, rows)


def render_gait_presets(out):
    variants = [(c, m) for c in ("servo", "torque") for m in ("method1", "method3")]
    header = ["robot", "gait"] + [f"{c} {pretty(m)}" for c, m in variants]
    rows = []
    for robot in GAIT_ROBOTS:
        for gait in GAIT_PRESETS:
            cells = []
            for control, method in variants:
                m = out[gait_run("preset", robot, gait, control, method)][0]
                cells.append(f"fell {m['end'].split('= ')[-1]}" if m["fell"] else f"{f(m['speed_m_s'], 3)} m/s")
            rows.append([robot, gait] + cells)
    cmd = "legik walk --robot R --gait G --control C --controller M --cycles 10"
    return [f"`{cmd}` (each preset's defaults: 0.6 s cycles, the robot's stride; a walk that finishes shows its mean "
            "speed, one that falls when):", ""] + table(header, rows)


BLOCKS = [
    Block("readme.cpp_example", "README.md", [], code_block("examples/quick_start/main.cpp", "cpp"), True),
    Block("readme.python_example", "README.md", [], code_block("tests/python/quick_start.py", "python"), True),
    Block("python.example", "docs/python.md", [], code_block("tests/python/quick_start.py", "python"), True),
    Block("results.compare", "docs/results.md", ["compare"], render_compare, True),
    Block("results.claims", "docs/results.md", ["compare_centre", "compare_centre_literal", "compare"], render_claims, True),
    Block("results.long_walk", "docs/results.md", ["compare_100"], render_long, False),
    Block("torque.servo_vs_torque", "docs/torque-control.md", [f"walk5_{c}_{m}" for c, m in SERVO_TORQUE],
          render_servo_torque, True),
    Block("torque.static_periods", "docs/torque-control.md", ["sweep_static"], render_static_periods, False),
    Block("speed.servo_sweep", "docs/speed.md", ["sweep_speed"], lambda out: render_speed_points(out, "servo"), False),
    Block("speed.torque_sweep", "docs/speed.md", ["sweep_speed"], lambda out: render_speed_points(out, "torque"), False),
    Block("speed.targets", "docs/speed.md", ["sweep_speed"], render_speed_targets, False),
    Block("speed.fastest", "docs/speed.md", ["sweep_speed"], render_speed_fastest, False),
    Block("robustness.pushes", "docs/robustness.md", ["robustness", "robustness_torque"], render_robustness, False),
    Block("terrain.boards", "docs/terrain.md", [terrain_run(l, m) for l, _ in TERRAIN_WALKS for m in ("method1", "method3")],
          render_terrain, False),
    Block("terrain.speed", "docs/terrain.md",
          [f"terrain_sweep_{b}_{s}" for b in TERRAIN_SPEED_BOARDS for s in ("0.08", "0.09")], render_terrain_speed, False),
    Block("robustness.sustained", "docs/robustness.md",
          [sustained_run(p, c, m, d) for p, _ in SUSTAINED_PACES for c in ("servo", "torque") for m in ("method1", "method3")
           for d in SUSTAINED_DIRECTIONS], render_sustained, False),
    Block("testbots.biped", "docs/testbots.md", [biped_run(*w) for w in BIPED_WALKS], render_biped, False),
    Block("gaits.trot_targets", "docs/gaits.md",
          [gait_run("trot", r, c, m, k) for r in TROT_SETUPS for c, m, k in TROT_VARIANTS], render_trot_targets, False),
    Block("gaits.trot_commands", "docs/gaits.md",
          [gait_run("command", l, m) for l, _ in GAIT_COMMANDS for m in ("method1", "method3")], render_trot_commands, False),
    Block("gaits.presets", "docs/gaits.md",
          [gait_run("preset", r, g, c, m) for r in GAIT_ROBOTS for g in GAIT_PRESETS for c in ("servo", "torque")
           for m in ("method1", "method3")], render_gait_presets, False),
]


# ----------------------------------------------------------------------------- running and writing
def run_legik(legik, run, work):
    out = os.path.join(work, run)
    for name in ("summary.json", "sweep.json", "robustness.json"):
        if os.path.exists(os.path.join(out, name)):
            with open(os.path.join(out, name), encoding="utf-8") as src:
                return json.load(src)
    args = [legik] + RUNS[run] + ["--out", out]
    print("docs_tables: " + " ".join(args[1:]), file=sys.stderr, flush=True)
    proc = subprocess.run(args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    for name in ("summary.json", "sweep.json", "robustness.json"):
        path = os.path.join(out, name)
        if os.path.exists(path):
            # A walk that falls exits non-zero after writing its summary: the table reports the fall.
            for csv in [c for c in os.listdir(out) if c.endswith(".csv") and c != "sweep.csv"]:
                os.remove(os.path.join(out, csv))  # per-tick logs: up to 0.5 GB a long walk, not needed
            with open(path, encoding="utf-8") as src:
                return json.load(src)
    raise SystemExit(f"docs_tables: `{' '.join(args)}` wrote no JSON (exit {proc.returncode}):\n{proc.stderr[-2000:]}")


BLOCK_RE = r"(<!-- BEGIN GENERATED {name} -->\n)(.*?)(<!-- END GENERATED {name} -->)"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("blocks", nargs="*", help="block names, 'fast' or 'all'")
    parser.add_argument("--legik", default=os.path.join(ROOT, "build", "legik"))
    parser.add_argument("--check", action="store_true", help="compare with the committed files instead of writing")
    parser.add_argument("--work", help="folder for the commands' outputs (kept; outputs present are reused)")
    parser.add_argument("--list", action="store_true")
    a = parser.parse_args()
    if a.list:
        for b in BLOCKS:
            print(f"{b.name:26} {b.doc:24} {'fast' if b.fast else 'slow'}  " + "; ".join(command_text(r) for r in b.runs))
        return 0
    names = set(a.blocks or ["fast"])
    chosen = [b for b in BLOCKS if b.name in names or "all" in names or ("fast" in names and b.fast)]
    unknown = names - {b.name for b in BLOCKS} - {"fast", "all"}
    if unknown or not chosen:
        raise SystemExit(f"docs_tables: unknown block(s) {', '.join(sorted(unknown))} (see --list)")
    if any(b.runs for b in chosen) and not os.access(a.legik, os.X_OK):
        raise SystemExit(f"docs_tables: no legik command at {a.legik} (build it, or pass --legik)")
    work = os.path.abspath(a.work) if a.work else tempfile.mkdtemp(prefix="legik-docs-")
    stale = []
    try:
        outputs = {}
        for b in chosen:
            for r in b.runs:
                if r not in outputs:
                    outputs[r] = run_legik(os.path.abspath(a.legik), r, work)
        for b in chosen:
            path = os.path.join(ROOT, b.doc)
            with open(path, encoding="utf-8") as src:
                text = src.read()
            match = re.search(BLOCK_RE.format(name=re.escape(b.name)), text, re.S)
            if not match:
                raise SystemExit(f"docs_tables: {b.doc} has no '<!-- BEGIN GENERATED {b.name} -->' ... "
                                 f"'<!-- END GENERATED {b.name} -->' block")
            body = "\n".join(b.render(outputs)) + "\n"
            if body == match.group(2):
                continue
            if a.check:
                stale.append(b)
                sys.stdout.writelines(difflib.unified_diff(match.group(2).splitlines(True), body.splitlines(True),
                                                           f"{b.doc} ({b.name}, committed)", f"{b.name} (regenerated)"))
            else:
                with open(path, "w", encoding="utf-8") as dst:
                    dst.write(text[:match.start(2)] + body + text[match.end(2):])
                print(f"docs_tables: wrote {b.name} in {b.doc}")
    finally:
        if not a.work:
            shutil.rmtree(work, ignore_errors=True)
    if stale:
        print(f"docs_tables: {len(stale)} block(s) differ from what the code gives now: "
              f"{', '.join(b.name for b in stale)}. Regenerate with\n"
              f"  /usr/bin/python3 scripts/docs_tables.py {' '.join(b.name for b in stale)}\n"
              "and re-read the prose around them.")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
