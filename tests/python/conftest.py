"""Shared fixtures: where the sources, the CLI and the C++ reference helper are (set by ctest)."""
import json
import os
import subprocess

import numpy as np
import pytest

import legik

SOURCE_DIR = os.environ.get("LEGIK_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
LITTLEDOG = os.path.join(SOURCE_DIR, "robots", "littledog", "littledog.robot.json")

# summary.json key -> metrics dict key (the WalkMetrics field). Timings differ run to run.
SUMMARY_KEYS = {
    "controller": "controller", "lambda": "lambda", "duration_s": "duration", "distance_m": "distance",
    "planned_distance_m": "planned_distance", "fell": "fell", "cog_xy_rms_m": "cog_rms", "cog_xy_max_m": "cog_max",
    "min_stability_margin_m": "min_stability_margin", "lf_swing_z_rms_m": "lf_swing_z_rms",
    "lf_swing_z_max_m": "lf_swing_z_max", "switch_knee_jumps_rad_s": "switch_jumps",
    "switch_knee_jump_max_rad_s": "switch_jump_max", "median_knee_change_rad_s": "median_knee_change",
    "switch_jump_ratio": "switch_jump_ratio", "mean_E_fro": "mean_E", "max_E_fro": "max_E",
    "peak_joint_qdot_rad_s": "peak_joint_qdot", "saturated_tick_share": "saturated_share",
    "max_constraint_residual": "max_constraint_residual", "control": "control",
    "switch_torque_jump_max_nm": "switch_torque_jump_max", "median_torque_change_nm": "median_torque_change",
    "switch_force_jump_max_n": "switch_force_jump_max", "peak_torque_nm": "peak_torque",
    "infeasible_force_share": "infeasible_force_share", "stance_slip_max": "stance_slip_max",
    "stance_contact_lost": "stance_contact_lost", "final_stance_error": "final_stance_error",
    "final_height_error": "final_height_error", "gait_reduced_margins": "gait_reduced_margins",
    "gait_rejected_measurements": "gait_rejected_measurements", "gait_smallest_margin_m": "gait_smallest_margin",
    "min_swing_clearance_m": "min_swing_clearance", "min_planned_swing_clearance_m": "min_planned_swing_clearance",
    "early_touchdowns": "early_touchdowns",
    "physics_warnings": "physics_warnings",
    "end": "end", "legs": "leg_names", "knee_joints": "knee_joints",
    "gait": "gait", "stance_centre_travel_max": "stance_centre_travel_max", "clamped_commands": "clamped_commands",
    "deferred_commands": "deferred_commands",
    "joint_limit_tick_share": "joint_limit_share", "joints_held_max": "joints_held_max",
    "joint_stop_tick_share": "joint_stop_share", "max_stop_depth": "max_stop_depth",
    "cone_usage_max": "cone_usage_max", "cone_fallback_tick_share": "cone_fallback_share",
    "smallest_command_scale": "smallest_command_scale", "foothold_fallbacks": "foothold_fallbacks",
    "command_segments": "command_segments", "final_heading_error_rad": "final_heading_error",
    "heading_error_rms_rad": "heading_error_rms", "goal_distance_m": "goal_distance",
    "goal_heading_error_rad": "goal_heading_error", "goal_reached_time_s": "goal_reached_time",
    "base_drift_m": "base_drift", "turned_rad": "turned",
    "speed_m_s": "speed", "roll_rms_rad": "roll_rms", "pitch_rms_rad": "pitch_rms",
}
TIMINGS = {"wall_time_s", "real_time_factor", "physics_floor_s", "wall_over_physics_floor"}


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
