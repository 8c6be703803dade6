"""Pseudo-inverses, task stacks, resolvers and the balance controllers through the bindings,
against literal numpy formulas (numpy's SVD pseudo-inverse, SPEC sections 3, 4 and 6)."""
import numpy as np
import pytest

import legik

# Random well-conditioned matrices (Gaussian, k x 18 with k <= 12: sigma_min >= ~1): each literal
# formula amplifies round-off by at most cond^2 ~ 1e2, so 1e-10 holds with a wide margin.
TOLERANCE = 1e-10


def damped(J, lam):
    return J.T @ np.linalg.inv(J @ J.T + lam ** 2 * np.eye(J.shape[0]))


def test_pseudo_inverse_and_projector():
    rng = np.random.default_rng(3)
    J = rng.normal(size=(5, 18))
    p = legik.PseudoInverse(6, 18)
    assert p.compute(J) == legik.SolveStatus.ok
    np.testing.assert_allclose(p.pseudo_inverse(), np.linalg.pinv(J), atol=TOLERANCE)
    N = np.eye(18) - np.linalg.pinv(J) @ J
    np.testing.assert_allclose(p.null_space_projector(), N, atol=TOLERANCE)
    y, b = rng.normal(size=18), rng.normal(size=5)
    np.testing.assert_allclose(p.solve(b), np.linalg.pinv(J) @ b, atol=TOLERANCE)
    np.testing.assert_allclose(p.project_null_space(y), N @ y, atol=TOLERANCE)
    M = rng.normal(size=(18, 4))
    np.testing.assert_allclose(p.project_null_space_left(M), N @ M, atol=TOLERANCE)
    np.testing.assert_allclose(p.project_null_space_right(M.T), M.T @ N, atol=TOLERANCE)
    d = p.analyze()
    s = np.linalg.svd(J, compute_uv=False)
    assert d.rank == 5
    np.testing.assert_allclose([d.sigma_min, d.sigma_max], [s[-1], s[0]], rtol=1e-9)

    assert p.compute(J, lambda_=0.1) == legik.SolveStatus.ok
    np.testing.assert_allclose(p.pseudo_inverse(), damped(J, 0.1), atol=TOLERANCE)
    np.testing.assert_allclose(legik.pseudo_inverse(J, lambda_=0.1), damped(J, 0.1), atol=TOLERANCE)
    np.testing.assert_allclose(legik.null_space_projector(J), N, atol=TOLERANCE)


def test_singular_matrix_is_reported_and_finite():
    rng = np.random.default_rng(4)
    J = rng.normal(size=(4, 18))
    J[3] = J[0] + J[1]  # rank 3
    p = legik.PseudoInverse(4, 18)
    assert p.compute(J) == legik.SolveStatus.singular
    assert p.diagnostics.rank == 3
    np.testing.assert_allclose(p.pseudo_inverse(), np.linalg.pinv(J, rcond=1e-9), atol=1e-9)


def test_c_ordered_input_is_copied_with_the_same_result():
    rng = np.random.default_rng(5)
    J = rng.normal(size=(5, 18))
    a, b = legik.PseudoInverse(5, 18), legik.PseudoInverse(5, 18)
    a.compute(np.ascontiguousarray(J))
    b.compute(np.asfortranarray(J))
    np.testing.assert_array_equal(a.pseudo_inverse(), b.pseudo_inverse())


def test_task_stack_and_resolvers():
    rng = np.random.default_rng(6)
    J1, J2 = rng.normal(size=(3, 18)), rng.normal(size=(4, 18))
    x1, x2 = rng.normal(size=3), rng.normal(size=4)
    stack = legik.TaskStack(18, 2, 4, 6)
    t1 = stack.add_task("first", 0, 3)
    t2 = stack.add_task("second", 1, 4)
    task = stack.task(t1)
    task.jacobian[:] = J1  # a writable view of the task's rows
    task.velocity[:] = x1
    stack.task(t2).jacobian = J2
    stack.task(t2).velocity = x2
    np.testing.assert_array_equal(stack.gather_level(0)[0], J1)

    resolver = legik.PriorityResolver(stack)
    recursive, status = resolver.solve(stack, legik.Prioritization.recursive)
    assert status == legik.SolveStatus.ok
    # (14): qdot_1 = J1# x1, qdot_2 = qdot_1 + (J2 N1)# (x2 - J2 qdot_1)
    q1 = np.linalg.pinv(J1) @ x1
    N1 = np.eye(18) - np.linalg.pinv(J1) @ J1
    np.testing.assert_allclose(recursive, q1 + np.linalg.pinv(J2 @ N1) @ (x2 - J2 @ q1), atol=TOLERANCE)
    # Theorem (15): the stack has full row rank, so recursive == augmented (12).
    augmented, _ = resolver.solve_augmented(stack)
    np.testing.assert_allclose(augmented, np.linalg.pinv(np.vstack([J1, J2])) @ np.concatenate([x1, x2]), atol=TOLERANCE)
    np.testing.assert_allclose(recursive, augmented, atol=TOLERANCE)
    # (16): qdot = J1# x1 + N1 J2# x2
    robust, _ = resolver.solve_singularity_robust(stack)
    np.testing.assert_allclose(robust, q1 + N1 @ np.linalg.pinv(J2) @ x2, atol=TOLERANCE)

    np.testing.assert_allclose(legik.feedback_velocity(x1, [1, 2, 3], [0, 1, 1], [2, 2, 2]), x1 + [2, 2, 4], atol=0)


def test_balance_controllers_against_the_equations():
    rng = np.random.default_rng(8)
    stance, swing, cogxy, posture = (rng.normal(size=(r, 18)) for r in (9, 3, 2, 4))
    x_swing, x_cog, x_post = rng.normal(size=3), rng.normal(size=2), rng.normal(size=4)
    J_A, x_A = np.vstack([stance, swing, cogxy]), np.concatenate([np.zeros(9), x_swing, x_cog])
    J_B, x_B = np.vstack([stance, cogxy]), np.concatenate([np.zeros(9), x_cog])
    pinv = np.linalg.pinv
    N_A, N_B = np.eye(18) - pinv(J_A) @ J_A, np.eye(18) - pinv(J_B) @ J_B
    lam = 0.05
    N_A_damped = np.eye(18) - damped(J_A, lam) @ J_A
    expected = {
        legik.BalanceMethod.method1: pinv(J_A) @ x_A + N_A @ pinv(posture) @ x_post,  # (17)
        legik.BalanceMethod.method2: pinv(J_B) @ x_B + N_B @ pinv(swing) @ x_swing
        + N_B @ N_A_damped @ pinv(posture) @ x_post,  # (19)
        legik.BalanceMethod.method3: pinv(J_B) @ x_B + N_B @ damped(J_A, lam) @ x_A
        + N_B @ N_A_damped @ pinv(posture) @ x_post,  # (23)
    }
    for method, qdot in expected.items():
        controller = legik.BalanceController(legik.BalanceCapacity(), legik.BalanceConfig(method=method, lambda_=lam,
                                                                                       posture_tracking=legik.PostureTracking.literal))
        result = controller.solve(stance, cogxy, posture, x_cog, x_post, swing=swing, swing_velocity=x_swing)
        np.testing.assert_allclose(result.qdot, qdot, atol=TOLERANCE, err_msg=str(method))
        np.testing.assert_array_equal(result.joint_qdot, result.qdot[:12])
        assert result.constraint_residual < 1e-12
    # Four-leg stance: no swing block.
    controller = legik.BalanceController(legik.BalanceCapacity(), legik.BalanceConfig(method=legik.BalanceMethod.method1,
                                                                                  posture_tracking=legik.PostureTracking.literal))
    result = controller.solve(np.vstack([stance, swing]), cogxy, posture, x_cog, x_post)
    J_A4 = np.vstack([stance, swing, cogxy])
    x_A4 = np.concatenate([np.zeros(12), x_cog])
    N = np.eye(18) - pinv(J_A4) @ J_A4
    np.testing.assert_allclose(result.qdot, pinv(J_A4) @ x_A4 + N @ pinv(posture) @ x_post, atol=TOLERANCE)
    with pytest.raises(ValueError, match="together"):
        controller.solve(stance, cogxy, posture, x_cog, x_post, swing=swing)
