// Resolvers of an N-level task stack (SPEC §4), each level inverted plainly or with damping:
//
//   Augmented (12):          q̇ = Ĵ_N# x̂̇_N,        Ĵ_i = [J_1; …; J_i], x̂̇_i = [ẋ_1; …; ẋ_i]
//   Recursive (14):          q̇_1 = J_1# ẋ_1,
//                            q̇_i = q̇_{i−1} + (J_i N̂_{i−1})# (ẋ_i − J_i q̇_{i−1})
//   SingularityRobust (16):  q̇_i = q̇_{i−1} + N̂_{i−1} J_i# ẋ_i      (Chiaverini, N levels)
// with N̂_i = I − Ĵ_i# Ĵ_i, always undamped (so that no level disturbs the levels above).
// Theorem (15): when Ĵ_N has full row rank, Recursive == Augmented. When tasks conflict, the
// recursive and singularity-robust forms still meet the top task exactly; the augmented one
// (least squares over the whole stack) does not.
//
// Damping: setDamping(level, λ) makes that level's inversion J^{#λ} — of (J_i N̂_{i−1}) in the
// recursive form, of J_i in the singularity-robust form; the augmented form inverts Ĵ_N once,
// with the damping of the last (lowest-priority) non-empty level.
// Empty levels (no enabled task) are skipped. Allocation: none after construction.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <vector>

#include "legik/ik/pseudo_inverse.hpp"
#include "legik/ik/task_stack.hpp"

namespace legik {

enum class Prioritization { Augmented, Recursive, SingularityRobust };

class PriorityResolver {
 public:
  // Capacity from the stack: nv, levels, total rows.
  explicit PriorityResolver(const TaskStack& stack);

  void setDamping(int level, double lambda);
  double damping(int level) const { return damping_.at(level); }
  // Rank tolerance of every inversion (see PseudoInverse::setTolerance).
  void setTolerance(double tolerance);

  // q̇ (nv) for the stack; Singular when an undamped inversion met a rank-deficient matrix
  // (the answer is then the truncated-SVD one: finite).
  SolveStatus solve(const TaskStack& stack, Prioritization method, Eigen::Ref<Eigen::VectorXd> qdot);
  SolveStatus solveAugmented(const TaskStack& stack, Eigen::Ref<Eigen::VectorXd> qdot);
  SolveStatus solveRecursive(const TaskStack& stack, Eigen::Ref<Eigen::VectorXd> qdot);
  SolveStatus solveSingularityRobust(const TaskStack& stack, Eigen::Ref<Eigen::VectorXd> qdot);

 private:
  // Appends level `level` to Ĵ / x̂̇; returns its row count.
  int appendLevel(const TaskStack& stack, int level);

  int nv_;
  std::vector<double> damping_;
  int stacked_rows_ = 0;       // rows of Ĵ currently gathered
  Eigen::MatrixXd Jhat_;       // max_total_rows × nv: Ĵ
  Eigen::VectorXd xhat_;       // max_total_rows: x̂̇
  Eigen::MatrixXd Jbar_;       // max_total_rows × nv: J_i N̂_{i−1}
  Eigen::VectorXd residual_;   // max_total_rows
  Eigen::VectorXd step_;       // nv
  PseudoInverse above_;        // Ĵ_{i−1}: provides N̂_{i−1}
  PseudoInverse level_;        // the level's own inversion
};

}  // namespace legik
