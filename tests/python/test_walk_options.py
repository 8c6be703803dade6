"""Every option of `legik walk` has a Python spelling in legik.walk (parity kept by CI).

The options are read from `legik walk --help` itself, not from the module: an option added to the
command line without a Python spelling, or without a line in CHANGED below, fails
test_every_cli_option_has_a_python_spelling. Each option's keyword is the flag without its dashes
(--load-ramp: load_ramp; --no-figures: figures=False). For every option the keyword is accepted
and a non-default value is read back from the settings the walk would use; for most, short walks
from Python and from the command line give equal summary.json metrics (the walk is
deterministic, and both parse the options with the same library code)."""
import json
import math
import os
import re
import subprocess

import pytest

import legik
from conftest import LITTLEDOG, SOURCE_DIR, SUMMARY_KEYS, requires_sim

HEXAPOD = os.path.join(SOURCE_DIR, "robots", "testbots", "hexapod.robot.json")


def cli_walk_flags(cli):
    """The long options `legik walk --help` lists, as printed (--load-ramp, --no-figures, ...)."""
    text = subprocess.run([cli, "walk", "--help"], check=True, capture_output=True, text=True).stdout
    flags = re.findall(r"^\s+(?:-\w,)?(--[a-z][a-z0-9-]*)", text, flags=re.M)
    return [f for f in flags if f != "--help"]


def keyword(flag):
    name = flag[2:]
    if name.startswith("no-"):  # a flag on by default: --no-figures is figures=False
        name = name[3:]
    return name.replace("-", "_")


def write_path(tmp_path):
    path = tmp_path / "square.path.json"
    path.write_text(json.dumps({"poses": [[0.05, 0.0, 0.0], [0.05, 0.05, 0.0]]}))
    return str(path)


# keyword -> (keyword arguments with a non-default value, settings key, value read back). The
# other arguments are what the option needs to apply (a terrain for --clearance, ...).
def changed(tmp_path):
    return {
        "robot": ({"robot": HEXAPOD}, "robot", "hexapod"),
        "controller": ({"controller": "method1"}, "controller", "method1"),
        "control": ({"control": "torque"}, "control", "torque"),
        "load_ramp": ({"load_ramp": 0.05}, "torque_load_ramp", 0.05),
        "knee_guard": ({"knee_guard": 0.1}, "torque_knee_guard", 0.1),
        "joint_damping": ({"joint_damping": 0.02}, "torque_joint_damping", 0.02),
        "lambda": ({"lambda_": 0.02}, "lambda", 0.02),
        "lambda_max": ({"lambda_max": 0.1}, "lambda_max", 0.1),
        "epsilon": ({"epsilon": 0.02}, "epsilon", 0.02),
        "cycles": ({"cycles": 2}, "cycles", 2),
        "terrain": ({"terrain": "steps"}, "terrain", lambda map: map is not None and map.heights.max() > 0.01),
        "seed": ({"terrain": "rocks", "map_error": 0.005, "seed": 7}, "map_error_seed", 7),
        "map_error": ({"terrain": "rocks", "map_error": 0.005}, "map_error", 0.005),
        "clearance": ({"terrain": "steps", "clearance": 0.02}, "terrain_clearance", 0.02),
        "period": ({"period": 3.0}, "period", 3.0),
        "stride": ({"stride": 0.06}, "stride", 0.06),
        "lift": ({"lift": 0.02}, "lift", 0.02),
        "margin": ({"margin": 0.01}, "margin", 0.01),
        "swing_fraction": ({"swing_fraction": 0.6}, "swing_fraction", 0.6),
        "gait": ({"gait": "wave"}, "gait", "wave"),
        "gait_phases": ({"gait": "custom", "gait_phases": [0.0, 0.25, 0.5, 0.75], "gait_swing": 0.2}, "gait_phases",
                        [0.0, 0.25, 0.5, 0.75]),
        "gait_swing": ({"gait": "custom", "gait_phases": [0.0, 0.25, 0.5, 0.75], "gait_swing": [0.2, 0.2, 0.2, 0.2]},
                       "gait_swing", [0.2] * 4),
        "command": ({"command": [(0.0, 0.02, 0.0, 0.0), "2:0,0.01,0"]}, "commands", [[0, 0.02, 0, 0], [2, 0, 0.01, 0]]),
        "goal": ({"goal": (0.1, 0.02, 0.1)}, "goal", [[0.1, 0.02, 0.1]]),
        "path": ({"path": write_path(tmp_path)}, "goal", [[0.05, 0.0, 0.0], [0.05, 0.05, 0.0]]),
        "duration": ({"command": "0:0.02,0,0", "duration": 3.0}, "duration", 3.0),
        "contact_point": ({"contact_point": "centre"}, "rolling_contact", False),
        "joint_limits": ({"joint_limits": "all"}, "joint_limits", "all"),
        "force_cone": ({"force_cone": "pyramid"}, "torque_force_cone", "pyramid"),
        "knee_branch": ({"knee_branch": 0.1}, "knee_branch", 0.1),
        "footholds": ({"footholds": "mid_stance"}, "footholds", "mid_stance"),
        "step_feedback": ({"step_feedback": 0.1}, "step_feedback", 0.1),
        "feedforward": ({"feedforward": "gravity"}, "servo_feedforward", "gravity"),
        "cog_plan": ({"cog_plan": "zmp"}, "cog_plan", "zmp"),
        "push": ({"push": (1.0, 10.0, -5.0, 0.1)}, "pushes", [[1.0, 10.0, -5.0, 0.1]]),
        "friction": ({"friction": 0.5}, "floor_friction", 0.5),
        "method2_swing": ({"method2_swing": "joint_columns"}, "method2_swing", "joint_columns"),
        "posture": ({"posture": "literal"}, "posture", "literal"),
        "out": ({"out": str(tmp_path / "walk")}, "out", str(tmp_path / "walk")),
        "figures": ({"figures": True}, "figures", True),
        "physics_floor": ({"physics_floor": True}, "physics_floor", True),
        "video": ({"video": str(tmp_path / "walk.mp4")}, "video", str(tmp_path / "walk.mp4")),
    }


def test_every_cli_option_has_a_python_spelling(cli, robot, tmp_path):
    requires_sim()
    flags = cli_walk_flags(cli)
    assert len(flags) > 30 and "--control" in flags and "--no-figures" in flags  # the help was read
    table = changed(tmp_path)
    default = legik.walk_settings(robot)
    for flag in flags:
        name = keyword(flag)
        assert name in table, f"`legik walk {flag}` has no line in CHANGED (and maybe no Python spelling {name}=)"
        arguments, key, expected = table[name]
        arguments = dict(arguments)
        robot_arg = arguments.pop("robot", robot)
        settings = legik.walk_settings(robot_arg, **arguments)  # accepted: no "unknown setting"
        got = settings[key]
        if callable(expected):
            assert expected(got), (flag, got)
        else:
            assert got == expected, (flag, got)
            assert got != default[key], (flag, "the value read back is the default")
    # The table names only real options: each line is an option of the command line.
    assert {keyword(f) for f in flags} == set(table)
    # The options of the shared table are the module's (walk_option_names) and the command's, in order.
    assert [keyword(f) for f in flags if f != "--video"] == legik.walk_option_names()


def test_bad_values_get_the_command_lines_message(cli, robot):
    requires_sim()
    cases = [
        (["--control", "servos"], {"control": "servos"}),
        (["--push", "1,2,3"], {"push": "1,2,3"}),
        (["--command", "0:0.1"], {"command": "0:0.1"}),
        (["--goal", "1,2"], {"goal": "1,2"}),
        (["--duration", "2"], {"duration": 2.0}),
        (["--footholds", "middle"], {"footholds": "middle"}),
        (["--map-error", "0.01"], {"map_error": 0.01}),
    ]
    for args, keywords in cases:
        out = subprocess.run([cli, "walk", "--no-figures", "--out", "unused", *args], capture_output=True, text=True)
        assert out.returncode != 0, args
        with pytest.raises(legik.InvalidArgument) as caught:
            legik.walk_settings(robot, **keywords)
        assert str(caught.value) in out.stderr, (args, str(caught.value), out.stderr)
    with pytest.raises(TypeError, match="setting 'push' takes"):
        legik.walk_settings(robot, push=3)
    with pytest.raises(ValueError, match="each 'push' is 4 numbers"):
        legik.walk_settings(robot, push=(1.0, 2.0))


# Short walks (a few seconds of gait time each) given the same options both ways. Python's tuples
# and lists are written as the command line's texts with 17 digits, so the same doubles arrive.
WALKS = [
    ("torque mode, pushed, load ramp, knee guard, joint damping",
     ["--controller", "method1", "--control", "torque", "--period", "3", "--cycles", "1", "--push", "1.5,8,-4,0.1",
      "--load-ramp", "0.08", "--knee-guard", "0.15", "--joint-damping", "0.01"],
     dict(controller="method1", control="torque", period=3.0, cycles=1, push=[(1.5, 8.0, -4.0, 0.1)], load_ramp=0.08,
          knee_guard=0.15, joint_damping=0.01)),
    ("a command timeline, mid-stance footholds, step feedback, duration",
     ["--command", "0:0.02,0,0", "1.5:0.01,0.01,0.05", "--period", "2", "--duration", "3", "--footholds", "mid_stance",
      "--step-feedback", "0.05", "--swing-fraction", "0.6"],
     dict(command=[(0, 0.02, 0, 0), (1.5, 0.01, 0.01, 0.05)], period=2.0, duration=3.0, footholds="mid_stance",
          step_feedback=0.05, swing_fraction=0.6)),
    ("a goal, the sphere's centre held, friction, feed-forward",
     ["--controller", "adaptive", "--goal", "0.04,0.01,0.1", "--period", "2", "--duration", "3", "--contact-point",
      "centre", "--friction", "0.6", "--feedforward", "gravity", "--lambda-max", "0.08", "--epsilon", "0.03"],
     dict(controller="adaptive", goal=(0.04, 0.01, 0.1), period=2.0, duration=3.0, contact_point="centre",
          friction=0.6, feedforward="gravity", lambda_max=0.08, epsilon=0.03)),
    ("a custom gait, method 2's joint columns, the literal posture, lambda, stride, lift, margin",
     ["--controller", "method2", "--gait", "custom", "--gait-phases", "0,0.5,0.25,0.75", "--gait-swing", "0.2",
      "--period", "2", "--cycles", "1", "--method2-swing", "joint_columns", "--posture", "literal", "--lambda", "0.03",
      "--stride", "0.05", "--lift", "0.02", "--margin", "0.012", "--cog-plan", "zmp"],
     dict(controller="method2", gait="custom", gait_phases=[0, 0.5, 0.25, 0.75], gait_swing=0.2, period=2.0, cycles=1,
          method2_swing="joint_columns", posture="literal", lambda_=0.03, stride=0.05, lift=0.02, margin=0.012,
          cog_plan="zmp")),
    ("a terrain with map error and clearance, the wave gait on the hexapod",
     ["--robot", HEXAPOD, "--terrain", "rocks", "--seed", "3", "--map-error", "0.003", "--clearance", "0.015",
      "--gait", "wave", "--cycles", "1", "--period", "3"],
     dict(robot=HEXAPOD, terrain="rocks", seed=3, map_error=0.003, clearance=0.015, gait="wave", cycles=1, period=3.0)),
]


@pytest.mark.parametrize("what,args,keywords", WALKS, ids=[w[0].split(",")[0] for w in WALKS])
def test_short_walks_equal_the_command_lines(cli, robot, tmp_path, what, args, keywords):
    requires_sim()
    keywords = dict(keywords)
    robot_arg = keywords.pop("robot", LITTLEDOG)
    out = tmp_path / "cli"
    subprocess.run([cli, "walk", "--no-figures", "--no-physics-floor", "--out", str(out), *args], check=True,
                   capture_output=True)
    summary = json.loads((out / "summary.json").read_text())[0]
    walked = legik.walk(robot_arg, out=str(tmp_path / "py"), **keywords)
    for key, field in SUMMARY_KEYS.items():
        if summary[key] is None:
            assert math.isnan(walked[field]), (what, key)
        else:
            assert walked[field] == summary[key], (what, key)
    # out= writes the command's files: the same CSV log and footholds, byte for byte.
    name = walked["controller"]
    for file in (f"{name}.csv", f"{name}_footholds.csv"):
        assert (tmp_path / "py" / file).read_bytes() == (out / file).read_bytes(), (what, file)
    python_summary = json.loads((tmp_path / "py" / "summary.json").read_text())[0]
    assert {k: v for k, v in python_summary.items() if k in SUMMARY_KEYS} == \
           {k: v for k, v in summary.items() if k in SUMMARY_KEYS}


def test_path_file_walks_as_the_command_line(cli, tmp_path):
    requires_sim()
    path = write_path(tmp_path)
    args = ["--path", path, "--period", "2", "--duration", "2.5"]
    subprocess.run([cli, "walk", "--no-figures", "--no-physics-floor", "--out", str(tmp_path), *args], check=True,
                   capture_output=True)
    summary = json.loads((tmp_path / "summary.json").read_text())[0]
    from_file = legik.walk(LITTLEDOG, path=path, period=2.0, duration=2.5)
    # The same poses given directly (path= or goal= a list of poses) walk the same walk.
    poses = [(0.05, 0.0, 0.0), (0.05, 0.05, 0.0)]
    from_list = legik.walk(LITTLEDOG, goal=poses, period=2.0, duration=2.5)
    for key in ("goal_distance_m", "goal_heading_error_rad", "distance_m", "cog_xy_rms_m", "base_drift_m"):
        assert from_file[SUMMARY_KEYS[key]] == summary[key], key
        assert from_list[SUMMARY_KEYS[key]] == summary[key], key


def test_program_options(robot, tmp_path, monkeypatch):
    requires_sim()
    # physics_floor: MuJoCo replaying the torques alone is timed (0 when not asked for).
    timed = legik.walk(robot, period=2.0, physics_floor=True)
    assert timed["physics_floor_time"] > 0 and timed["floor_ratio"] > 0
    # figures: the command's figure script writes its PNGs into out (needs matplotlib).
    pytest.importorskip("matplotlib")
    legik.walk(robot, period=2.0, out=str(tmp_path / "figs"), figures=True)
    assert any(name.endswith(".png") for name in os.listdir(tmp_path / "figs"))
    with pytest.raises(legik.InvalidArgument, match="needs out="):
        legik.walk(robot, period=2.0, figures=True)
    # video: reaches the renderer, which needs ffmpeg (a video takes a minute: not made here).
    monkeypatch.setenv("PATH", "")
    with pytest.raises(RuntimeError, match="ffmpeg not found"):
        legik.walk(robot, period=2.0, video=str(tmp_path / "v.mp4"))
