"""Torque control from Python: ContactConsistentTorques against a KKT solve in numpy (the
minimum-norm torques of M a + h = S^T tau + Jc^T f), and the LocomotionTorqueController's tick
on LittleDog standing: its M and h equal to the dynamics functions', its stance rows to the
feet's Jacobians, and its torques and forces satisfying the equation of motion."""
import numpy as np
import pytest

import legik


def random_problem(rng, n, k):
    nv = n + 6
    A = rng.normal(size=(nv, nv))
    M = A @ A.T + nv * np.eye(nv)
    return M, rng.normal(size=nv), rng.normal(size=(3 * k, nv)), rng.normal(size=nv)


def kkt_minimum_norm_torques(M, h, Jc, a, n):
    """min |tau|^2 subject to S^T tau + Jc^T f = M a + h: the KKT system [[W, A^T], [A, 0]]."""
    nv, m = M.shape[0], Jc.shape[0]
    A = np.hstack([np.vstack([np.eye(n), np.zeros((6, n))]), Jc.T])  # nv x (n + 3k)
    W = np.zeros((n + m, n + m))
    W[:n, :n] = np.eye(n)
    K = np.block([[W, A.T], [A, np.zeros((nv, nv))]])
    x = np.linalg.lstsq(K, np.concatenate([np.zeros(n + m), M @ a + h]), rcond=None)[0]
    return x[:n], x[n:n + m]


# Two point contacts or more: Q_u^T S^T then has full row rank (the joints reach every
# contact-free motion) and the equation of motion holds exactly.
@pytest.mark.parametrize("k", [2, 3, 4])
def test_minimum_norm_torques_are_the_kkt_solution(k):
    rng = np.random.default_rng(10 + k)
    n = 12
    solver = legik.ContactConsistentTorques(n, 4)
    for _ in range(3):
        M, h, Jc, a = random_problem(rng, n, k)
        result = solver.solve(M, h, Jc, a)
        tau, f = kkt_minimum_norm_torques(M, h, Jc, a, n)
        assert result.contact_count == k and result.status == legik.SolveStatus.ok
        np.testing.assert_allclose(result.tau, tau, rtol=1e-9, atol=1e-9 * np.abs(tau).max())
        np.testing.assert_allclose(result.forces, f, rtol=1e-9, atol=1e-9 * max(1.0, np.abs(f).max()))
        S = np.vstack([np.eye(n), np.zeros((6, n))])
        residual = M @ a + h - S @ result.tau - Jc.T @ result.forces
        assert np.abs(residual).max() < 1e-9 and result.residual < 1e-9
        # The cone checks read the forces as given.
        for c, check in enumerate(result.contacts):
            fz, fxy = result.forces[3 * c + 2], np.hypot(*result.forces[3 * c:3 * c + 2])
            assert check.normal == pytest.approx(fz) and check.tangential == pytest.approx(fxy)
            assert check.pushing == (fz >= 0) and check.in_cone == (fxy <= fz)


def test_in_flight_the_torques_are_least_squares():
    # No contact: the base rows cannot be produced by joint torques; tau is the joint rows of
    # M a + h and the residual is the base rows' norm.
    rng = np.random.default_rng(4)
    M, h, Jc, a = random_problem(rng, 12, 0)
    result = legik.ContactConsistentTorques(12, 4).solve(M, h, Jc, a)
    b = M @ a + h
    assert result.status == legik.SolveStatus.singular and result.contact_count == 0
    np.testing.assert_allclose(result.tau, b[:12], rtol=1e-12, atol=1e-12)
    assert result.residual == pytest.approx(np.linalg.norm(b[12:]), rel=1e-9)


def test_torque_limits_clamp_the_command():
    rng = np.random.default_rng(5)
    solver = legik.ContactConsistentTorques(12, 4)
    solver.set_torque_limits(np.full(12, 0.1))
    result = solver.solve(*random_problem(rng, 12, 2))
    np.testing.assert_array_equal(result.tau_command, np.clip(result.tau, -0.1, 0.1))
    assert result.saturated == list(np.abs(result.tau) > 0.1) and result.saturated_count == sum(result.saturated)
    with pytest.raises(ValueError, match="Jc must be"):
        solver.solve(np.eye(18), np.zeros(18), np.zeros((15, 18)), np.zeros(18))


@pytest.fixture()
def standing(robot, model):
    joints = robot.stance_joints(model)
    q = legik.Configuration(joints, [0, 0, legik.standing_height(model, robot, joints)], [1, 0, 0, 0])
    return q


def test_locomotion_torque_controller_tick(robot, model, standing):
    settings = legik.TorqueControlSettings()
    settings.joint_armature = robot.servo.armature
    settings.torque_limits = robot.torque_limits(model)
    settings.controller = legik.BalanceConfig()
    feet = robot.foot_frames(model)
    controller = legik.LocomotionTorqueController(model, feet, settings)
    rng = np.random.default_rng(3)
    v = 0.05 * rng.normal(size=model.velocity_count)
    controller.set_state(standing, v)
    # Its M and h are the dynamics functions' (M with the armature on the joints' diagonal).
    data = legik.Data(model)
    M = legik.mass_matrix(model, data, standing)
    M[np.arange(model.joint_count), np.arange(model.joint_count)] += robot.servo.armature
    np.testing.assert_allclose(controller.mass_matrix, M, atol=1e-14)
    np.testing.assert_allclose(controller.nonlinear_effects, legik.nonlinear_effects(model, data, standing, v),
                               atol=1e-12)
    # Stand where it is, at rest: every foot down, the COG and attitude held.
    controller.set_state(standing, np.zeros(model.velocity_count))
    refs = legik.LocomotionReferences()
    refs.stance = [True] * len(feet)
    cog = controller.cog
    refs.cog = legik.SplinePoint2d(cog[:2])
    refs.cog_height = cog[2]
    refs.base_orientation = standing.base_rotation
    result = controller.solve(refs)
    a = controller.acceleration
    Jc = controller.stance_jacobian
    legik.forward_kinematics(model, data, standing)
    np.testing.assert_allclose(Jc, np.vstack([legik.frame_position_jacobian(model, data, f) for f in feet]), atol=1e-14)
    n = model.joint_count
    S = np.vstack([np.eye(n), np.zeros((6, n))])
    eom = controller.mass_matrix @ a + controller.nonlinear_effects - S @ result.tau - Jc.T @ result.forces
    assert np.abs(eom).max() < 1e-9 * np.abs(controller.nonlinear_effects).max()
    # Standing nearly still, the feet push and carry the weight.
    assert result.all_pushing and result.forces[2::3].sum() == pytest.approx(model.total_mass * 9.81, rel=0.05)
    # With shares (the load-ramped distribution) the equation of motion holds too.
    ramped = controller.solve(refs, shares=[1.0, 1.0, 0.5, 1.0])
    eom = controller.mass_matrix @ controller.acceleration + controller.nonlinear_effects - S @ ramped.tau - Jc.T @ ramped.forces
    assert np.abs(eom).max() < 1e-9 * np.abs(controller.nonlinear_effects).max()
    with pytest.raises(ValueError, match="shares has 2 entries"):
        controller.solve(refs, shares=[1.0, 1.0])
