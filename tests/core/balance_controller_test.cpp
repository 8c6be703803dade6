// Tests of the three controllers (17), (19), (23), the adaptive method 3 and the swing
// distortion (25), on random quadruped-shaped matrices (nv = 18; 12 stance rows in four-leg
// stance, 9 stance rows + 3 swing rows in three-leg stance; J_cogxy 2 rows, J_P 4 rows).
#include "legik/ik/balance_controller.hpp"

#include <gtest/gtest.h>

#include "support/random_matrix.hpp"

#include <random>

#include "legik/ik/reference_method3.hpp"
#include "legik/ik/swing_distortion.hpp"
#include "support/allocation_counter.hpp"

namespace legik {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
constexpr int kNv = 18;

using testing::randomMatrix;

struct Scenario {
  MatrixXd stance, swing, cogxy, posture;
  VectorXd swing_velocity, cogxy_velocity, posture_velocity;

  BalanceTasks tasks() const {
    return BalanceTasks{.stance = stance,
                        .cogxy = cogxy,
                        .posture = posture,
                        .cogxy_velocity = cogxy_velocity,
                        .posture_velocity = posture_velocity,
                        .swing = swing,
                        .swing_velocity = swing_velocity};
  }
  MatrixXd JB() const { return (MatrixXd(stance.rows() + 2, kNv) << stance, cogxy).finished(); }
  MatrixXd JA() const {  // paper order [stance; swing; cogxy]
    return (MatrixXd(stance.rows() + swing.rows() + 2, kNv) << stance, swing, cogxy).finished();
  }
  VectorXd xA() const {
    return (VectorXd(stance.rows() + swing.rows() + 2)
                << VectorXd::Zero(stance.rows()), swing_velocity, cogxy_velocity)
        .finished();
  }
  VectorXd xB() const {
    return (VectorXd(stance.rows() + 2) << VectorXd::Zero(stance.rows()), cogxy_velocity)
        .finished();
  }
};

// conflict < 0: a random (full-rank) swing Jacobian. conflict ≥ 0: the swing rows are
// combinations of J_B's rows plus `conflict` times noise, so J_A is (nearly) singular; the
// swing target is then inconsistent with the stance/COG targets.
Scenario makeScenario(std::mt19937& rng, bool three_legs, double conflict = -1.0) {
  Scenario s;
  const int stance_rows = three_legs ? 9 : 12;
  s.stance = randomMatrix(rng, stance_rows, kNv);
  s.cogxy = randomMatrix(rng, 2, kNv);
  s.posture = randomMatrix(rng, 4, kNv);
  s.cogxy_velocity = randomMatrix(rng, 2, 1);
  s.posture_velocity = randomMatrix(rng, 4, 1);
  if (three_legs) {
    s.swing = conflict < 0.0 ? randomMatrix(rng, 3, kNv)
                             : MatrixXd(randomMatrix(rng, 3, stance_rows + 2) * s.JB() +
                                        conflict * randomMatrix(rng, 3, kNv));
    s.swing_velocity = randomMatrix(rng, 3, 1);
  } else {
    s.swing.resize(0, kNv);
    s.swing_velocity.resize(0);
  }
  return s;
}

// The equations exactly as the paper writes them: the posture level is N J_P# ẋ_P.
BalanceConfig literal() {
  BalanceConfig c;
  c.posture_tracking = PostureTracking::Literal;
  return c;
}

BalanceResult solveWith(BalanceController& c, BalanceMethod method, const Scenario& s,
                        double lambda = 0.05) {
  BalanceConfig config = c.config();
  config.method = method;
  config.lambda = lambda;
  c.setConfig(config);
  BalanceResult r(kNv);
  c.solve(s.tasks(), r);
  return r;
}

TEST(BalanceController, Method3WithZeroLambdaEqualsMethod1) {
  std::mt19937 rng(1);
  BalanceController controller(BalanceCapacity{});
  for (int trial = 0; trial < 20; ++trial) {
    const Scenario s = makeScenario(rng, trial % 2 == 0);
    const BalanceResult m1 = solveWith(controller, BalanceMethod::Method1, s);
    const BalanceResult m3 = solveWith(controller, BalanceMethod::Method3, s, 0.0);
    EXPECT_EQ(m1.status, SolveStatus::Ok);
    EXPECT_LT((m1.qdot - m3.qdot).norm(), 1e-9 * std::max(1.0, m1.qdot.norm()));
  }
}

TEST(BalanceController, Method3AgreesWithTheLiteralReferenceImplementation) {
  std::mt19937 rng(2);
  BalanceController controller(BalanceCapacity{}, literal());
  for (double conflict : {-1.0, 1e-2, 0.0}) {
    for (double lambda : {0.0, 0.01, 0.05, 0.3}) {
      for (bool three_legs : {true, false}) {
        if (conflict >= 0.0 && (!three_legs || lambda == 0.0)) continue;
        const Scenario s = makeScenario(rng, three_legs, conflict);
        const BalanceResult r = solveWith(controller, BalanceMethod::Method3, s, lambda);
        const VectorXd expected =
            reference::method3(s.stance, s.swing, s.cogxy, s.posture, s.swing_velocity,
                               s.cogxy_velocity, s.posture_velocity, lambda);
        EXPECT_LT((r.qdot - expected).norm(), 1e-9 * std::max(1.0, expected.norm()))
            << "lambda " << lambda << " conflict " << conflict << " three legs " << three_legs;
        if (conflict < 0.0) {  // full row rank: the closed-form (benchmark) reference agrees too
          const VectorXd closed =
              reference::method3ClosedForm(s.stance, s.swing, s.cogxy, s.posture, s.swing_velocity,
                                           s.cogxy_velocity, s.posture_velocity, lambda);
          EXPECT_LT((closed - expected).norm(), 1e-9 * std::max(1.0, expected.norm())) << "lambda " << lambda;
        }
      }
    }
  }
}

TEST(BalanceController, Methods1And2AgreeWithTheirLiteralEquations) {
  std::mt19937 rng(3);
  BalanceController controller(BalanceCapacity{}, literal());
  using reference::dampedPseudoInverse;
  using reference::nullSpaceProjector;
  using reference::pseudoInverse;
  for (bool three_legs : {true, false}) {
    const Scenario s = makeScenario(rng, three_legs);
    const double lambda = 0.05;
    // (17)
    const VectorXd q1 = pseudoInverse(s.JA()) * s.xA() +
                        nullSpaceProjector(s.JA()) * pseudoInverse(s.posture) * s.posture_velocity;
    EXPECT_LT((solveWith(controller, BalanceMethod::Method1, s).qdot - q1).norm(), 1e-9);
    // (19)
    VectorXd q2 = pseudoInverse(s.JB()) * s.xB() + nullSpaceProjector(s.JB()) *
                                                       nullSpaceProjector(s.JA(), lambda) *
                                                       pseudoInverse(s.posture) *
                                                       s.posture_velocity;
    if (three_legs) q2 += nullSpaceProjector(s.JB()) * pseudoInverse(s.swing) * s.swing_velocity;
    EXPECT_LT((solveWith(controller, BalanceMethod::Method2, s, lambda).qdot - q2).norm(), 1e-9);
  }
}

TEST(BalanceController, Methods2And3MeetStanceAndCogExactlyEvenWhenTheSwingTargetConflicts) {
  std::mt19937 rng(4);
  BalanceController controller(BalanceCapacity{});
  for (double conflict : {-1.0, 1e-3, 0.0}) {
    for (double lambda : {0.01, 0.05, 0.2}) {
      const Scenario s = makeScenario(rng, true, conflict);
      for (BalanceMethod m : {BalanceMethod::Method2, BalanceMethod::Method3}) {
        const BalanceResult r = solveWith(controller, m, s, lambda);
        EXPECT_LT((s.stance * r.qdot).norm(), 1e-9) << toString(m) << " lambda " << lambda;
        EXPECT_LT((s.cogxy * r.qdot - s.cogxy_velocity).norm(), 1e-9) << toString(m);
        EXPECT_NEAR(r.constraint_residual, (s.stance * r.qdot).norm(), 1e-12);
        EXPECT_EQ(r.status, SolveStatus::Ok);
      }
    }
  }
}

TEST(BalanceController, LowerPrioritiesNeverChangeAHigherLevelsResult) {
  std::mt19937 rng(5);
  BalanceController controller(BalanceCapacity{});
  for (double conflict : {-1.0, 1e-3}) {
    Scenario s = makeScenario(rng, true, conflict);
    s.posture.row(0) = s.cogxy.row(1) + s.stance.row(2);  // posture also conflicts with J_B
    for (BalanceMethod m : {BalanceMethod::Method2, BalanceMethod::Method3,
                            BalanceMethod::AdaptiveMethod3}) {
      const VectorXd before = solveWith(controller, m, s).qdot;
      Scenario changed = s;
      changed.posture_velocity = randomMatrix(rng, 4, 1) * 10.0;
      changed.swing_velocity = randomMatrix(rng, 3, 1) * 10.0;
      const VectorXd after = solveWith(controller, m, changed).qdot;
      EXPECT_GT((after - before).norm(), 1e-3);  // the change did act
      EXPECT_LT((s.JB() * (after - before)).norm(), 1e-9) << toString(m);
    }
  }
  // Method 1: J_A is the top level, J_P below it.
  Scenario s = makeScenario(rng, true);
  s.posture.row(0) = s.swing.row(0);
  const VectorXd before = solveWith(controller, BalanceMethod::Method1, s).qdot;
  s.posture_velocity *= -4.0;
  const VectorXd after = solveWith(controller, BalanceMethod::Method1, s).qdot;
  EXPECT_GT((after - before).norm(), 1e-3);
  EXPECT_LT((s.JA() * (after - before)).norm(), 1e-9);
}

TEST(BalanceController, Method1AtASingularJAReportsSingularAndStaysFinite) {
  std::mt19937 rng(6);
  BalanceController controller(BalanceCapacity{});
  const Scenario s = makeScenario(rng, true, 0.0);  // swing rows exactly in span(J_B)
  const BalanceResult r = solveWith(controller, BalanceMethod::Method1, s);
  EXPECT_EQ(r.status, SolveStatus::Singular);
  EXPECT_TRUE(r.qdot.allFinite());
  EXPECT_TRUE(r.joint_qdot.allFinite());
  EXPECT_LT(r.sigma_min_A, 1e-9);
  EXPECT_LT(r.qdot.norm(), 1e3);
  // Damping removes the singularity.
  const BalanceResult r3 = solveWith(controller, BalanceMethod::Method3, s, 0.05);
  EXPECT_EQ(r3.status, SolveStatus::Ok);
}

TEST(BalanceController, DampedMethodsStayBoundedNearASingularity) {
  std::mt19937 rng(7);
  BalanceController controller(BalanceCapacity{});
  BalanceConfig config;
  config.rank_tolerance = 1e-12;  // let method 1 invert the nearly singular J_A
  controller.setConfig(config);
  for (double conflict : {1e-5, 1e-7}) {
    const Scenario s = makeScenario(rng, true, conflict);
    const double scale = s.xA().norm() + s.posture_velocity.norm();
    const BalanceResult m1 = solveWith(controller, BalanceMethod::Method1, s);
    EXPECT_GT(m1.qdot.norm(), 1e3 * scale) << "method 1 blows up (conflict " << conflict << ")";
    for (BalanceMethod m : {BalanceMethod::Method2, BalanceMethod::Method3,
                            BalanceMethod::AdaptiveMethod3}) {
      const BalanceResult r = solveWith(controller, m, s, 0.05);
      EXPECT_LT(r.qdot.norm(), 50.0 * scale) << toString(m) << " conflict " << conflict;
      EXPECT_TRUE(r.qdot.allFinite());
    }
  }
}

TEST(BalanceController, AdaptiveDampingFollowsItsLawAndIsMethod1AwayFromSingularities) {
  EXPECT_EQ(BalanceController::adaptiveDamping(0.2, 0.1, 0.05), 0.0);
  EXPECT_EQ(BalanceController::adaptiveDamping(0.1, 0.1, 0.05), 0.0);
  EXPECT_DOUBLE_EQ(BalanceController::adaptiveDamping(0.0, 0.1, 0.05), 0.05);
  EXPECT_DOUBLE_EQ(BalanceController::adaptiveDamping(0.05, 0.1, 0.05), 0.05 * std::sqrt(0.75));

  std::mt19937 rng(8);
  BalanceController controller(BalanceCapacity{});
  BalanceConfig config;
  config.epsilon = 1e-3;
  config.lambda_max = 0.1;
  controller.setConfig(config);
  // Well conditioned: σ_min(J_A) > ε, no damping, method 1's answer.
  const Scenario good = makeScenario(rng, true);
  const BalanceResult adaptive = solveWith(controller, BalanceMethod::AdaptiveMethod3, good);
  EXPECT_GT(adaptive.sigma_min_A, config.epsilon);
  EXPECT_EQ(adaptive.lambda, 0.0);
  const BalanceResult m1 = solveWith(controller, BalanceMethod::Method1, good);
  EXPECT_LT((adaptive.qdot - m1.qdot).norm(), 1e-9);
  // Nearly singular: λ from the law, and the answer is method 3 with that λ.
  const Scenario bad = makeScenario(rng, true, 1e-5);
  const BalanceResult near = solveWith(controller, BalanceMethod::AdaptiveMethod3, bad);
  EXPECT_LT(near.sigma_min_A, config.epsilon);
  EXPECT_NEAR(near.lambda,
              BalanceController::adaptiveDamping(near.sigma_min_A, config.epsilon, 0.1), 1e-12);
  EXPECT_GT(near.lambda, 0.09);
  const BalanceResult fixed = solveWith(controller, BalanceMethod::Method3, bad, near.lambda);
  EXPECT_LT((near.qdot - fixed.qdot).norm(), 1e-9);
}

TEST(BalanceController, ReportsDiagnosticsResidualsAndTheJointCommand) {
  std::mt19937 rng(9);
  BalanceController controller(BalanceCapacity{});
  const Scenario s = makeScenario(rng, true, 1e-2);
  const BalanceResult r = solveWith(controller, BalanceMethod::Method2, s, 0.05);
  EXPECT_EQ(r.method, BalanceMethod::Method2);
  EXPECT_EQ(r.lambda, 0.05);
  EXPECT_EQ(r.joint_qdot, r.qdot.head(12));
  const Eigen::JacobiSVD<MatrixXd> svdA(s.JA()), svdB(s.JB());
  EXPECT_NEAR(r.sigma_min_A, svdA.singularValues()(13), 1e-8);
  EXPECT_NEAR(r.sigma_min_B, svdB.singularValues()(10), 1e-8);
  EXPECT_NEAR(r.swing_error, (s.swing * r.qdot - s.swing_velocity).norm(), 1e-12);
  EXPECT_NEAR(r.cogxy_error, (s.cogxy * r.qdot - s.cogxy_velocity).norm(), 1e-12);
  EXPECT_NEAR(r.posture_error, (s.posture * r.qdot - s.posture_velocity).norm(), 1e-12);
  EXPECT_GT(r.swing_error, 1e-3);  // the conflicting swing target is not met by method 2
}

TEST(BalanceController, RejectsInconsistentInputAndConfig) {
  BalanceController controller(BalanceCapacity{});
  std::mt19937 rng(10);
  Scenario s = makeScenario(rng, true);
  BalanceResult r(kNv);
  s.cogxy_velocity.resize(3);
  EXPECT_THROW(controller.solve(s.tasks(), r), std::invalid_argument);
  s = makeScenario(rng, true);
  s.posture = randomMatrix(rng, 4, 17);
  EXPECT_THROW(controller.solve(s.tasks(), r), std::invalid_argument);
  s = makeScenario(rng, true);
  BalanceResult wrong(20);
  EXPECT_THROW(controller.solve(s.tasks(), wrong), std::invalid_argument);
  BalanceConfig config;
  config.lambda = -0.1;
  EXPECT_THROW(controller.setConfig(config), std::invalid_argument);
  config = BalanceConfig{};
  config.epsilon = 0.0;
  EXPECT_THROW(controller.setConfig(config), std::invalid_argument);
}

TEST(SwingDistortion, IsZeroForMethod3WithoutDamping) {
  std::mt19937 rng(11);
  SwingDistortion distortion(kNv, 9);
  SwingDistortionResult out;
  for (int trial = 0; trial < 5; ++trial) {
    const Scenario s = makeScenario(rng, true);
    distortion.compute(s.stance, s.swing, s.cogxy, 0.0, out);
    EXPECT_LT(out.norm_E3, 1e-9);
    EXPECT_GT(out.norm_E2, 1e-3);  // method 2 distorts even without conflict
  }
}

TEST(SwingDistortion, ShrinksAsLambdaShrinks) {
  std::mt19937 rng(12);
  SwingDistortion distortion(kNv, 9);
  SwingDistortionResult out;
  const Scenario s = makeScenario(rng, true, 0.3);  // a mild swing/COG conflict
  double previous = INFINITY;
  for (double lambda : {0.4, 0.2, 0.1, 0.05, 0.02, 0.01}) {
    distortion.compute(s.stance, s.swing, s.cogxy, lambda, out);
    EXPECT_LT(out.norm_E3, previous) << "lambda " << lambda;
    previous = out.norm_E3;
  }
  EXPECT_LT(out.norm_E3, out.norm_E2);  // the paper's Fig. 6 ordering at small λ
}

TEST(SwingDistortion, PredictsTheSwingTrackingOfMethods2And3) {
  // With zero COG and posture targets: J_swing q̇ = (I − E) ẋ_swing.
  std::mt19937 rng(13);
  BalanceController controller(BalanceCapacity{}, literal());
  SwingDistortion distortion(kNv, 9);
  SwingDistortionResult out;
  Scenario s = makeScenario(rng, true, 0.1);
  s.cogxy_velocity.setZero();
  s.posture_velocity.setZero();
  const double lambda = 0.05;
  distortion.compute(s.stance, s.swing, s.cogxy, lambda, out);
  const Eigen::Vector3d x = s.swing_velocity;
  const VectorXd q2 = solveWith(controller, BalanceMethod::Method2, s, lambda).qdot;
  const VectorXd q3 = solveWith(controller, BalanceMethod::Method3, s, lambda).qdot;
  EXPECT_LT((s.swing * q2 - (Eigen::Matrix3d::Identity() - out.E2) * x).norm(), 1e-9);
  EXPECT_LT((s.swing * q3 - (Eigen::Matrix3d::Identity() - out.E3) * x).norm(), 1e-9);

  // Method 2's joint-columns reading of J_swing#: the same identity with its own E_2, which
  // differs from the literal one (the test would pass by accident otherwise).
  BalanceConfig joints = controller.config();
  joints.method2_swing = SwingInverse::JointColumns;
  controller.setConfig(joints);
  SwingDistortionResult out_joints;
  distortion.compute(s.stance, s.swing, s.cogxy, lambda, out_joints, true);
  const VectorXd q2j = solveWith(controller, BalanceMethod::Method2, s, lambda).qdot;
  EXPECT_LT((s.swing * q2j - (Eigen::Matrix3d::Identity() - out_joints.E2) * x).norm(), 1e-9);
  EXPECT_GT((out_joints.E2 - out.E2).norm(), 1e-3);
  EXPECT_EQ(out_joints.E3, out.E3);
}

TEST(BalanceController, NoHeapAllocationAcrossMethodsAndContactSwitches) {
  std::mt19937 rng(14);
  BalanceController controller(BalanceCapacity{});
  SwingDistortion distortion(kNv, 12);
  const Scenario four = makeScenario(rng, false), three = makeScenario(rng, true),
                 singular = makeScenario(rng, true, 0.0);
  const BalanceTasks tasks[] = {four.tasks(), three.tasks(), four.tasks(), singular.tasks(),
                                three.tasks()};
  BalanceResult result(kNv);
  SwingDistortionResult out;
  BalanceConfig config;
  legik::testing::AllocationScope scope;
  for (BalanceMethod m : {BalanceMethod::Method1, BalanceMethod::Method2, BalanceMethod::Method3,
                          BalanceMethod::AdaptiveMethod3}) {
    config.method = m;
    controller.setConfig(config);
    for (const BalanceTasks& t : tasks) controller.solve(t, result);
  }
  distortion.compute(three.stance, three.swing, three.cogxy, 0.05, out);
  distortion.compute(singular.stance, singular.swing, singular.cogxy, 0.0, out);
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(result.qdot.allFinite());
}

}  // namespace
}  // namespace legik

namespace legik {
namespace {

TEST(BalanceController, SigmaMinDiagnosticsOffGivesTheSameCommand) {
  std::mt19937 rng(21);
  BalanceConfig off;
  off.sigma_min_diagnostics = false;
  BalanceController with(BalanceCapacity{}), without(BalanceCapacity{}, off);
  for (bool three_legs : {false, true}) {
    for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method2, BalanceMethod::Method3,
                                 BalanceMethod::AdaptiveMethod3}) {
      const Scenario s = makeScenario(rng, three_legs);
      const BalanceResult a = solveWith(with, method, s, 0.05);
      const BalanceResult b = solveWith(without, method, s, 0.05);
      EXPECT_LT((a.qdot - b.qdot).norm(), 1e-12 * (1.0 + a.qdot.norm())) << toString(method);
      EXPECT_EQ(a.status, b.status);
      EXPECT_TRUE(std::isnan(b.sigma_min_B));
      EXPECT_EQ(std::isnan(b.sigma_min_A), method != BalanceMethod::AdaptiveMethod3);
    }
  }
  // An exactly singular J_A is still reported, from the Cholesky pivots.
  const Scenario singular = makeScenario(rng, true, 0.0);
  const BalanceResult r = solveWith(without, BalanceMethod::Method1, singular);
  EXPECT_EQ(r.status, SolveStatus::Singular);
  EXPECT_TRUE(r.qdot.allFinite());
}

TEST(BalanceController, CompensatedPostureMeetsThePostureTaskWhereTheLiteralFormDoesNot) {
  // Random tasks leave nv − rows(J_A) = 18 − 14 = 4 free directions for the 4 posture rows, so
  // J_P q̇ = ẋ_P is feasible below the higher levels: the compensated form must meet it to
  // round-off, with the same higher-level solution; the literal N J_P# ẋ_P generically does not.
  std::mt19937 rng(21);
  BalanceController literal_controller(BalanceCapacity{}, literal());
  BalanceController compensated(BalanceCapacity{});
  ASSERT_EQ(compensated.config().posture_tracking, PostureTracking::Compensated);
  BalanceConfig undamped = compensated.config();
  undamped.posture_damping = 0.0;
  compensated.setConfig(undamped);
  for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method2, BalanceMethod::Method3}) {
    for (bool three_legs : {true, false}) {
      const Scenario s = makeScenario(rng, three_legs);
      const double lambda = method == BalanceMethod::Method1 ? 0.0 : 0.05;
      const BalanceResult lit = solveWith(literal_controller, method, s, lambda);
      const BalanceResult com = solveWith(compensated, method, s, lambda);
      const double scale = 1.0 + s.posture_velocity.norm();
      EXPECT_LT((s.posture * com.qdot - s.posture_velocity).norm(), 1e-9 * scale) << toString(method);
      EXPECT_GT((s.posture * lit.qdot - s.posture_velocity).norm(), 1e-3 * scale) << toString(method);
      // Same priorities: stance and COG (J_B) are untouched by the posture level.
      EXPECT_LT((s.JB() * (com.qdot - lit.qdot)).norm(), 1e-9 * scale) << toString(method);
      // Method 1 compensated is the recursive form (14) at its last level.
      if (method == BalanceMethod::Method1) {
        using reference::nullSpaceProjector;
        using reference::pseudoInverse;
        const VectorXd upper = pseudoInverse(s.JA()) * s.xA();
        const Eigen::MatrixXd NA = nullSpaceProjector(s.JA());
        const VectorXd recursive =
            upper + pseudoInverse(s.posture * NA) * (s.posture_velocity - s.posture * upper);
        EXPECT_LT((com.qdot - recursive).norm(), 1e-9 * std::max(1.0, recursive.norm()));
      }
    }
  }
}

}  // namespace
}  // namespace legik
