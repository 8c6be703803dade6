"""C++ exceptions arrive as Python exceptions with the same one-line message."""
import os
import subprocess

import numpy as np
import pytest

import legik
from conftest import LITTLEDOG


def bad_files(tmp_path):
    bad_json = tmp_path / "bad.robot.json"
    bad_json.write_text("{ not json")
    missing_field = tmp_path / "missing.robot.json"
    missing_field.write_text('{"name": "x"}')
    return [str(tmp_path / "nonexistent.robot.json"), str(bad_json), str(missing_field)]


def test_bad_description_raises_the_cpp_message(tmp_path, reference):
    for path in bad_files(tmp_path):
        expected = reference(path)["error"]
        with pytest.raises(legik.ModelError) as caught:
            legik.RobotDescription.load(path)
        assert str(caught.value) == expected
        assert isinstance(caught.value, RuntimeError)
        assert "\n" not in expected and path in expected


def test_bad_urdf_raises_model_error(tmp_path):
    urdf = tmp_path / "bad.urdf"
    urdf.write_text('<robot name="r"><link name="a"/><joint name="j" type="revolute"><parent link="a"/>'
                    '<child link="missing"/></joint></robot>')
    with pytest.raises(legik.ModelError, match=str(urdf)):
        legik.load_urdf(str(urdf))


def test_invalid_argument_is_a_value_error_with_the_cli_message(robot, cli, tmp_path):
    if not legik.has_sim:
        pytest.skip("no sim layer")
    with pytest.raises(ValueError) as caught:
        legik.walk(robot, stride=-0.05)
    assert isinstance(caught.value, legik.InvalidArgument)
    out = subprocess.run([cli, "walk", "--stride", "-0.05", "--no-figures", "--out", str(tmp_path)],
                         capture_output=True, text=True)
    assert out.returncode != 0
    assert str(caught.value) in out.stderr + out.stdout
    with pytest.raises(ValueError, match="unknown controller 'bogus'"):
        legik.walk(robot, controller="bogus")
    with pytest.raises(ValueError, match="unknown setting 'strid'"):
        legik.walk(robot, strid=0.05)
    with pytest.raises(TypeError, match="setting 'stride'"):
        legik.walk(robot, stride="far")


def test_model_lookups_and_indices(model):
    with pytest.raises(legik.ModelError, match="nope"):
        model.joint_index("nope")
    data = legik.Data(model)
    with pytest.raises(ValueError, match="frame index 999 out of range"):
        legik.frame_jacobian(model, data, 999)
    with pytest.raises(ValueError, match="another model"):
        other = legik.load_urdf(os.path.join(os.path.dirname(LITTLEDOG), "..", "testbots", "hexapod.urdf"))
        legik.center_of_gravity(model, legik.Data(other))
    with pytest.raises(ValueError, match="TaskStack"):
        legik.TaskStack(0, 1, 1, 1)
    p = legik.PseudoInverse(2, 3)
    with pytest.raises(ValueError, match="factorize"):
        p.solve(np.zeros(2))
    with pytest.raises(ValueError):
        p.set_matrix(np.zeros((3, 3)))  # above capacity
