"""legik.robustness, legik.sweep and legik.describe against the commands they mirror: the same
library functions, so small runs give equal JSON (the walks are deterministic), and the same
report and description file."""
import json
import os
import subprocess

import pytest

import legik
from conftest import LITTLEDOG, SOURCE_DIR, requires_sim


def test_robustness_equals_the_command_line(cli, tmp_path):
    requires_sim()
    # One direction, one bisection step, 2 s cycles: 8 short walks.
    subprocess.run([cli, "robustness", "--controllers", "method1", "--directions", "90", "--iterations", "1",
                    "--period", "2", "--max-dv", "0.5", "--no-figures", "--out", str(tmp_path)],
                   check=True, capture_output=True)
    expected = json.loads((tmp_path / "robustness.json").read_text())
    got = legik.robustness(LITTLEDOG, controllers=["method1"], directions=[90], iterations=1, period=2.0,
                           max_dv=0.5, out=str(tmp_path / "py"))
    assert got == expected
    assert json.loads((tmp_path / "py" / "robustness.json").read_text()) == expected
    report = got[0]
    assert report["controller"] == "method1" and {p["phase"] for p in report["pushes"]} == {"mid_swing", "four_leg_stance"}
    with pytest.raises(legik.InvalidArgument, match="unknown controller"):
        legik.robustness(LITTLEDOG, controllers=["method9"])


def test_sweep_equals_the_command_line(cli, tmp_path):
    requires_sim()
    args = ["--periods", "2.5", "--strides", "0.08", "0.06", "--controllers", "method1", "--controls", "servo", "torque",
            "--cycles", "1"]
    subprocess.run([cli, "sweep", *args, "--no-figures", "--out", str(tmp_path)], check=True, capture_output=True)
    expected = json.loads((tmp_path / "sweep.json").read_text())
    got = legik.sweep(LITTLEDOG, periods=[2.5], strides=[0.08, 0.06], controllers=["method1"],
                      controls=["servo", "torque"], cycles=1, out=str(tmp_path / "py"))
    assert got == expected and len(got) == 4
    assert (tmp_path / "py" / "sweep.csv").read_bytes() == (tmp_path / "sweep.csv").read_bytes()
    assert {(p["control"], p["stride_m"]) for p in got} == {(c, s) for c in ("servo", "torque") for s in (0.08, 0.06)}
    # The walk options apply to every point (here a stride the grid overrides, and the COG plan).
    static = legik.sweep(LITTLEDOG, periods=[2.5], strides=[0.08], controllers=["method1"], cycles=1, cog_plan="static")
    assert static[0]["cog_plan"] == "static"
    assert {p["gait"] for p in got} == {"crawl"}  # the robot's own gait, resolved
    gaits = legik.sweep(LITTLEDOG, periods=[0.6], strides=[0.08], controllers=["method3"], controls=["torque"], cycles=1,
                        gaits=["trot", "walking_trot"])
    assert [p["gait"] for p in gaits] == ["trot", "walking_trot"]
    with pytest.raises(legik.InvalidArgument, match="at least one value"):
        legik.sweep(LITTLEDOG, periods=[])
    with pytest.raises(legik.InvalidArgument, match="unknown gait 'bogus'"):
        legik.sweep(LITTLEDOG, gaits=["bogus"])


def test_describe_equals_the_command_line(cli, tmp_path):
    urdf = os.path.join(SOURCE_DIR, "robots", "littledog", "littledog.urdf")
    out = subprocess.run([cli, "describe", urdf, "--out", str(tmp_path / "cli" / "dog.robot.json")], check=True,
                         capture_output=True, text=True).stdout
    described = legik.describe(urdf, out=tmp_path / "py" / "dog.robot.json")
    # The report is the command's, less its last line (what it wrote).
    assert str(described) + "wrote" == out[:out.rindex("wrote") + len("wrote")]
    assert (tmp_path / "py" / "dog.robot.json").read_text() == (tmp_path / "cli" / "dog.robot.json").read_text()
    assert len(described.legs) == 4 and described.legs[0].knee_joint == "fl_knee"
    assert described.description.name == "littledog" and described.mass == pytest.approx(2.746, abs=5e-4)
    # The file written loads as a walk's robot.
    robot = legik.RobotDescription.load(str(tmp_path / "py" / "dog.robot.json"))
    assert robot.stance_joints(robot.build_model()).shape == (12,)
    with pytest.raises(legik.InvalidArgument, match="exists: pass --force"):
        legik.describe(urdf, out=tmp_path / "py" / "dog.robot.json")
    legik.describe(urdf, out=tmp_path / "py" / "dog.robot.json", force=True)
    two_legs = os.path.join(SOURCE_DIR, "tests", "cli", "two_legs.urdf")
    assert len(legik.describe(two_legs).legs) == 2  # described, but a description needs three legs to be written
    with pytest.raises(legik.InvalidArgument, match="at least three"):
        legik.describe(two_legs, out=tmp_path / "two.robot.json")
    with pytest.raises(legik.ModelError):
        legik.describe(tmp_path / "missing.urdf")
