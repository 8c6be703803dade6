// Joint bounds above the task hierarchy (BalanceController, SNS saturation) and the bounds a
// model's joint limits give (joint_bounds.hpp). Oracles: the methods' equations written out
// densely on the Jacobians with the held joint's column deleted (Eigen's complete orthogonal
// decomposition for J#), and a brute-force integration of a joint driven at its bounds.
#include "legik/ik/joint_bounds.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>

#include "legik/error.hpp"
#include "legik/ik/balance_controller.hpp"
#include "legik/model/model_builder.hpp"
#include "support/allocation_counter.hpp"
#include "support/random_matrix.hpp"

namespace legik {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using testing::randomMatrix;
constexpr int kNv = 18, kN = 12;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Stack {
  MatrixXd stance, swing, cogxy, posture;
  VectorXd swing_velocity, cogxy_velocity, posture_velocity;
};

Stack randomStack(std::mt19937& rng, bool swing) {
  Stack s;
  s.stance = randomMatrix(rng, swing ? 9 : 12, kNv);
  s.cogxy = randomMatrix(rng, 2, kNv);
  s.posture = randomMatrix(rng, 4, kNv);
  s.swing = randomMatrix(rng, swing ? 3 : 0, kNv);
  s.swing_velocity = randomMatrix(rng, swing ? 3 : 0, 1);
  s.cogxy_velocity = randomMatrix(rng, 2, 1);
  s.posture_velocity = randomMatrix(rng, 4, 1);
  return s;
}

BalanceTasks tasksOf(const Stack& s, const VectorXd& lower, const VectorXd& upper) {
  return BalanceTasks{.stance = s.stance,
                      .cogxy = s.cogxy,
                      .posture = s.posture,
                      .cogxy_velocity = s.cogxy_velocity,
                      .posture_velocity = s.posture_velocity,
                      .swing = s.swing,
                      .swing_velocity = s.swing_velocity,
                      .joint_lower = lower,
                      .joint_upper = upper};
}

BalanceConfig literalConfig(BalanceMethod method) {
  BalanceConfig c;
  c.method = method;
  c.posture_tracking = PostureTracking::Literal;
  return c;
}

MatrixXd pinv(const MatrixXd& J) { return J.completeOrthogonalDecomposition().pseudoInverse(); }
MatrixXd dampedPinv(const MatrixXd& J, double lambda) {
  return J.transpose() * (J * J.transpose() + lambda * lambda * MatrixXd::Identity(J.rows(), J.rows())).inverse();
}
MatrixXd withoutColumn(const MatrixXd& J, int j) {
  MatrixXd out(J.rows(), J.cols() - 1);
  out << J.leftCols(j), J.rightCols(J.cols() - j - 1);
  return out;
}

// Method 1 (17) or 3 (23), literal posture, with joint j held at `value`: the equations on the
// Jacobians without column j and the targets less J_j·value; j put back at the end.
VectorXd heldReference(const Stack& s, BalanceMethod method, double lambda, int j, double value) {
  const MatrixXd JB_full = (MatrixXd(s.stance.rows() + 2, kNv) << s.stance, s.cogxy).finished();
  const MatrixXd JA_full = (MatrixXd(JB_full.rows() + s.swing.rows(), kNv) << JB_full, s.swing).finished();
  VectorXd xB = (VectorXd(JB_full.rows()) << VectorXd::Zero(s.stance.rows()), s.cogxy_velocity).finished();
  VectorXd xA = (VectorXd(JA_full.rows()) << xB, s.swing_velocity).finished();
  VectorXd xP = s.posture_velocity;
  xB -= JB_full.col(j) * value;
  xA -= JA_full.col(j) * value;
  xP -= s.posture.col(j) * value;
  const MatrixXd JA = withoutColumn(JA_full, j), JB = withoutColumn(JB_full, j), JP = withoutColumn(s.posture, j);
  const MatrixXd I = MatrixXd::Identity(kNv - 1, kNv - 1);
  VectorXd q;
  if (method == BalanceMethod::Method1) {
    const MatrixXd NA = I - pinv(JA) * JA;
    q = pinv(JA) * xA + NA * pinv(JP) * xP;
  } else {
    const MatrixXd NB = I - pinv(JB) * JB, NA = I - dampedPinv(JA, lambda) * JA;
    q = pinv(JB) * xB + NB * dampedPinv(JA, lambda) * xA + NB * NA * pinv(JP) * xP;
  }
  VectorXd full(kNv);
  full << q.head(j), value, q.tail(kNv - 1 - j);
  return full;
}

TEST(JointBoundsInTheHierarchy, BoundsThatDoNotBindChangeNothing) {
  std::mt19937 rng(11);
  for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method2, BalanceMethod::Method3,
                               BalanceMethod::AdaptiveMethod3}) {
    for (bool swing : {false, true}) {
      const Stack s = randomStack(rng, swing);
      BalanceController controller(BalanceCapacity{}, BalanceConfig{.method = method});
      BalanceResult free_result(kNv), bounded(kNv);
      controller.solve(tasksOf(s, VectorXd(), VectorXd()), free_result);
      const VectorXd wide = free_result.joint_qdot.cwiseAbs().array() + 1.0;
      controller.solve(tasksOf(s, -wide, wide), bounded);
      EXPECT_EQ(bounded.saturated_joints, 0);
      EXPECT_EQ(bounded.qdot, free_result.qdot) << toString(method);  // the same solve, bit for bit
    }
  }
}

// One joint's bound cut to half its unbounded rate: the controller holds it there and the other
// joints are the method's answer to the stack without that joint (the literal equations).
TEST(JointBoundsInTheHierarchy, AHeldJointGivesTheMethodOfTheStackWithoutIt) {
  std::mt19937 rng(12);
  for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method3}) {
    for (bool swing : {false, true}) {
      for (int trial = 0; trial < 5; ++trial) {
        const Stack s = randomStack(rng, swing);
        BalanceController controller(BalanceCapacity{}, literalConfig(method));
        BalanceResult free_result(kNv), bounded(kNv);
        controller.solve(tasksOf(s, VectorXd(), VectorXd()), free_result);
        int j = 0;
        free_result.joint_qdot.cwiseAbs().maxCoeff(&j);
        const double half = 0.5 * free_result.joint_qdot[j];
        VectorXd lower = VectorXd::Constant(kN, -kInf), upper = VectorXd::Constant(kN, kInf);
        (half > 0 ? upper : lower)[j] = half;
        controller.solve(tasksOf(s, lower, upper), bounded);
        ASSERT_EQ(bounded.saturated_joints, 1);
        EXPECT_EQ(bounded.joint_at_bound[j], half > 0 ? 1 : -1);
        EXPECT_EQ(bounded.joint_qdot[j], half);
        const VectorXd reference = heldReference(s, method, controller.config().lambda, j, half);
        EXPECT_LT((bounded.qdot - reference).norm(), 1e-9 * (1.0 + reference.norm()))
            << toString(method) << (swing ? " swing" : " stance") << " trial " << trial;
      }
    }
  }
}

// Tight bounds on every joint: the answer keeps them all, and the stance constraint (the top of
// the hierarchy) still holds while the free joints and the base leave it room.
TEST(JointBoundsInTheHierarchy, TightBoundsHoldEveryJointAndTheStanceWhereItHasRoom) {
  std::mt19937 rng(13);
  int cases_with_room = 0;
  for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method2, BalanceMethod::Method3,
                               BalanceMethod::AdaptiveMethod3}) {
    for (bool swing : {false, true}) {
      for (int trial = 0; trial < 10; ++trial) {
        const Stack s = randomStack(rng, swing);
        BalanceController controller(BalanceCapacity{}, BalanceConfig{.method = method});
        BalanceResult free_result(kNv), bounded(kNv);
        controller.solve(tasksOf(s, VectorXd(), VectorXd()), free_result);
        // Bounds at a random fraction of the free rate of every other joint (in a random half),
        // some of them the other side of 0; the rest unbounded.
        std::uniform_real_distribution<double> fraction(-0.2, 0.9);
        std::bernoulli_distribution bounded_joint(0.5);
        VectorXd lower = VectorXd::Constant(kN, -kInf), upper = VectorXd::Constant(kN, kInf);
        for (int j = 0; j < kN; ++j) {
          const double a = std::abs(free_result.joint_qdot[j]);
          const double lo = -fraction(rng) * a, hi = std::max(lo, fraction(rng) * a);
          if (!bounded_joint(rng)) continue;
          lower[j] = lo;
          upper[j] = hi;
        }
        controller.solve(tasksOf(s, lower, upper), bounded);
        for (int j = 0; j < kN; ++j) {
          EXPECT_GE(bounded.joint_qdot[j], lower[j] - 1e-12 * (1 + std::abs(lower[j])));
          EXPECT_LE(bounded.joint_qdot[j], upper[j] + 1e-12 * (1 + std::abs(upper[j])));
          if (bounded.joint_at_bound[j] != 0) {
            EXPECT_EQ(bounded.joint_qdot[j], bounded.joint_at_bound[j] > 0 ? upper[j] : lower[j]);
          }
        }
        EXPECT_EQ(bounded.saturated_joints, (bounded.joint_at_bound.array() != 0).count());
        // The stance rows are met exactly while the level holding them (J_A in method 1, J_B in
        // the others) keeps full row rank: 6 base columns + the free joints ≥ its rows.
        const int level_rows = s.stance.rows() + 2 + (method == BalanceMethod::Method1 ? s.swing.rows() : 0);
        if (6 + kN - bounded.saturated_joints >= level_rows) {
          ++cases_with_room;
          EXPECT_LT((s.stance * bounded.qdot).norm(), 1e-8 * (1.0 + bounded.qdot.norm())) << toString(method);
        }
      }
    }
  }
  EXPECT_GT(cases_with_room, 10);  // the check above ran
}

TEST(JointBoundsInTheHierarchy, NoHeapAllocationWithBounds) {
  std::mt19937 rng(14);
  const Stack four = randomStack(rng, false), three = randomStack(rng, true);
  BalanceController controller(BalanceCapacity{}, BalanceConfig{});
  BalanceResult result(kNv);
  const VectorXd lower = VectorXd::Constant(kN, -0.05), upper = VectorXd::Constant(kN, 0.05);
  const BalanceTasks a = tasksOf(four, lower, upper), b = tasksOf(three, lower, upper);
  controller.solve(a, result);
  controller.solve(b, result);
  legik::testing::AllocationScope scope;
  for (int i = 0; i < 3; ++i) {
    controller.solve(a, result);
    controller.solve(b, result);
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_GT(result.saturated_joints, 0);
}

TEST(JointBoundsInTheHierarchy, BoundsOfTheWrongSizeAreRefused) {
  std::mt19937 rng(15);
  const Stack s = randomStack(rng, false);
  BalanceController controller(BalanceCapacity{}, BalanceConfig{});
  BalanceResult result(kNv);
  EXPECT_THROW(controller.solve(tasksOf(s, VectorXd::Zero(3), VectorXd::Zero(3)), result), InvalidArgument);
  EXPECT_THROW(controller.solve(tasksOf(s, VectorXd::Zero(kN), VectorXd()), result), InvalidArgument);
}

JointLimits oneJoint(double lower, double upper, double velocity) {
  return JointLimits{VectorXd::Constant(1, lower), VectorXd::Constant(1, upper), VectorXd::Constant(1, velocity)};
}

// Velocity level: one tick of q̇ at either bound lands inside the range, at its edge when the
// position binds, and never faster than the velocity limit.
TEST(JointVelocityBounds, OneTickAtTheBoundsStaysInTheRange) {
  const double dt = 0.002;
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> position(-1.5, 1.5), speed(0.5, 10.0);
  for (int trial = 0; trial < 200; ++trial) {
    const JointLimits limits = oneJoint(-1.0, 1.0, speed(rng));
    const VectorXd q = VectorXd::Constant(1, position(rng));
    VectorXd lo, hi;
    jointVelocityBounds(limits, q, dt, lo, hi);
    ASSERT_LE(lo[0], hi[0]);
    EXPECT_LE(std::abs(lo[0]), limits.velocity[0] + 1e-12);
    EXPECT_LE(std::abs(hi[0]), limits.velocity[0] + 1e-12);
    const bool inside = std::abs(q[0]) <= 1.0;
    if (inside) {
      EXPECT_LE(q[0] + dt * hi[0], 1.0 + 1e-12);
      EXPECT_GE(q[0] + dt * lo[0], -1.0 - 1e-12);
      // The bound is the tighter of the two rules, exactly.
      EXPECT_DOUBLE_EQ(hi[0], std::min(limits.velocity[0], (1.0 - q[0]) / dt));
    } else {
      // Outside: every allowed rate turns it back.
      EXPECT_LT(q[0] > 0 ? hi[0] : -lo[0], 0.0);
    }
  }
  // No limits: no bounds.
  VectorXd lo, hi;
  jointVelocityBounds(oneJoint(-kInf, kInf, kInf), VectorXd::Zero(1), dt, lo, hi);
  EXPECT_EQ(lo[0], -kInf);
  EXPECT_EQ(hi[0], kInf);
}

// Acceleration level, by brute force: a joint pushed at its upper bound every tick
// (semi-implicit Euler, as MuJoCo integrates) reaches its limit without crossing it, never
// exceeds its velocity limit, and comes to rest there.
TEST(JointAccelerationBounds, AJointDrivenAtItsBoundStopsAtItsLimit) {
  const double dt = 0.002, brake = 40.0;
  for (double start_speed : {0.0, 2.0, 6.0, -3.0}) {
    const JointLimits limits = oneJoint(-0.5, 0.3, 6.0);
    VectorXd q = VectorXd::Constant(1, -0.2), w = VectorXd::Constant(1, start_speed), lo, hi;
    double fastest = 0.0;
    for (int tick = 0; tick < 2000; ++tick) {
      jointAccelerationBounds(limits, q, w, dt, brake, lo, hi);
      ASSERT_LE(lo[0], hi[0]);
      w[0] += dt * hi[0];
      q[0] += dt * w[0];
      ASSERT_LE(q[0], 0.3 + 1e-12) << "tick " << tick << " from " << start_speed << " rad/s";
      fastest = std::max(fastest, std::abs(w[0]));
    }
    EXPECT_LE(fastest, 6.0 + 1e-9);
    EXPECT_NEAR(q[0], 0.3, 1e-3);
    EXPECT_NEAR(w[0], 0.0, 0.1);
  }
}

// Braking from the velocity limit: the bound lets the joint come as close as a_brake allows,
// i.e. it starts braking at √(2 a_brake d) — the joint never needs more than a_brake to stop
// (checked: once it brakes, the lower bound it is held to is ≥ −a_brake up to the tick's error).
TEST(JointAccelerationBounds, TheBoundNeverDemandsMoreThanTheBrakeOnTheWayIn) {
  const double dt = 0.001, brake = 30.0;
  const JointLimits limits = oneJoint(-1.0, 1.0, 3.0);
  VectorXd q = VectorXd::Constant(1, -0.8), w = VectorXd::Constant(1, 0.0), lo, hi;
  double hardest_brake = 0.0;
  for (int tick = 0; tick < 3000; ++tick) {
    jointAccelerationBounds(limits, q, w, dt, brake, lo, hi);
    hardest_brake = std::max(hardest_brake, -hi[0]);
    w[0] += dt * hi[0];
    q[0] += dt * w[0];
  }
  EXPECT_NEAR(q[0], 1.0, 1e-3);
  // The discrete approach brakes a little harder than the continuous a_brake: within 10 %.
  EXPECT_LE(hardest_brake, 1.1 * brake);
}

TEST(JointLimits, FromTheModelWithAMargin) {
  ModelBuilder builder;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  builder.addLink({.name = "base", .mass = 1.0, .inertia = I});
  builder.addLink({.name = "a", .mass = 1.0, .inertia = I});
  builder.addLink({.name = "b", .mass = 1.0, .inertia = I});
  builder.addJoint({.name = "hinge", .parent = "base", .child = "a", .lower_limit = -1.0, .upper_limit = 2.0,
                    .velocity_limit = 5.0});
  builder.addJoint({.name = "turn", .type = JointSpecType::Continuous, .parent = "base", .child = "b"});
  const Model model = builder.build();
  const JointLimits l = JointLimits::of(model, 0.1);
  const int a = Model::jointOfBody(model.bodyIndex("a")), b = Model::jointOfBody(model.bodyIndex("b"));
  EXPECT_DOUBLE_EQ(l.lower[a], -0.9);
  EXPECT_DOUBLE_EQ(l.upper[a], 1.9);
  EXPECT_EQ(l.velocity[a], 5.0);
  EXPECT_EQ(l.lower[b], -kInf);
  EXPECT_EQ(l.upper[b], kInf);
  EXPECT_EQ(l.velocity[b], kInf);
  // A margin wider than half the range leaves the middle.
  const JointLimits wide = JointLimits::of(model, 5.0);
  EXPECT_DOUBLE_EQ(wide.lower[a], 0.5);
  EXPECT_DOUBLE_EQ(wide.upper[a], 0.5);
  EXPECT_THROW(JointLimits::of(model, -0.1), InvalidArgument);
}

}  // namespace
}  // namespace legik
