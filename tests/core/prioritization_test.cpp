// Tests of tasks, the task stack and the three resolvers (SPEC §4): theorem (15), behaviour at
// conflicting tasks, the feedback law (24), no allocation.
#include "legik/ik/prioritization.hpp"
#include "legik/ik/reference_method3.hpp"

#include <gtest/gtest.h>

#include "support/random_matrix.hpp"

#include <random>

#include "support/allocation_counter.hpp"

namespace legik {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

using testing::randomMatrix;

int uniform(std::mt19937& rng, int lo, int hi) {  // inclusive
  return std::uniform_int_distribution<int>(lo, hi)(rng);
}

// Fills task `id` with a random Jacobian and velocity.
void randomize(std::mt19937& rng, TaskStack& stack, int id) {
  Task& t = stack.task(id);
  t.jacobian() = randomMatrix(rng, t.rows(), stack.nv());
  t.velocity() = randomMatrix(rng, t.rows(), 1);
}

TEST(TaskStack, GathersEnabledTasksOfALevelInIdOrder) {
  TaskStack stack(6, 3, 4, 3);
  const int a = stack.addTask("a", 1, 2), b = stack.addTask("b", 0, 3), c = stack.addTask("c", 1, 1);
  std::mt19937 rng(1);
  for (int id : {a, b, c}) randomize(rng, stack, id);
  MatrixXd J(12, 6);
  VectorXd x(12);
  EXPECT_EQ(stack.gatherLevel(1, J, x), 3);
  EXPECT_EQ(J.topRows(2), stack.task(a).jacobian());
  EXPECT_EQ(J.row(2), stack.task(c).jacobian());
  EXPECT_EQ(x.segment(2, 1), stack.task(c).velocity());
  stack.setEnabled(a, false);
  EXPECT_EQ(stack.levelRows(1), 1);
  EXPECT_EQ(stack.totalRows(), 4);
  EXPECT_EQ(stack.findTask("c"), c);
  stack.removeTask(c);
  EXPECT_EQ(stack.findTask("c"), -1);
  EXPECT_EQ(stack.levelRows(1), 0);
  EXPECT_THROW(stack.task(c), std::invalid_argument);
  EXPECT_THROW(stack.addTask("d", 3, 1), std::invalid_argument);
  EXPECT_THROW(stack.addTask("d", 0, 4), std::invalid_argument);
}

TEST(TaskStack, FeedbackLawIsFeedForwardPlusGainTimesError) {
  TaskStack stack(6, 1, 1, 3);
  const int id = stack.addTask("swing", 0, 3);
  Task& t = stack.task(id);
  t.gains() << 1.0, 2.0, 3.0;
  const Eigen::Vector3d xd_dot(0.1, 0.2, 0.3), xd(1.0, 1.0, 1.0), x(0.5, 2.0, 1.0);
  t.setFeedbackVelocity(xd_dot, xd, x);
  EXPECT_TRUE(t.velocity().isApprox(Eigen::Vector3d(0.1 + 0.5, 0.2 - 2.0, 0.3)));
  t.setFeedbackVelocityFromError(xd_dot, Eigen::Vector3d(1.0, 0.0, -1.0));
  EXPECT_TRUE(t.velocity().isApprox(Eigen::Vector3d(1.1, 0.2, -2.7)));
}

TEST(PriorityResolver, RecursiveEqualsAugmentedOnFullRowRankStacksTheorem15) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 40; ++trial) {
    const int nv = uniform(rng, 8, 30);
    const int levels = uniform(rng, 2, 5);
    TaskStack stack(nv, levels, levels, nv);
    int free_rows = nv - 1;  // keep Ĵ_N strictly wide: full row rank with probability one
    for (int level = 0; level < levels; ++level) {
      const int rows = uniform(rng, 1, std::max(1, free_rows / (levels - level)));
      free_rows -= rows;
      randomize(rng, stack, stack.addTask("t", level, rows));
    }
    PriorityResolver resolver(stack);
    VectorXd augmented(nv), recursive(nv);
    EXPECT_EQ(resolver.solveAugmented(stack, augmented), SolveStatus::Ok);
    EXPECT_EQ(resolver.solveRecursive(stack, recursive), SolveStatus::Ok);
    EXPECT_LT((augmented - recursive).norm(), 1e-9 * std::max(1.0, augmented.norm()))
        << "trial " << trial << " nv " << nv << " levels " << levels;
  }
}

// Task 2's rows lie in the span of task 1's, with targets that contradict task 1's.
TaskStack conflictingStack(std::mt19937& rng, int nv) {
  TaskStack stack(nv, 2, 2, 6);
  const int t1 = stack.addTask("top", 0, 4), t2 = stack.addTask("low", 1, 2);
  randomize(rng, stack, t1);
  stack.task(t2).jacobian() = randomMatrix(rng, 2, 4) * stack.task(t1).jacobian();
  stack.task(t2).velocity() = randomMatrix(rng, 2, 1) * 5.0;
  return stack;
}

TEST(PriorityResolver, RecursiveDiffersFromAugmentedOnARankDeficientStackAndMeetsTheTopTask) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 10; ++trial) {
    TaskStack stack = conflictingStack(rng, 12);
    PriorityResolver resolver(stack);
    VectorXd augmented(12), recursive(12);
    EXPECT_EQ(resolver.solveAugmented(stack, augmented), SolveStatus::Singular);
    EXPECT_EQ(resolver.solveRecursive(stack, recursive), SolveStatus::Singular);
    EXPECT_TRUE(augmented.allFinite());
    EXPECT_TRUE(recursive.allFinite());
    const Task& top = stack.task(0);
    EXPECT_LT((top.jacobian() * recursive - top.velocity()).norm(), 1e-9);
    EXPECT_GT((top.jacobian() * augmented - top.velocity()).norm(), 1e-3);
    EXPECT_GT((augmented - recursive).norm(), 1e-3);
  }
}

TEST(PriorityResolver, SingularityRobustMeetsTheTopTaskExactlyInConflict) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 10; ++trial) {
    TaskStack stack = conflictingStack(rng, 12);
    // Also a conflict with partial overlap: a third, independent-ish level.
    PriorityResolver resolver(stack);
    VectorXd qdot(12);
    EXPECT_EQ(resolver.solveSingularityRobust(stack, qdot), SolveStatus::Ok);
    const Task& top = stack.task(0);
    EXPECT_LT((top.jacobian() * qdot - top.velocity()).norm(), 1e-9);
  }
  // Random stacks with overlapping (non-orthogonal) tasks: still exact at the top.
  for (int trial = 0; trial < 10; ++trial) {
    TaskStack stack(15, 3, 3, 6);
    for (int level = 0; level < 3; ++level) randomize(rng, stack, stack.addTask("t", level, 5));
    PriorityResolver resolver(stack);
    VectorXd qdot(15);
    resolver.solveSingularityRobust(stack, qdot);
    EXPECT_LT((stack.task(0).jacobian() * qdot - stack.task(0).velocity()).norm(), 1e-9);
  }
}

TEST(PriorityResolver, SingularityRobustEqualsItsLiteralFormulaAtEveryLevel) {
  // (16) extended to N levels: q̇ = Σ_i N̂_{i−1} J_i# ẋ_i, N̂_{i−1} = I − Ĵ_{i−1}# Ĵ_{i−1}; the
  // stack truncated after level L must give the literal sum of its first L terms, so every
  // lower level is checked, not only the top one.
  std::mt19937 rng(9);
  for (int trial = 0; trial < 10; ++trial) {
    TaskStack stack(15, 3, 3, 6);
    std::vector<int> ids;
    for (int level = 0; level < 3; ++level) {
      ids.push_back(stack.addTask("t", level, 4));
      randomize(rng, stack, ids.back());
    }
    Eigen::MatrixXd Jhat(0, 15);
    VectorXd literal = VectorXd::Zero(15);
    for (int level = 0; level < 3; ++level) {
      const Task& t = stack.task(ids[level]);
      const Eigen::MatrixXd N = Jhat.rows() ? reference::nullSpaceProjector(Jhat) : Eigen::MatrixXd::Identity(15, 15);
      literal += N * reference::pseudoInverse(t.jacobian()) * t.velocity();
      Eigen::MatrixXd next(Jhat.rows() + t.jacobian().rows(), 15);
      next << Jhat, t.jacobian();
      Jhat = next;
      for (int lower = level + 1; lower < 3; ++lower) stack.setEnabled(ids[lower], false);
      for (int higher = 0; higher <= level; ++higher) stack.setEnabled(ids[higher], true);
      PriorityResolver resolver(stack);
      VectorXd qdot(15);
      resolver.solveSingularityRobust(stack, qdot);
      EXPECT_LT((qdot - literal).norm(), 1e-9 * std::max(1.0, literal.norm())) << "levels 0.." << level;
    }
  }
}

TEST(PriorityResolver, LowerLevelsNeverChangeHigherLevelsResults) {
  std::mt19937 rng(5);
  TaskStack stack(20, 3, 3, 6);
  for (int level = 0; level < 3; ++level) randomize(rng, stack, stack.addTask("t", level, 6));
  PriorityResolver resolver(stack);
  for (Prioritization method : {Prioritization::Recursive, Prioritization::SingularityRobust}) {
    VectorXd before(20), after(20);
    resolver.solve(stack, method, before);
    stack.task(2).velocity() *= -3.0;
    resolver.solve(stack, method, after);
    const MatrixXd J01 = (MatrixXd(12, 20) << stack.task(0).jacobian(), stack.task(1).jacobian())
                             .finished();
    EXPECT_LT((J01 * (after - before)).norm(), 1e-9);
  }
}

TEST(PriorityResolver, DisabledTasksAndEmptyLevelsAreSkipped) {
  std::mt19937 rng(6);
  TaskStack full(10, 4, 3, 3), reduced(10, 4, 3, 3);
  const int a = full.addTask("a", 0, 3), b = full.addTask("b", 2, 3), c = full.addTask("c", 3, 2);
  for (int id : {a, b, c}) randomize(rng, full, id);
  full.setEnabled(b, false);
  const int ra = reduced.addTask("a", 0, 3), rc = reduced.addTask("c", 1, 2);
  reduced.task(ra).jacobian() = full.task(a).jacobian();
  reduced.task(ra).velocity() = full.task(a).velocity();
  reduced.task(rc).jacobian() = full.task(c).jacobian();
  reduced.task(rc).velocity() = full.task(c).velocity();
  PriorityResolver rf(full), rr(reduced);
  for (Prioritization m : {Prioritization::Augmented, Prioritization::Recursive,
                           Prioritization::SingularityRobust}) {
    VectorXd qf(10), qr(10);
    rf.solve(full, m, qf);
    rr.solve(reduced, m, qr);
    EXPECT_LT((qf - qr).norm(), 1e-12);
  }
}

TEST(PriorityResolver, DampingALevelBoundsTheSolutionNearItsSingularity) {
  std::mt19937 rng(7);
  TaskStack stack = conflictingStack(rng, 12);
  // Nearly (not exactly) in the span: the recursive level-2 inversion is badly conditioned.
  stack.task(1).jacobian() += 1e-5 * randomMatrix(rng, 2, 12);
  PriorityResolver resolver(stack);
  resolver.setTolerance(1e-9);
  VectorXd plain(12), damped(12);
  resolver.solveRecursive(stack, plain);
  resolver.setDamping(1, 0.05);
  EXPECT_EQ(resolver.solveRecursive(stack, damped), SolveStatus::Ok);
  EXPECT_GT(plain.norm(), 1e3);
  EXPECT_LT(damped.norm(), 1e2);
  const Task& top = stack.task(0);
  EXPECT_LT((top.jacobian() * damped - top.velocity()).norm(), 1e-9);
}

TEST(PriorityResolver, NoHeapAllocationWhileSolvingAndSwitchingTasks) {
  std::mt19937 rng(8);
  TaskStack stack(18, 4, 6, 12);
  const int stance = stack.addTask("stance", 0, 12);
  const int swing = stack.addTask("swing", 1, 3);
  const int cog = stack.addTask("cog_xy", 1, 2);
  const int posture = stack.addTask("posture", 2, 4);
  for (int id : {stance, swing, cog, posture}) randomize(rng, stack, id);
  PriorityResolver resolver(stack);
  resolver.setDamping(1, 0.05);
  VectorXd qdot(18);
  legik::testing::AllocationScope scope;
  for (int step = 0; step < 6; ++step) {
    const bool three_legs = step % 2 == 1;
    stack.setRows(stance, three_legs ? 9 : 12);
    stack.setEnabled(swing, three_legs);
    for (Prioritization m : {Prioritization::Augmented, Prioritization::Recursive,
                             Prioritization::SingularityRobust})
      resolver.solve(stack, m, qdot);
    stack.removeTask(posture);
    stack.addTask("posture", 2, 4);  // same slot, name within capacity
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(qdot.allFinite());
}

}  // namespace
}  // namespace legik
