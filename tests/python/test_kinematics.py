"""Kinematics through the bindings against the C++ library run directly (exactly equal: same
compiled code, doubles passed and printed so they round-trip), against `legik kinematics`, and
against central finite differences computed in numpy."""
import re
import subprocess

import numpy as np
import pytest

import legik
from conftest import LITTLEDOG, random_configuration


def evaluate(model, q):
    data = legik.Data(model)
    legik.forward_kinematics(model, data, q)
    legik.center_of_gravity(model, data)
    return data


def test_equals_the_cpp_library_bit_for_bit(robot, model, reference):
    rng = np.random.default_rng(7)
    for _ in range(3):
        q = random_configuration(model, rng)
        data = evaluate(model, q)
        cpp = reference(LITTLEDOG, q)
        assert cpp["joint_names"] == model.joint_names
        assert cpp["total_mass"] == model.total_mass
        np.testing.assert_array_equal(data.cog, cpp["cog"])
        np.testing.assert_array_equal(data.frame_positions, cpp["frame_positions"])
        np.testing.assert_array_equal(legik.cog_jacobian(model, data), cpp["cog_jacobian"])
        feet = robot.foot_frames(model)
        for frame, J in zip(feet, cpp["foot_jacobians"]):
            np.testing.assert_array_equal(legik.frame_position_jacobian(model, data, frame), J)
        np.testing.assert_array_equal(legik.frame_jacobian(model, data, feet[0]), cpp["first_foot_frame_jacobian"])


def test_matches_the_kinematics_command(robot, model, cli):
    out = subprocess.run([cli, "kinematics", "--robot", LITTLEDOG], capture_output=True, text=True, check=True).stdout
    printed = {m[0]: np.array(m[1:], float) for m in re.findall(r"^(\w+)\s+(\S+)\s+(\S+)\s+(\S+)$", out, re.M)}
    q = legik.Configuration.neutral(model)
    q.joints = robot.stance_joints(model)
    q.base_position = [0.0, 0.0, legik.standing_height(model, robot, q.joints)]
    data = evaluate(model, q)
    # The command prints 5 decimals: agreement to half a unit of the last digit, 5e-6 m.
    for leg, frame in zip(robot.legs, robot.foot_frames(model)):
        np.testing.assert_allclose(data.frame_positions[frame], printed[leg.name], rtol=0, atol=5e-6 + 1e-12)
    np.testing.assert_allclose(data.cog, printed["COG"], rtol=0, atol=5e-6 + 1e-12)
    assert f"mass {model.total_mass:.4f} kg" in out
    assert f"base height {q.base_position[2]:.4f} m" in out


def skew(w):
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def rotation(w):
    """exp([w]x) by Rodrigues' formula, independent of the library's integrate()."""
    angle = np.linalg.norm(w)
    if angle == 0:
        return np.eye(3)
    K = skew(w / angle)
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def perturbed(model, q, k, h):
    """q moved by h along velocity coordinate k of v = [qdot_r; pdot_b; omega_b] (world base)."""
    n = model.joint_count
    p = q.copy()
    if k < n:
        joints = p.joints.copy()
        joints[k] += h
        p.joints = joints
    elif k < n + 3:
        p.base_position[k - n] += h
    else:
        w = np.zeros(3)
        w[k - n - 3] = h
        p.base_orientation = rotation(w) @ q.base_rotation  # world-frame angular velocity: left product
    return p


def so3_log(R):
    angle = np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))
    if angle < 1e-12:
        return np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]]) / 2
    return angle / (2 * np.sin(angle)) * np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])


# Central differences with h = 1e-6: truncation h^2/6 |x'''| ~ 1e-13 for positions of O(0.3 m)
# moved by O(1) rad; rounding eps |x| / h ~ 2.2e-16 * 0.3 / 1e-6 ~ 7e-11. 1e-8 is 100x above both.
H = 1e-6
TOLERANCE = 1e-8


def test_jacobians_against_finite_differences(robot, model):
    rng = np.random.default_rng(11)
    q = random_configuration(model, rng)
    data = evaluate(model, q)
    feet = robot.foot_frames(model)
    body = model.frame_bodies[feet[2]]
    offset = np.array([0.01, -0.02, 0.03])
    analytic = {
        "cog": legik.cog_jacobian(model, data),
        "foot": legik.frame_position_jacobian(model, data, feet[1]),
        "point": legik.point_jacobian(model, data, body, legik.point_position(data, body, offset)),
        "frame": legik.frame_jacobian(model, data, feet[3]),
    }

    def quantities(configuration):
        d = evaluate(model, configuration)
        return {"cog": d.cog.copy(), "foot": d.frame_positions[feet[1]].copy(),
                "point": legik.point_position(d, body, offset), "frame": d.frame_rotations[feet[3]].copy()}

    for k in range(model.velocity_count):
        plus, minus = quantities(perturbed(model, q, k, H)), quantities(perturbed(model, q, k, -H))
        for name in ("cog", "foot", "point"):
            np.testing.assert_allclose(analytic[name][:, k], (plus[name] - minus[name]) / (2 * H), rtol=0, atol=TOLERANCE,
                                       err_msg=f"{name} column {k}")
        np.testing.assert_allclose(analytic["frame"][3:, k], so3_log(plus["frame"] @ minus["frame"].T) / (2 * H),
                                   rtol=0, atol=TOLERANCE, err_msg=f"frame angular column {k}")
    np.testing.assert_array_equal(analytic["frame"][:3], legik.frame_position_jacobian(model, data, feet[3]))
    J_B = legik.base_jacobian(model)
    np.testing.assert_array_equal(J_B, np.hstack([np.zeros((6, model.joint_count)), np.eye(6)]))


def test_layouts_views_and_out(model):
    data = evaluate(model, legik.Configuration.neutral(model))
    J = legik.cog_jacobian(model, data)
    assert J.shape == (3, model.velocity_count) and J.flags.f_contiguous  # Eigen's column-major layout

    out = np.zeros((3, model.velocity_count), order="F")
    assert legik.cog_jacobian(model, data, out=out) is out  # written in place
    np.testing.assert_array_equal(out, J)
    with pytest.raises(ValueError, match="Fortran order"):
        legik.cog_jacobian(model, data, out=np.zeros((3, model.velocity_count)))  # C order: refused, not copied

    view = data.frame_positions
    assert not view.flags.writeable
    before = view.copy()
    q = legik.Configuration.neutral(model)
    q.base_position[:] = [1.0, 2.0, 3.0]  # a writable view of the C++ vector
    np.testing.assert_array_equal(q.base_position, [1, 2, 3])
    legik.forward_kinematics(model, data, q)
    np.testing.assert_allclose(view - before, np.tile([1.0, 2.0, 3.0], (model.frame_count, 1)), atol=1e-15)
    # The (N, 3, 3) view reads the column-major 3x3 blocks as R[k, i, j].
    R = data.body_rotations[3]
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)


def test_configuration_orientation_forms(model):
    q = legik.Configuration.neutral(model)
    w = np.array([0.3, -0.2, 0.5])
    R = rotation(w)
    q.base_orientation = R
    np.testing.assert_allclose(q.base_rotation, R, atol=1e-15)
    wxyz = q.base_orientation
    q2 = legik.Configuration.neutral(model)
    q2.base_orientation = wxyz
    np.testing.assert_allclose(q2.base_rotation, R, atol=1e-15)
    angle = np.linalg.norm(w)
    np.testing.assert_allclose(abs(wxyz[0]), np.cos(angle / 2), atol=1e-15)  # w first
    with pytest.raises(ValueError, match="not a rotation"):
        q.base_orientation = 2 * np.eye(3)
    with pytest.raises(ValueError, match="joints has 3 entries, expected 12"):
        q.joints = np.zeros(3)
