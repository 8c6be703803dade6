"""The dynamics bindings (inverse_dynamics, mass_matrix, nonlinear_effects, gravity_forces, the
drifts and centroidal_momentum) against oracles written here in numpy from the kinematics alone:

- M(q) from the kinetic energy T = 1/2 sum_k (m_k |J_ck v|^2 + w_k^T R_k I_k R_k^T w_k), the bodies'
  COM Jacobians (point_jacobian, checked against finite differences in test_kinematics) and
  angular Jacobians built from the joint axes;
- g(q) as the gradient of the potential energy M 9.81 z_cog, by central differences along each
  velocity coordinate (integrate);
- every row of RNEA(q, v, a) by Newton-Euler on the subtree it moves: the rate of change of the
  subtree's momentum and angular momentum (about the joint, and about the base origin for the
  base rows) by central differences along the motion q(t), v(t) = v + a t, plus gravity;
- the power balance tau . v = d(T + U)/dt along the same motion;
- centroidal momentum from the same momenta, shifted to the COG; the drifts as d/dt (J v) at a = 0.
"""
import os

import numpy as np
import pytest

import legik
from conftest import SOURCE_DIR, random_configuration

G = 9.81
EPS = 1e-5


# LittleDog, and the hexapod test robot: six legs, and prismatic joints.
@pytest.fixture(params=["littledog/littledog", "testbots/hexapod"])
def setup(request):
    model = legik.RobotDescription.load(os.path.join(SOURCE_DIR, "robots", request.param + ".robot.json")).build_model()
    return model, legik.Data(model)


@pytest.fixture()
def rng():
    return np.random.default_rng(2022)


def moving(model, q, v, a, t):
    """The state at time t of the motion with constant acceleration a from (q, v)."""
    return legik.integrate(model, q, v + 0.5 * a * t, t), v + a * t


def angular_jacobian(model, data, body):
    """The (3, nv) map from v to the body's angular velocity: its ancestors' joint axes, the base's omega."""
    n = model.joint_count
    J = np.zeros((3, model.velocity_count))
    J[:, n + 3:n + 6] = np.eye(3)
    parents, types = model.body_parents, model.joint_types
    b = body
    while b > 0:
        if types[b - 1] == "revolute":
            J[:, b - 1] = data.joint_axes[b]
        b = parents[b]
    return J


def body_terms(model, data, q):
    """Per body: mass, world COM, COM Jacobian, angular Jacobian, world inertia about the COM."""
    legik.forward_kinematics(model, data, q)
    legik.center_of_gravity(model, data)
    out = []
    for k in range(model.body_count):
        c = np.array(data.body_coms[k])
        R = np.array(data.body_rotations[k])
        out.append((model.masses[k], c, legik.point_jacobian(model, data, k, c), angular_jacobian(model, data, k),
                    R @ model.inertias[k] @ R.T))
    return out


def descendants(model, body):
    parents = model.body_parents
    inside = {body}
    for k in range(model.body_count):  # parents come before children
        if parents[k] in inside:
            inside.add(k)
    return sorted(inside)


def momenta(model, data, q, v, bodies, point):
    """Linear momentum of `bodies` and their angular momentum about the world point `point`(q)."""
    terms = body_terms(model, data, q)
    o = point(data)
    P, L = np.zeros(3), np.zeros(3)
    for k in bodies:
        m, c, Jc, Jw, I = terms[k]
        p = m * (Jc @ v)
        P += p
        L += np.cross(c - o, p) + I @ (Jw @ v)
    return P, L


def test_mass_matrix_is_the_kinetic_energys(setup, rng):
    model, data = setup
    for _ in range(5):
        q = random_configuration(model, rng)
        M = legik.mass_matrix(model, data, q)
        oracle = sum(m * Jc.T @ Jc + Jw.T @ I @ Jw for m, _, Jc, Jw, I in body_terms(model, data, q))
        np.testing.assert_allclose(M, oracle, atol=1e-12 * np.abs(oracle).max())
        assert np.isfortran(M) and np.all(np.linalg.eigvalsh(M) > 0)
        out = np.zeros_like(M, order="F")
        assert legik.mass_matrix(model, data, q, out=out) is out and np.array_equal(out, M)


def test_gravity_is_the_potential_energys_gradient(setup, rng):
    model, data = setup

    def potential(q):
        legik.forward_kinematics(model, data, q)
        legik.center_of_gravity(model, data)
        return model.total_mass * G * data.cog[2]

    for _ in range(3):
        q = random_configuration(model, rng)
        g = legik.gravity_forces(model, data, q)
        fd = np.zeros(model.velocity_count)
        for i in range(model.velocity_count):
            e = np.zeros(model.velocity_count)
            e[i] = 1.0
            fd[i] = (potential(legik.integrate(model, q, e, EPS)) - potential(legik.integrate(model, q, e, -EPS))) / (2 * EPS)
        np.testing.assert_allclose(g, fd, rtol=1e-6, atol=1e-9 * np.abs(g).max())
        zero = np.zeros(model.velocity_count)
        np.testing.assert_allclose(legik.inverse_dynamics(model, data, q, zero, zero), g, atol=1e-12 * np.abs(g).max())
        assert np.allclose(legik.gravity, [0, 0, -G])


def test_inverse_dynamics_is_newton_euler_on_every_subtree(setup, rng):
    model, data = setup
    n, nv = model.joint_count, model.velocity_count
    gravity = np.array([0.0, 0.0, -G])
    for _ in range(3):
        q = random_configuration(model, rng)
        v, a = rng.normal(size=nv), rng.normal(size=nv)
        tau = legik.inverse_dynamics(model, data, q, v, a)
        # Consistency of the pieces: M a + h, h = RNEA(q, v, 0).
        h = legik.nonlinear_effects(model, data, q, v)
        M = legik.mass_matrix(model, data, q)
        scale = np.abs(tau).max()
        np.testing.assert_allclose(M @ a + h, tau, atol=1e-11 * scale)
        np.testing.assert_allclose(legik.inverse_dynamics(model, data, q, v, np.zeros(nv)), h, atol=1e-12 * scale)

        def rate(bodies, point):
            """d/dt of (P, L about point) along the motion, by central differences."""
            plus = momenta(model, data, *moving(model, q, v, a, EPS), bodies, point)
            minus = momenta(model, data, *moving(model, q, v, a, -EPS), bodies, point)
            return [(p - m) / (2 * EPS) for p, m in zip(plus, minus)]

        oracle = np.zeros(nv)
        everything = list(range(model.body_count))
        mass = model.total_mass
        # Base rows: force = dP/dt - M g0; moment about p_b = dL/dt + pdot_b x P - (p_cog - p_b) x M g0.
        Pdot, Ldot = rate(everything, lambda d: np.array(d.body_positions[0]))
        P, _ = momenta(model, data, q, v, everything, lambda d: np.array(d.body_positions[0]))
        base = np.array(data.body_positions[0])
        oracle[n:n + 3] = Pdot - mass * gravity
        oracle[n + 3:] = Ldot + np.cross(v[n:n + 3], P) - np.cross(np.array(data.cog) - base, mass * gravity)
        # Joint j (body b = j + 1): its axis . the same about the joint's origin o_b, for b's subtree.
        for j in range(n):
            b = j + 1
            sub = descendants(model, b)
            origin = lambda d, b=b: np.array(d.body_positions[b])  # noqa: E731
            Pdot, Ldot = rate(sub, origin)
            P, _ = momenta(model, data, q, v, sub, origin)
            o = np.array(data.body_positions[b])
            odot = legik.point_jacobian(model, data, model.body_parents[b], o) @ v
            m_sub = sum(model.masses[k] for k in sub)
            c_sub = sum(model.masses[k] * np.array(data.body_coms[k]) for k in sub) / m_sub
            z = np.array(data.joint_axes[b])
            if model.joint_types[j] == "revolute":
                oracle[j] = z @ (Ldot + np.cross(odot, P) - np.cross(c_sub - o, m_sub * gravity))
            else:
                oracle[j] = z @ (Pdot - m_sub * gravity)
        np.testing.assert_allclose(tau, oracle, rtol=1e-6, atol=1e-9 * scale)


def test_power_is_the_energys_rate(setup, rng):
    model, data = setup
    nv = model.velocity_count

    def energy(q, v):
        M = legik.mass_matrix(model, data, q)
        return 0.5 * v @ M @ v + model.total_mass * G * data.cog[2]  # mass_matrix ran center_of_gravity

    for _ in range(3):
        q = random_configuration(model, rng)
        v, a = rng.normal(size=nv), rng.normal(size=nv)
        tau = legik.inverse_dynamics(model, data, q, v, a)
        rate = (energy(*moving(model, q, v, a, EPS)) - energy(*moving(model, q, v, a, -EPS))) / (2 * EPS)
        assert tau @ v == pytest.approx(rate, rel=1e-6, abs=1e-9)


def test_centroidal_momentum_and_drifts(setup, rng):
    model, data = setup
    nv = model.velocity_count
    for _ in range(3):
        q = random_configuration(model, rng)
        v = rng.normal(size=nv)
        P, L = momenta(model, data, q, v, range(model.body_count), lambda d: np.array(d.cog))
        legik.forward_kinematics(model, data, q)
        legik.center_of_gravity(model, data)
        legik.body_velocities(model, data, v)
        h = legik.centroidal_momentum(model, data)
        np.testing.assert_allclose(h, np.concatenate([P, L]), atol=1e-12 * np.abs(h).max())
        # Drifts: the acceleration at a = 0, d/dt (J(q(t)) v) at constant v.
        cog_drift = legik.cog_drift(model, data)
        foot = model.frame_index(model.frame_names[-1])
        frame_drift = legik.frame_drift(model, data, foot)
        body = model.body_count - 1
        point = np.array(data.body_positions[body]) + np.array([0.01, -0.02, 0.03])
        point_drift = legik.point_drift(data, body, point)
        local = np.array(data.body_rotations[body]).T @ (point - np.array(data.body_positions[body]))

        def velocities(t):
            qt = legik.integrate(model, q, v, t)
            legik.forward_kinematics(model, data, qt)
            legik.center_of_gravity(model, data)
            p = np.array(data.body_positions[body]) + np.array(data.body_rotations[body]) @ local
            return (legik.cog_jacobian(model, data) @ v, legik.frame_position_jacobian(model, data, foot) @ v,
                    legik.point_jacobian(model, data, body, p) @ v)

        fd = [(p - m) / (2 * EPS) for p, m in zip(velocities(EPS), velocities(-EPS))]
        for got, want in zip((cog_drift, frame_drift, point_drift), fd):
            np.testing.assert_allclose(got, want, rtol=1e-6, atol=2e-8 * max(1.0, np.abs(want).max()))


def test_bad_sizes_raise(setup):
    model, data = setup
    q = legik.Configuration.neutral(model)
    with pytest.raises(ValueError, match="v has 3 entries"):
        legik.nonlinear_effects(model, data, q, np.zeros(3))
    with pytest.raises(ValueError, match="out must be"):
        legik.mass_matrix(model, data, q, out=np.zeros((model.velocity_count, model.velocity_count)))  # C order
