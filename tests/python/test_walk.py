"""legik.walk from Python against `legik walk` (the walk is deterministic), its time series,
and the GIL being released while it runs."""
import json
import math
import subprocess
import threading
import time

import numpy as np
import pytest

import legik
from conftest import LITTLEDOG, SUMMARY_KEYS, TIMINGS, requires_sim


@pytest.fixture(scope="module")
def walked():
    requires_sim()
    return legik.walk(legik.RobotDescription.load(LITTLEDOG), controller="method3", cycles=1)


def test_same_metrics_as_the_command_line(walked, cli, tmp_path):
    subprocess.run([cli, "walk", "--cycles", "1", "--no-figures", "--robot", LITTLEDOG, "--out", str(tmp_path)],
                   check=True, capture_output=True)
    summary = json.loads((tmp_path / "summary.json").read_text())[0]
    assert set(summary) == set(SUMMARY_KEYS) | TIMINGS  # a new summary field needs a line above
    # Same library code, same inputs, deterministic MuJoCo, doubles written to round-trip: equal.
    for key, field in SUMMARY_KEYS.items():
        if summary[key] is None:  # NaN (e.g. a terrain metric on the flat floor) is null in JSON
            assert math.isnan(walked[field]), key
        else:
            assert walked[field] == summary[key], key
    assert walked["wall_time"] > 0 and walked["physics_floor_time"] == 0  # physics_floor=False by default


def test_log_time_series(walked, robot):
    log = walked["log"]
    T = len(log["t"])
    n = len(walked["joint_names"])
    assert n == 12 and T > 0
    # The gait's 6 s (+ settling logged before t = 0 or not) at the 500 Hz control rate.
    np.testing.assert_allclose(np.diff(log["t"]), 1 / 500, rtol=1e-9)
    assert log["cog"].shape == (T, 3) and log["cog_desired"].shape == (T, 3)
    assert log["foot"].shape == (T, 4, 3) and log["stance"].shape == (T, 4) and log["stance"].dtype == bool
    assert log["joint_qdot"].shape == (T, n) and log["torque"].shape == (T, n)
    assert log["swing_leg"].dtype.kind == "i"
    assert walked["duration"] == pytest.approx(log["t"][-1] - log["t"][0], abs=2 / 500)
    # Two fields recomputed from the series: the planned distance and the peak joint velocity.
    assert np.abs(log["joint_qdot"]).max() == walked["peak_joint_qdot"]
    swinging = log["swing_leg"] >= 0
    assert np.all(log["stance"][swinging, log["swing_leg"][swinging]] == False)  # noqa: E712
    assert walked["settings"]["stride"] == robot.gait.stride and walked["settings"]["cycles"] == 1


def test_settings_override_the_defaults(robot):
    requires_sim()
    settings = legik.walk_settings(robot, "adaptive", 2, stride=0.06, **{"lambda": 0.02})
    assert settings["controller"] == "adaptive_method3"
    assert settings["stride"] == 0.06 and settings["lambda"] == 0.02 and settings["cycles"] == 2
    assert legik.walk_settings(robot, lambda_=0.03)["lambda"] == 0.03


def test_walk_releases_the_gil(robot):
    requires_sim()
    gaps, done = [], threading.Event()
    timing = {}

    def run():
        start = time.perf_counter()
        legik.walk(robot, cycles=2)
        timing["walk"] = time.perf_counter() - start
        done.set()

    walker = threading.Thread(target=run)
    last = time.perf_counter()
    walker.start()
    while not done.is_set():  # Python code running in this thread meanwhile
        now = time.perf_counter()
        gaps.append(now - last)
        last = now
    walker.join()
    # Holding the GIL, the walk would stall this loop for its whole duration (one gap ~ the walk).
    # Released, the loop only waits for the GIL hand-overs around the call (5 ms switch interval)
    # and the scheduler: the longest gap stays far below the walk's time.
    assert len(gaps) > 1000
    assert max(gaps) < 0.5 * timing["walk"], (max(gaps), timing["walk"])


def test_fast_crawl_settings_walk_as_the_command_line(robot, cli, tmp_path):
    # The dynamic COG plan and the servo feed-forward by name, as `legik walk --cog-plan zmp
    # --feedforward dynamics` (the swing fraction given to both: the CLI's zmp default is 0.7).
    requires_sim()
    options = dict(period=2.5, swing_fraction=0.7, cog_plan="zmp", servo_feedforward="dynamics")
    settings = legik.walk_settings(robot, "method3", 1, **options)
    assert settings["cog_plan"] == "zmp" and settings["servo_feedforward"] == "dynamics"
    walked = legik.walk(robot, "method3", 1, **options)
    subprocess.run([cli, "walk", "--cycles", "1", "--period", "2.5", "--swing-fraction", "0.7", "--cog-plan", "zmp",
                    "--feedforward", "dynamics", "--no-figures", "--robot", LITTLEDOG, "--out", str(tmp_path)],
                   check=True, capture_output=True)
    summary = json.loads((tmp_path / "summary.json").read_text())[0]
    assert not walked["fell"]
    for key in ("distance_m", "cog_xy_rms_m", "stance_slip_max", "peak_torque_nm"):
        assert walked[SUMMARY_KEYS[key]] == summary[key], key
    with pytest.raises(legik.InvalidArgument, match="bogus"):
        legik.walk_settings(robot, cog_plan="bogus")


def test_torque_knee_guard_settings(robot):
    requires_sim()
    settings = legik.walk_settings(robot, torque_knee_guard=0.1, torque_knee_guard_stiffness=2.0)
    assert settings["torque_knee_guard"] == 0.1 and settings["torque_knee_guard_stiffness"] == 2.0
    assert legik.walk_settings(robot)["torque_knee_guard"] == 0.2  # the default (docs/torque-control.md)
    with pytest.raises(legik.InvalidArgument, match="knee guard"):
        legik.walk_settings(robot, torque_knee_guard=float("nan"))
