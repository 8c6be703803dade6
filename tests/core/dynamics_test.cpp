// legik's dynamics on random code-built trees (prismatic, oblique and rotated joints, massless
// links) against oracles that share no code with dynamics.cpp: the Jacobians of kinematics.hpp,
// finite differences along q(t) = q ⊕ v t, and the textbook sums over links.
#include "legik/model/dynamics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "legik/model/kinematics.hpp"
#include "support/allocation_counter.hpp"
#include "support/kinematics_checks.hpp"
#include "support/random_robot.hpp"

namespace legik {
namespace {

using testing::randomConfiguration;

// Step of the central differences in t along q(t) = q ⊕ v t. Truncation ≈ ε²/6 · |x'''| (link
// lengths ~0.1 m, |v| ≤ 1: x''' = O(1)) ≈ 2e-11; round-off ≈ 1e-16 · |x| / ε ≈ 1e-11. Against
// quantities of order 1, a tolerance of 1e-8 leaves two and a half orders of margin.
constexpr double kStep = 1e-5;
constexpr double kFiniteDifferenceTol = 1e-8;
// Exact identities evaluated two ways in double precision: sums of ~20 products of O(1) terms,
// each with round-off ~1e-16 relative; 1e-12 relative to the scale leaves a margin of ~100×.
constexpr double kExactTol = 1e-12;

Eigen::VectorXd randomVector(int size, std::mt19937& rng, double scale = 1.0) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = u(rng);
  return x;
}

Configuration along(const Model& model, const Configuration& q, const Eigen::VectorXd& v, double t) {
  Configuration out = q;
  integrate(model, out, v, t);
  return out;
}

Eigen::MatrixXd massMatrixAt(const Model& model, const Configuration& q) {
  Data data(model);
  Eigen::MatrixXd M(model.velocityCount(), model.velocityCount());
  massMatrix(model, data, q, M);
  return M;
}

// World COM velocity and angular velocity of every body, from the kinematics' Jacobians.
struct LinkVelocities {
  std::vector<Eigen::Vector3d> com_velocity, angular_velocity;
};
LinkVelocities linkVelocities(const Model& model, const Configuration& q, const Eigen::VectorXd& v) {
  Data data(model);
  forwardKinematics(model, data, q);
  centerOfGravity(model, data);
  LinkVelocities out;
  Matrix3X Jc(3, model.velocityCount());
  Matrix6X Jf(6, model.velocityCount());
  for (int b = 0; b < model.bodyCount(); ++b) {
    pointJacobian(model, data, b, data.body_com[b], Jc);
    frameJacobian(model, data, model.frameIndex(model.body(b).name), Jf);  // the body's own frame
    out.com_velocity.push_back(Jc * v);
    out.angular_velocity.push_back(Jf.bottomRows<3>() * v);
  }
  return out;
}

class RandomTreeDynamics : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    rng.seed(GetParam());
    model = testing::randomRobot(rng);
  }
  std::mt19937 rng;
  Model model;
};

TEST_P(RandomTreeDynamics, MassMatrixIsSymmetricPositiveDefinite) {
  Data data(model);
  const int nv = model.velocityCount();
  Eigen::MatrixXd M(nv, nv);
  for (int trial = 0; trial < 10; ++trial) {
    massMatrix(model, data, randomConfiguration(model, rng), M);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), kExactTol * M.cwiseAbs().maxCoeff());
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues();
    EXPECT_GT(eig.minCoeff(), 0.0);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);
  }
}

TEST_P(RandomTreeDynamics, MassMatrixColumnsAreInverseDynamicsOfUnitAccelerations) {
  // CRBA and RNEA share no code past the kinematics: M e_i = ID(q, v, e_i) − h(q, v).
  Data data(model);
  const int nv = model.velocityCount();
  Eigen::MatrixXd M(nv, nv);
  Eigen::VectorXd h(nv), tau(nv);
  for (int trial = 0; trial < 5; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng);
    massMatrix(model, data, q, M);
    nonlinearEffects(model, data, q, v, h);
    for (int i = 0; i < nv; ++i) {
      inverseDynamics(model, data, q, v, Eigen::VectorXd::Unit(nv, i), tau);
      // The difference cancels h, whose scale (weights × lever arms) sets the round-off.
      EXPECT_LT((tau - h - M.col(i)).cwiseAbs().maxCoeff(), kExactTol * (h.cwiseAbs().maxCoeff() + M.cwiseAbs().maxCoeff()))
          << "column " << i;
    }
  }
}

TEST_P(RandomTreeDynamics, GravityForcesAreNonlinearEffectsAtRest) {
  // Closed form from subtree COMs against the RNEA with v = 0.
  Data data(model);
  const int nv = model.velocityCount();
  Eigen::VectorXd g(nv), h(nv);
  for (int trial = 0; trial < 10; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    gravityForces(model, data, q, g);
    nonlinearEffects(model, data, q, Eigen::VectorXd::Zero(nv), h);
    EXPECT_LT((g - h).cwiseAbs().maxCoeff(), kExactTol * g.cwiseAbs().maxCoeff());
  }
}

TEST_P(RandomTreeDynamics, InverseDynamicsIsTheVirtualWorkOfLinkAccelerations) {
  // τ = Σ_k J_{c_k}ᵀ m_k (c̈_k − g₀) + J_{ω_k}ᵀ (I_k ω̇_k + ω_k × I_k ω_k)   (d'Alembert), with the
  // link accelerations c̈_k = J a + d/dt(J v) and ω̇_k likewise, the drifts by finite differences.
  const int nv = model.velocityCount();
  Data data(model);
  for (int trial = 0; trial < 3; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng), a = randomVector(nv, rng);
    const LinkVelocities now = linkVelocities(model, q, v);
    const LinkVelocities plus = linkVelocities(model, along(model, q, v, kStep), v);
    const LinkVelocities minus = linkVelocities(model, along(model, q, v, -kStep), v);
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    Matrix3X Jc(3, nv);
    Matrix6X Jf(6, nv);
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(nv);
    for (int b = 0; b < model.bodyCount(); ++b) {
      const Body& body = model.body(b);
      pointJacobian(model, data, b, data.body_com[b], Jc);
      frameJacobian(model, data, model.frameIndex(body.name), Jf);
      const Eigen::Vector3d c_dd = Jc * a + (plus.com_velocity[b] - minus.com_velocity[b]) / (2 * kStep);
      const Eigen::Vector3d w_d =
          Jf.bottomRows<3>() * a + (plus.angular_velocity[b] - minus.angular_velocity[b]) / (2 * kStep);
      const Eigen::Matrix3d& R = data.body_rotation[b];
      const Eigen::Matrix3d I = R * body.inertia * R.transpose();
      const Eigen::Vector3d& w = now.angular_velocity[b];
      expected += Jc.transpose() * (body.mass * (c_dd - kGravity)) + Jf.bottomRows<3>().transpose() * (I * w_d + w.cross(I * w));
    }
    Eigen::VectorXd tau(nv);
    inverseDynamics(model, data, q, v, a, tau);
    // Finite-difference error ~1e-10 per drift, times masses and lever arms ≲ 10.
    EXPECT_LT((tau - expected).cwiseAbs().maxCoeff(), 10 * kFiniteDifferenceTol);
  }
}

TEST_P(RandomTreeDynamics, DriftsMatchFiniteDifferencesOfJacobianTimesVelocity) {
  // Along q(t) = q ⊕ v t with v held constant, a = 0, so ẍ = J̇v = d/dt (J(q(t)) v).
  const int nv = model.velocityCount();
  Data data(model);
  auto pointVelocity = [&](const Configuration& c, int body, const Eigen::Vector3d& offset, const Eigen::VectorXd& v) {
    Data d(model);
    forwardKinematics(model, d, c);
    Matrix3X J(3, nv);
    pointJacobian(model, d, body, pointPosition(d, body, offset), J);
    return Eigen::Vector3d(J * v);
  };
  auto cogVelocity = [&](const Configuration& c, const Eigen::VectorXd& v) {
    Data d(model);
    forwardKinematics(model, d, c);
    centerOfGravity(model, d);
    Matrix3X J(3, nv);
    cogJacobian(model, d, J);
    return Eigen::Vector3d(J * v);
  };
  for (int trial = 0; trial < 5; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng);
    const Configuration qp = along(model, q, v, kStep), qm = along(model, q, v, -kStep);
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    bodyVelocities(model, data, v);
    const Eigen::Vector3d offset(0.03, -0.05, 0.02);
    for (int b = 0; b < model.bodyCount(); ++b) {
      const Eigen::Vector3d fd = (pointVelocity(qp, b, offset, v) - pointVelocity(qm, b, offset, v)) / (2 * kStep);
      EXPECT_LT((pointDrift(data, b, pointPosition(data, b, offset)) - fd).norm(), kFiniteDifferenceTol) << "body " << b;
    }
    for (int f = 0; f < model.frameCount(); ++f) {
      const Frame& frame = model.frame(f);
      const Eigen::Vector3d fd =
          (pointVelocity(qp, frame.body, frame.translation, v) - pointVelocity(qm, frame.body, frame.translation, v)) /
          (2 * kStep);
      EXPECT_LT((frameDrift(model, data, f) - fd).norm(), kFiniteDifferenceTol) << frame.name;
    }
    const Eigen::Vector3d fd = (cogVelocity(qp, v) - cogVelocity(qm, v)) / (2 * kStep);
    EXPECT_LT((cogDrift(model, data) - fd).norm(), kFiniteDifferenceTol);
  }
}

TEST_P(RandomTreeDynamics, CoriolisMatrixSatisfiesTheEnergyIdentity) {
  // vᵀ (Ṁ − 2C) v = 0 (power balance: d/dt ½vᵀMv = vᵀ(τ − g) for τ = M a + C v + g), with
  // C v = h − g and Ṁ = d/dt M(q ⊕ v t) by central differences.
  const int nv = model.velocityCount();
  Data data(model);
  Eigen::VectorXd h(nv), g(nv);
  for (int trial = 0; trial < 5; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng);
    const Eigen::MatrixXd Mdot =
        (massMatrixAt(model, along(model, q, v, kStep)) - massMatrixAt(model, along(model, q, v, -kStep))) / (2 * kStep);
    nonlinearEffects(model, data, q, v, h);
    gravityForces(model, data, q, g);
    const double vCv = v.dot(h - g), vMdotv = v.dot(Mdot * v);
    EXPECT_GT(std::abs(vCv), 1e-4);  // the identity is not met by two zeros
    EXPECT_NEAR(vMdotv, 2 * vCv, kFiniteDifferenceTol);
  }
}

TEST_P(RandomTreeDynamics, KineticEnergyIsTheSumOverLinks) {
  // ½ vᵀ M v = Σ_k ½ (m_k |ċ_k|² + ω_kᵀ I_k ω_k), ċ and ω from the Jacobians.
  const int nv = model.velocityCount();
  Data data(model);
  Eigen::MatrixXd M(nv, nv);
  for (int trial = 0; trial < 10; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng);
    massMatrix(model, data, q, M);
    const LinkVelocities link = linkVelocities(model, q, v);
    double energy = 0.0;
    for (int b = 0; b < model.bodyCount(); ++b) {
      const Eigen::Matrix3d& R = data.body_rotation[b];
      const Eigen::Vector3d w = R.transpose() * link.angular_velocity[b];
      energy += 0.5 * (model.body(b).mass * link.com_velocity[b].squaredNorm() + w.dot(model.body(b).inertia * w));
    }
    EXPECT_NEAR(0.5 * v.dot(M * v), energy, kExactTol * energy);
  }
}

TEST_P(RandomTreeDynamics, CentroidalMomentumIsTheSumOverLinks) {
  const int nv = model.velocityCount();
  Data data(model);
  for (int trial = 0; trial < 10; ++trial) {
    const Configuration q = randomConfiguration(model, rng);
    const Eigen::VectorXd v = randomVector(nv, rng);
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    bodyVelocities(model, data, v);
    const Vector6d h = centroidalMomentum(model, data);
    const LinkVelocities link = linkVelocities(model, q, v);
    Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();
    for (int b = 0; b < model.bodyCount(); ++b) {
      const Body& body = model.body(b);
      const Eigen::Matrix3d& R = data.body_rotation[b];
      linear += body.mass * link.com_velocity[b];
      angular += (data.body_com[b] - data.cog).cross(body.mass * link.com_velocity[b]) +
                 R * body.inertia * R.transpose() * link.angular_velocity[b];
    }
    const double scale = linear.norm() + angular.norm();
    EXPECT_LT((h.head<3>() - linear).norm(), kExactTol * scale);
    EXPECT_LT((h.tail<3>() - angular).norm(), kExactTol * scale);
    // The linear part is M ṗ_cog, from the COG Jacobian.
    Matrix3X J(3, nv);
    cogJacobian(model, data, J);
    EXPECT_LT((h.head<3>() - model.totalMass() * J * v).norm(), kExactTol * scale);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RandomTreeDynamics, ::testing::Values(1, 2, 3, 4));

TEST(Dynamics, AllocatesNothing) {
  std::mt19937 rng(9);
  const Model model = testing::randomRobot(rng, 20);
  Data data(model);
  const int nv = model.velocityCount();
  Configuration q = randomConfiguration(model, rng);
  const Eigen::VectorXd v = randomVector(nv, rng), a = randomVector(nv, rng);
  Eigen::VectorXd tau(nv), h(nv), g(nv);
  Eigen::MatrixXd M(nv, nv);
  Eigen::Vector3d drift = Eigen::Vector3d::Zero();
  Vector6d momentum = Vector6d::Zero();
  testing::AllocationScope scope;
  for (int i = 0; i < 10; ++i) {
    integrate(model, q, v, 1e-3);
    inverseDynamics(model, data, q, v, a, tau);
    nonlinearEffects(model, data, q, v, h);
    gravityForces(model, data, q, g);
    massMatrix(model, data, q, M);
    bodyVelocities(model, data, v);
    drift += pointDrift(data, model.bodyCount() - 1, data.body_position.back());
    drift += frameDrift(model, data, model.frameCount() - 1);
    drift += cogDrift(model, data);
    momentum += centroidalMomentum(model, data);
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(drift.allFinite() && momentum.allFinite() && tau.allFinite() && M.allFinite());
}

}  // namespace
}  // namespace legik
