// Contact-consistent torques (Mistry, Buchli & Schaal 2010) on LittleDog: the equation of motion
// with the solved τ and f, against a literal dense computation of the same formulas, and the
// forces of a static stance against the robot's weight.
#include "legik/control/contact_consistent_torques.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "legik/error.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/urdf/robot_description.hpp"
#include "support/allocation_counter.hpp"

namespace legik {
namespace {

struct LittleDog {
  RobotDescription robot = RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json");
  Model model = robot.buildModel();
  std::vector<int> feet = robot.footFrames(model);
  int nv = model.velocityCount(), n = model.jointCount();

  Configuration configuration(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(-1, 1);
    Configuration q = Configuration::neutral(model);
    q.joints = robot.stanceJoints(model);
    for (int j = 0; j < n; ++j) q.joints[j] += 0.2 * u(rng);
    q.base_position = Eigen::Vector3d(0.05 * u(rng), 0.05 * u(rng), 0.14);
    q.base_orientation = Eigen::AngleAxisd(0.2 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
    return q;
  }
};

const LittleDog& dog() {
  static const LittleDog d;
  return d;
}

// M, h, the stacked Jacobian of the given feet and their drift J̇_c v, at (q, v).
struct Dynamics {
  Eigen::MatrixXd M, Jc;
  Eigen::VectorXd h, drift;
  Dynamics(const LittleDog& d, const Configuration& q, const Eigen::VectorXd& v, const std::vector<int>& legs)
      : M(d.nv, d.nv), Jc(3 * legs.size(), d.nv), h(d.nv), drift(3 * legs.size()) {
    Data data(d.model);
    massMatrix(d.model, data, q, M);
    nonlinearEffects(d.model, data, q, v, h);
    bodyVelocities(d.model, data, v);
    Matrix3X J(3, d.nv);
    for (size_t i = 0; i < legs.size(); ++i) {
      framePositionJacobian(d.model, data, d.feet[legs[i]], J);
      Jc.middleRows<3>(3 * i) = J;
      drift.segment<3>(3 * i) = frameDrift(d.model, data, d.feet[legs[i]]);
    }
  }
};

Eigen::VectorXd randomVector(int size, std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Eigen::VectorXd x(size);
  for (int i = 0; i < size; ++i) x[i] = u(rng);
  return x;
}

// a projected onto J_c a + J̇_c v = 0 (least change of a).
Eigen::VectorXd contactConsistent(const Dynamics& dyn, const Eigen::VectorXd& a) {
  return a - dyn.Jc.completeOrthogonalDecomposition().solve(dyn.Jc * a + dyn.drift);
}

// Four and three feet (either side), and two diagonal feet, on which the body pivots freely.
const std::vector<std::vector<int>> kContactSets = {{0, 1, 2, 3}, {0, 1, 2}, {1, 2, 3}, {0, 3}};
const std::vector<std::vector<int>> kStances(kContactSets.begin(), kContactSets.begin() + 3);

TEST(ContactConsistentTorques, EquationOfMotionHoldsForContactConsistentAccelerations) {
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  std::mt19937 rng(3);
  for (int trial = 0; trial < 21; ++trial) {
    const std::vector<int>& legs = kStances[trial % kStances.size()];
    const Configuration q = d.configuration(rng);
    const Eigen::VectorXd v = randomVector(d.nv, rng, 0.5);
    const Dynamics dyn(d, q, v, legs);
    const Eigen::VectorXd a = contactConsistent(dyn, randomVector(d.nv, rng, 2.0));
    ASSERT_LT((dyn.Jc * a + dyn.drift).norm(), 1e-12);
    const ContactTorques& r = solver.solve(dyn.M, dyn.h, dyn.Jc, a);
    EXPECT_EQ(r.contact_count, static_cast<int>(legs.size()));
    EXPECT_EQ(r.status, SolveStatus::Ok);
    // Recomputed here from the inputs (not the solver's own residual): ‖M a + h‖ ~ 30 (weight ×
    // lever arms); round-off through an orthogonal QR and a Cholesky of Q_uᵀSᵀ (condition ≲ 10)
    // is ~1e-14 of it, far inside 1e-9.
    const Eigen::VectorXd f = r.forces.head(3 * legs.size());
    Eigen::VectorXd eom = dyn.M * a + dyn.h - dyn.Jc.transpose() * f;
    eom.head(d.n) -= r.tau;
    EXPECT_LT(eom.norm(), 1e-9) << "contacts " << legs.size();
    EXPECT_NEAR(r.residual, eom.norm(), 1e-12);
  }
}

TEST(ContactConsistentTorques, TwoPointFeetCannotControlTheRollAboutTheirLine) {
  // On two point feet the body rotates freely about the line through them: Q_uᵀ Sᵀ (12 × 12)
  // loses a rank, no torque meets a generic a, and the solver says so.
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  std::mt19937 rng(7);
  const Configuration q = d.configuration(rng);
  const Eigen::VectorXd v = randomVector(d.nv, rng, 0.5);
  const Dynamics dyn(d, q, v, {0, 3});
  const ContactTorques& r = solver.solve(dyn.M, dyn.h, dyn.Jc, contactConsistent(dyn, randomVector(d.nv, rng, 2.0)));
  EXPECT_EQ(r.status, SolveStatus::Singular);
  EXPECT_GT(r.residual, 1e-3);
}

TEST(ContactConsistentTorques, TorquesAndForcesEqualTheLiteralDenseFormulas) {
  // τ = (Q_uᵀ Sᵀ)# Q_uᵀ (M a + h) and R f = Q_cᵀ (M a + h − Sᵀ τ), written the obvious way:
  // Eigen's HouseholderQR for Q and R, CompleteOrthogonalDecomposition for the minimum-norm
  // solution (the same least-squares problem, another algorithm).
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  std::mt19937 rng(4);
  Eigen::MatrixXd S = Eigen::MatrixXd::Zero(d.n, d.nv);
  S.leftCols(d.n).setIdentity();
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<int>& legs = kContactSets[trial % kContactSets.size()];
    const Configuration q = d.configuration(rng);
    const Eigen::VectorXd v = randomVector(d.nv, rng, 0.5);
    const Dynamics dyn(d, q, v, legs);
    const Eigen::VectorXd a = randomVector(d.nv, rng, 2.0);
    const int c = static_cast<int>(dyn.Jc.rows());

    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(dyn.Jc.transpose());
    const Eigen::MatrixXd Q = qr.householderQ();
    const Eigen::MatrixXd Qc = Q.leftCols(c), Qu = Q.rightCols(d.nv - c);
    const Eigen::MatrixXd R = qr.matrixQR().topLeftCorner(c, c).triangularView<Eigen::Upper>();
    const Eigen::VectorXd b = dyn.M * a + dyn.h;
    const Eigen::MatrixXd QuS = Qu.transpose() * S.transpose();
    const Eigen::VectorXd tau = QuS.completeOrthogonalDecomposition().solve(Qu.transpose() * b);
    const Eigen::VectorXd f = R.triangularView<Eigen::Upper>().solve(Qc.transpose() * (b - S.transpose() * tau));

    const ContactTorques& r = solver.solve(dyn.M, dyn.h, dyn.Jc, a);
    // Both are backward stable on a problem of condition ≲ 10 in ‖τ‖ ~ 10: agreement to ~1e-13;
    // 1e-10 relative keeps the margin for the least-squares (two-contact) case.
    EXPECT_LT((r.tau - tau).norm(), 1e-10 * tau.norm()) << "contacts " << legs.size();
    EXPECT_LT((r.forces.head(c) - f).norm(), 1e-10 * f.norm()) << "contacts " << legs.size();
  }
}

TEST(ContactConsistentTorques, StaticStanceForcesCarryTheWeightAndPush) {
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  solver.setFriction(d.robot.friction);
  Configuration q = Configuration::neutral(d.model);
  q.joints = d.robot.stanceJoints(d.model);
  q.base_position = Eigen::Vector3d(0, 0, 0.146);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(d.nv);
  const Dynamics dyn(d, q, zero, {0, 1, 2, 3});
  const ContactTorques& r = solver.solve(dyn.M, dyn.h, dyn.Jc, zero);
  const double weight = d.model.totalMass() * 9.81;
  double sum_z = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    sum += r.forces.segment<3>(3 * i);
    sum_z += r.contacts[i].normal;
    EXPECT_TRUE(r.contacts[i].pushing) << "foot " << i << " f_z " << r.contacts[i].normal;
    EXPECT_TRUE(r.contacts[i].in_cone) << "foot " << i;
    // A symmetric stance shares the weight roughly equally (within a factor two).
    EXPECT_GT(r.contacts[i].normal, weight / 8);
  }
  EXPECT_NEAR(sum_z, weight, 1e-9 * weight);
  EXPECT_LT(sum.head<2>().norm(), 1e-9 * weight);
  EXPECT_TRUE(r.all_pushing && r.all_in_cone);
  EXPECT_LT(r.residual, 1e-10);
}

TEST(ContactConsistentTorques, ReportsPullingForcesAndConeViolations) {
  // Pull the base up at 3 g: the feet must pull the floor (Σ f_z = m (g − 3 g) < 0).
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  Configuration q = Configuration::neutral(d.model);
  q.joints = d.robot.stanceJoints(d.model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(d.nv);
  const Dynamics dyn(d, q, zero, {0, 1, 2, 3});
  Eigen::VectorXd a = zero;
  a[d.model.baseLinearIndex() + 2] = -3 * 9.81;
  const ContactTorques& pulled = solver.solve(dyn.M, dyn.h, dyn.Jc, a);
  EXPECT_FALSE(pulled.all_pushing);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(pulled.contacts[i].pushing, pulled.forces[3 * i + 2] > 0) << "foot " << i;
  // Standing still, with μ half the steepest force's tangential/normal ratio: pushing, and that
  // foot out of its cone.
  double steepest = 0.0;
  const ContactTorques& still = solver.solve(dyn.M, dyn.h, dyn.Jc, zero);
  ASSERT_TRUE(still.all_pushing);
  for (int i = 0; i < 4; ++i) steepest = std::max(steepest, still.contacts[i].tangential / still.contacts[i].normal);
  ASSERT_GT(steepest, 0.0);
  const double mu = steepest / 2;
  solver.setFriction(mu);
  const ContactTorques& r = solver.solve(dyn.M, dyn.h, dyn.Jc, zero);
  EXPECT_TRUE(r.all_pushing);
  EXPECT_FALSE(r.all_in_cone);
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d f = r.forces.segment<3>(3 * i);
    EXPECT_EQ(r.contacts[i].in_cone, f.head<2>().norm() <= mu * f.z()) << "foot " << i;
  }
}

TEST(ContactConsistentTorques, SaturationIsReportedAndClamped) {
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  std::mt19937 rng(5);
  const Configuration q = d.configuration(rng);
  const Eigen::VectorXd v = randomVector(d.nv, rng, 0.5);
  const Dynamics dyn(d, q, v, {0, 1, 2, 3});
  const Eigen::VectorXd a = randomVector(d.nv, rng, 5.0);
  const Eigen::VectorXd tau = solver.solve(dyn.M, dyn.h, dyn.Jc, a).tau;
  const Eigen::VectorXd limits = Eigen::VectorXd::Constant(d.n, tau.cwiseAbs().maxCoeff() / 2);
  solver.setTorqueLimits(limits);
  const ContactTorques& r = solver.solve(dyn.M, dyn.h, dyn.Jc, a);
  int expected = 0;
  for (int i = 0; i < d.n; ++i) {
    const bool over = std::abs(tau[i]) > limits[i];
    expected += over;
    EXPECT_EQ(r.saturated[i], over) << "joint " << i;
    EXPECT_DOUBLE_EQ(r.tau_command[i], over ? std::copysign(limits[i], tau[i]) : tau[i]);
  }
  EXPECT_GE(expected, 1);
  EXPECT_EQ(r.saturated_count, expected);
  EXPECT_EQ(r.tau, tau);  // the consistent torques stay unclamped
}

// The distributed forces (solveDistributed) on LittleDog: the same equation of motion, recomputed
// here from the inputs, to 1e-9 (‖M a + h‖ ~ 30; the 6 × 6 Cholesky of A W⁻¹ Aᵀ, condition
// ≲ 1e4 for these lever arms, leaves ~1e-12); pushing forces whenever clamping was not needed.
TEST(ContactConsistentTorques, DistributedForcesSatisfyTheEquationOfMotion) {
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> share(0.0, 1.0);
  for (int trial = 0; trial < 21; ++trial) {
    const std::vector<int>& legs = kStances[trial % kStances.size()];
    const Configuration q = d.configuration(rng);
    const Eigen::VectorXd v = randomVector(d.nv, rng, 0.5);
    const Dynamics dyn(d, q, v, legs);
    const Eigen::VectorXd a = contactConsistent(dyn, randomVector(d.nv, rng, 2.0));
    Eigen::VectorXd shares(legs.size());
    for (int i = 0; i < shares.size(); ++i) shares[i] = 0.2 + 0.8 * share(rng);
    const ContactTorques& r = solver.solveDistributed(dyn.M, dyn.h, dyn.Jc, a, shares);
    EXPECT_EQ(r.contact_count, static_cast<int>(legs.size()));
    const Eigen::VectorXd f = r.forces.head(3 * legs.size());
    Eigen::VectorXd eom = dyn.M * a + dyn.h - dyn.Jc.transpose() * f;
    eom.head(d.n) -= r.tau;
    if (solver.distribution().clampedCount() == 0) {
      EXPECT_EQ(r.status, SolveStatus::Ok);
      EXPECT_LT(eom.norm(), 1e-9) << "contacts " << legs.size();
    }
    // τ is exact on the joint rows in every case: only the base rows can be left over.
    EXPECT_LT(eom.head(d.n).norm(), 1e-9);
    for (int i = 0; i < r.contact_count; ++i) EXPECT_GE(r.contacts[i].normal, 0.0) << "trial " << trial;
    EXPECT_NEAR(r.residual, eom.norm(), 1e-12);
  }
}

// Standing on four feet with the hind-right's share 0 (its lift-off): it carries nothing, the
// others carry the weight pushing and inside the cone, and the result equals the minimum-norm
// torques' EOM (both exact: the same a, different f).
TEST(ContactConsistentTorques, AZeroShareUnloadsAFootBeforeItsLiftOff) {
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  solver.setFriction(d.robot.friction);
  Configuration q = Configuration::neutral(d.model);
  q.joints = d.robot.stanceJoints(d.model);
  q.base_position = Eigen::Vector3d(0, 0, 0.146);
  Data data(d.model);
  forwardKinematics(d.model, data, q);
  // Shift the base so the COG sits at the centroid of feet 0, 1, 2.
  const Eigen::Vector3d centroid = (data.frame_position[d.feet[0]] + data.frame_position[d.feet[1]] +
                                    data.frame_position[d.feet[2]]) / 3.0;
  centerOfGravity(d.model, data);
  q.base_position.head<2>() += centroid.head<2>() - data.cog.head<2>();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(d.nv);
  const Dynamics dyn(d, q, zero, {0, 1, 2, 3});
  const ContactTorques& r = solver.solveDistributed(dyn.M, dyn.h, dyn.Jc, zero, Eigen::Vector4d(1, 1, 1, 0));
  EXPECT_EQ(r.forces.segment<3>(9).norm(), 0.0);
  EXPECT_TRUE(r.all_pushing && r.all_in_cone);
  EXPECT_LT(r.residual, 1e-9);
  const double weight = d.model.totalMass() * 9.81;
  EXPECT_NEAR(r.forces[2] + r.forces[5] + r.forces[8], weight, 1e-9 * weight);
}

TEST(ContactConsistentTorques, AllocatesNothingAcrossContactChanges) {
  const LittleDog& d = dog();
  ContactConsistentTorques solver(d.n, 4);
  solver.setTorqueLimits(d.robot.torqueLimits(d.model));
  std::mt19937 rng(6);
  const Configuration q = d.configuration(rng);
  const Eigen::VectorXd v = randomVector(d.nv, rng, 0.5), a = randomVector(d.nv, rng, 1.0);
  const Dynamics four(d, q, v, {0, 1, 2, 3}), three(d, q, v, {0, 1, 3});
  double sum = 0.0;
  testing::AllocationScope scope;
  for (int i = 0; i < 6; ++i) {
    const Dynamics& dyn = i % 2 ? three : four;
    sum += solver.solve(dyn.M, dyn.h, dyn.Jc, a).residual;
    sum += solver.solve(dyn.M, dyn.h, dyn.Jc.topRows(6), a).residual;  // and two contacts
    sum += solver.solveDistributed(dyn.M, dyn.h, dyn.Jc, a, Eigen::Vector4d(1, 0.5, 0, 1)).residual;
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(ContactConsistentTorques, BadInputIsRejectedWithOneLine) {
  const LittleDog& d = dog();
  EXPECT_THROW(ContactConsistentTorques(0, 1), InvalidArgument);
  EXPECT_THROW(ContactConsistentTorques(d.n, 7), InvalidArgument);  // 21 rows > 18 coordinates
  ContactConsistentTorques solver(d.n, 4);
  EXPECT_THROW(solver.setFriction(-0.1), InvalidArgument);
  EXPECT_THROW(solver.setTorqueLimits(Eigen::VectorXd::Zero(d.n)), InvalidArgument);
  const Eigen::MatrixXd M = Eigen::MatrixXd::Identity(d.nv, d.nv);
  const Eigen::VectorXd h = Eigen::VectorXd::Zero(d.nv);
  try {
    solver.solve(M, h, Eigen::MatrixXd::Zero(4, d.nv), h);
    FAIL() << "a 4-row contact Jacobian was accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "ContactConsistentTorques::solve: contact Jacobian is 4x18, expected 3k x 18 with k <= 4");
  }
  EXPECT_THROW(solver.solve(M, h, Eigen::MatrixXd::Zero(15, d.nv), h), InvalidArgument);  // 5 contacts > 4
  EXPECT_THROW(solver.solve(M.topRows(17), h, Eigen::MatrixXd::Zero(3, d.nv), h), InvalidArgument);
}

}  // namespace
}  // namespace legik
