"""Shared fixtures: where the sources, the CLI and the C++ reference helper are (set by ctest)."""
import json
import os
import subprocess

import numpy as np
import pytest

import legik

SOURCE_DIR = os.environ.get("LEGIK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
LITTLEDOG = os.path.join(SOURCE_DIR, "robots", "littledog", "littledog.robot.json")


@pytest.fixture(scope="session")
def robot():
    return legik.RobotDescription.load(LITTLEDOG)


@pytest.fixture()
def model(robot):
    return robot.build_model()


def _tool(variable):
    path = os.environ.get(variable)
    if not path or not os.path.exists(path):
        pytest.skip(f"{variable} is not set (run the tests through ctest)")
    return path


@pytest.fixture(scope="session")
def cli():
    """The `legik` command line program."""
    return _tool("LEGIK_CLI")


@pytest.fixture(scope="session")
def reference():
    """Runs the C++ helper legik_kinematics_reference and returns its JSON output."""
    helper = _tool("LEGIK_KINEMATICS_REFERENCE")

    def run(robot_file, q=None):
        args = [helper, robot_file]
        if q is not None:
            numbers = [*q.joints, *q.base_position, *q.base_orientation]
            args += [repr(float(x)) for x in numbers]  # repr round-trips a double exactly
        out = subprocess.run(args, capture_output=True, text=True, check=False)
        return json.loads(out.stdout)

    return run


def random_configuration(model, rng):
    """Joints inside their limits (or ±1 rad when unlimited), any base pose."""
    lo = np.maximum(model.lower_limits, -1.0)
    hi = np.minimum(model.upper_limits, 1.0)
    joints = lo + (hi - lo) * rng.random(model.joint_count)
    quaternion = rng.normal(size=4)
    return legik.Configuration(joints, rng.normal(size=3) * 0.1, quaternion / np.linalg.norm(quaternion))


def requires_sim():
    if not legik.has_sim:
        pytest.skip("legik was built without the MuJoCo layer (LEGIK_BUILD_SIM=OFF)")
