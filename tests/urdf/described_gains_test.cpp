// The servo rules of legik describe, checked against oracles of their own: the static sag by
// finite differences of forward kinematics and by the displaced pose itself, the servo's
// stability by the spectral radius of the sampled closed loop, and the zero-order-hold bound the
// rule rests on by that loop's literal matrix.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "urdf/describer_checks.hpp"

namespace legik {
namespace {

namespace rules = urdf::describe_rules;
const std::string kRobots = std::string(LEGIK_SOURCE_DIR) + "/robots/";

struct Case {
  urdf::DescribedRobot described;
  RobotDescription d;
  Model model;
  Configuration q;
};
Case load(const std::string& urdf_path) {
  urdf::DescribedRobot r = urdf::describeRobot(urdf_path);
  RobotDescription d = testing::writtenAndLoaded(r);
  Model m = d.buildModel();
  Configuration q = Configuration::neutral(m);
  q.joints = d.stanceJoints(m);
  return {std::move(r), std::move(d), std::move(m), q};
}

// A stance foot carrying f = M g / (legs − 1) upward, the joints springs of stiffness kp: the
// joints give way by δq = Jᵀf / kp, J by central differences of the foot's position; the sag is
// how far the foot then moves, measured at the displaced pose.
TEST(DescribedGains, KpSagsAStanceLegOneMillimetreUnderItsShareOfTheWeight) {
  for (const std::string urdf : {"littledog/littledog.urdf", "testbots/longdog.urdf", "testbots/drakedog.urdf"}) {
    SCOPED_TRACE(urdf);
    const Case c = load(kRobots + urdf);
    const double f = c.model.totalMass() * 9.81 / (c.d.legs.size() - 1);
    const std::vector<int> feet = c.d.footFrames(c.model);
    Data data(c.model);
    const auto foot = [&](const Configuration& q, int f) {
      forwardKinematics(c.model, data, q);
      return Eigen::Vector3d(data.frame_position[f]);
    };
    double worst = 0.0;
    for (size_t leg = 0; leg < feet.size(); ++leg) {
      Configuration displaced = c.q;
      double sag = 0.0;  // to first order, J_z δq
      for (const std::string& name : c.described.legs[leg].joints) {
        const int j = c.model.jointIndex(name);
        Configuration plus = c.q, minus = c.q;
        plus.joints[j] += 1e-6;
        minus.joints[j] -= 1e-6;
        const double dz = (foot(plus, feet[leg]).z() - foot(minus, feet[leg]).z()) / 2e-6;  // J_z column
        const double dq = dz * f / c.d.servo.kp;  // δq = J_zᵀ f / kp, f along +z
        displaced.joints[j] += dq;
        sag += dz * dq;
      }
      // The displaced pose itself moves the foot by the same to within second-order terms
      // (δq ~ 0.02 rad: a few per cent).
      const double moved = foot(displaced, feet[leg]).z() - foot(c.q, feet[leg]).z();
      EXPECT_NEAR(moved, sag, 0.05 * sag) << c.d.legs[leg].name;
      worst = std::max(worst, sag);
    }
    // kp is rounded up to 3 digits: the sag is at most the rule's 1 mm and at least 0.99 of it.
    EXPECT_LE(worst, rules::max_static_sag * (1 + 1e-6));
    EXPECT_GE(worst, rules::max_static_sag * 0.99);
  }
}

// The joint-space inertia with the base held, revolute joints, plus the armature.
Eigen::MatrixXd jointInertia(const Case& c) {
  Data data(c.model);
  Eigen::MatrixXd M(c.model.velocityCount(), c.model.velocityCount());
  massMatrix(c.model, data, c.q, M);
  std::vector<int> rev;
  for (int j = 0; j < c.model.jointCount(); ++j)
    if (c.model.body(Model::bodyOfJoint(j)).joint_type == JointType::Revolute) rev.push_back(j);
  Eigen::MatrixXd Mr(rev.size(), rev.size());
  for (size_t a = 0; a < rev.size(); ++a)
    for (size_t b = 0; b < rev.size(); ++b) Mr(a, b) = M(rev[a], rev[b]);
  Mr.diagonal().array() += c.d.servo.armature;
  return Mr;
}

// The PD τ = −kp q − kd q̇ computed every dt and held (zero-order hold) on M q̈ = τ: over one
// period q⁺ = q + dt q̇ + ½dt² q̈, q̇⁺ = q̇ + dt q̈, q̈ = M⁻¹τ at the period's start.
Eigen::MatrixXd sampledLoop(const Eigen::MatrixXd& M, double kp, double kd, double dt) {
  const int n = static_cast<int>(M.rows());
  const Eigen::MatrixXd Minv = M.inverse();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd A(2 * n, 2 * n);
  A << I - 0.5 * dt * dt * kp * Minv, dt * I - 0.5 * dt * dt * kd * Minv, -dt * kp * Minv, I - dt * kd * Minv;
  return A;
}
double spectralRadius(const Eigen::MatrixXd& A) { return A.eigenvalues().cwiseAbs().maxCoeff(); }

TEST(DescribedGains, ServoIsStableAtTheControlRateAndCriticallyDampedOnItsStiffestMode) {
  for (const std::string urdf : {"littledog/littledog.urdf", "testbots/longdog.urdf", "testbots/hexapod.urdf"}) {
    SCOPED_TRACE(urdf);
    const Case c = load(kRobots + urdf);
    const Eigen::MatrixXd M = jointInertia(c);
    const double kp = c.d.servo.kp, kd = c.d.servo.kd, dt = rules::control_period;
    EXPECT_LT(spectralRadius(sampledLoop(M, kp, kd, dt)), 1.0);
    const double stiffest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M).eigenvalues()[0];
    EXPECT_LE(std::sqrt(kp / stiffest) * dt, rules::max_omega_dt * 1.001);
    EXPECT_NEAR(kd, 2 * std::sqrt(kp * stiffest), 5e-3 * kd);  // ζ = 1, kd rounded to 3 digits
  }
}

bool isSlide(const Model& m, int j) { return m.body(Model::bodyOfJoint(j)).joint_type == JointType::Prismatic; }

// The hexapod's telescopic legs (leg1, leg4 end in a slide): the same sag rule on the slides
// alone, kp in N/m. The oracle: the weight share M g / (legs − 1) and each slide's vertical
// Jacobian by central differences, kp = f · max over legs Σ (∂z/∂q_slide)² / 1 mm computed here;
// the displaced pose moves the foot by that sag.
TEST(DescribedGains, HexapodSlidesGetTheSagRuleInNewtonsPerMetre) {
  const Case c = load(kRobots + "testbots/hexapod.urdf");
  ASSERT_TRUE(c.d.servo.prismatic.has_value());
  const double kp = c.d.servo.prismatic->kp;
  const double f = c.model.totalMass() * 9.81 / (c.d.legs.size() - 1);
  const std::vector<int> feet = c.d.footFrames(c.model);
  Data data(c.model);
  const auto footZ = [&](const Configuration& q, int frame) {
    forwardKinematics(c.model, data, q);
    return data.frame_position[frame].z();
  };
  double stiffest = 0.0, worst = 0.0, stiffest_revolute = 0.0;
  int slides = 0;
  for (size_t leg = 0; leg < feet.size(); ++leg) {
    Configuration displaced = c.q;
    double compliance = 0.0, sag = 0.0, revolute = 0.0;
    for (const std::string& name : c.described.legs[leg].joints) {
      const int j = c.model.jointIndex(name);
      Configuration plus = c.q, minus = c.q;
      plus.joints[j] += 1e-6;
      minus.joints[j] -= 1e-6;
      const double dz = (footZ(plus, feet[leg]) - footZ(minus, feet[leg])) / 2e-6;
      if (!isSlide(c.model, j)) {
        revolute += dz * dz;
        continue;
      }
      ++slides;
      compliance += dz * dz;
      displaced.joints[j] += dz * f / kp;  // δq = J_zᵀ f / kp
      sag += dz * dz * f / kp;
    }
    stiffest_revolute = std::max(stiffest_revolute, revolute);
    if (compliance == 0.0) continue;
    // A slide is linear: the displaced pose moves the foot by the first-order sag, to 1e-6.
    EXPECT_NEAR(footZ(displaced, feet[leg]) - footZ(c.q, feet[leg]), sag, 1e-6 * sag) << c.d.legs[leg].name;
    stiffest = std::max(stiffest, compliance);
    worst = std::max(worst, sag);
  }
  EXPECT_EQ(slides, 2);
  const double rule = f * stiffest / rules::max_static_sag;  // N/m
  EXPECT_GE(kp, rule);
  EXPECT_LE(kp, rule * 1.01);  // rounded up to 3 significant digits
  EXPECT_LE(worst, rules::max_static_sag * (1 + 1e-6));
  EXPECT_GE(worst, rules::max_static_sag * 0.99);
  EXPECT_NEAR(c.described.servo.prismatic.sag, worst, 1e-9);
  // The revolute joints keep their own rule, over the revolute joints alone (N·m/rad).
  const double revolute_rule = f * stiffest_revolute / rules::max_static_sag;
  EXPECT_GE(c.d.servo.kp, revolute_rule * (1 - 1e-6));  // the differences' error: ~1e-10 of it
  EXPECT_LE(c.d.servo.kp, revolute_rule * 1.01);
}

// The sampled PD of every joint together, the slides with their gains (N/m, kg) and the
// revolute joints with theirs: stable at the control rate (the per-kind rule bounds each
// kind's stiffest mode; the coupled loop must agree), and critically damped on the slides'
// stiffest mode.
TEST(DescribedGains, HexapodServoWithBothJointKindsIsStableAtTheControlRate) {
  const Case c = load(kRobots + "testbots/hexapod.urdf");
  ASSERT_TRUE(c.d.servo.prismatic.has_value());
  const int n = c.model.jointCount();
  Data data(c.model);
  Eigen::MatrixXd Mfull(c.model.velocityCount(), c.model.velocityCount());
  massMatrix(c.model, data, c.q, Mfull);
  Eigen::MatrixXd M = Mfull.topLeftCorner(n, n);  // base held: the joints' block
  Eigen::VectorXd kp(n), kd(n);
  std::vector<int> slides;
  for (int j = 0; j < n; ++j) {
    const ServoGains g = c.d.servo.of(c.model.body(Model::bodyOfJoint(j)).joint_type);
    M(j, j) += g.armature;
    kp[j] = g.kp;
    kd[j] = g.kd;
    if (isSlide(c.model, j)) slides.push_back(j);
  }
  const double dt = rules::control_period;
  const Eigen::MatrixXd Minv = M.inverse();
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd K = kp.asDiagonal(), D = kd.asDiagonal();
  Eigen::MatrixXd A(2 * n, 2 * n);
  A << I - 0.5 * dt * dt * Minv * K, dt * I - 0.5 * dt * dt * Minv * D, -dt * Minv * K, I - dt * Minv * D;
  EXPECT_LT(spectralRadius(A), 1.0);
  Eigen::MatrixXd Ms(slides.size(), slides.size());
  for (size_t a = 0; a < slides.size(); ++a)
    for (size_t b = 0; b < slides.size(); ++b) Ms(a, b) = M(slides[a], slides[b]);
  const double lightest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(Ms).eigenvalues()[0];  // kg, with armature
  const ServoGains& g = *c.d.servo.prismatic;
  EXPECT_LE(std::sqrt(g.kp / lightest) * dt, rules::max_omega_dt * 1.001);
  EXPECT_NEAR(g.kd, 2 * std::sqrt(g.kp * lightest), 5e-3 * g.kd);
}

// The bound behind the rule (docs/describe.md): with ζ = 1 the sampled loop of one joint is
// stable for ω dt < 1 and unstable beyond.
TEST(DescribedGains, ZeroOrderHoldPdWithUnitDampingRatioIsStableBelowOmegaDtOne) {
  const double dt = rules::control_period, I = 1e-3;
  for (const double omega_dt : {0.25, 0.9, 0.99, 1.01, 1.2}) {
    const double omega = omega_dt / dt;
    const Eigen::MatrixXd M = Eigen::MatrixXd::Constant(1, 1, I);
    const double rho = spectralRadius(sampledLoop(M, I * omega * omega, 2 * I * omega, dt));
    if (omega_dt < 1) {
      EXPECT_LT(rho, 1.0) << omega_dt;
    } else {
      EXPECT_GT(rho, 1.0) << omega_dt;
    }
  }
}

}  // namespace
}  // namespace legik
