#include "legik/ik/prioritization.hpp"

#include <string>

#include "legik/error.hpp"

namespace legik {

PriorityResolver::PriorityResolver(const TaskStack& stack)
    : nv_(stack.nv()), damping_(stack.maxLevels(), 0.0) {
  const int rows = stack.maxTotalRows();
  Jhat_.setZero(rows, nv_);
  xhat_.setZero(rows);
  Jbar_.setZero(rows, nv_);
  residual_.setZero(rows);
  step_.setZero(nv_);
  above_.reserve(rows, nv_);
  level_.reserve(rows, nv_);
}

void PriorityResolver::setDamping(int level, double lambda) {
  if (level < 0 || level >= static_cast<int>(damping_.size()) || !(lambda >= 0.0)) {
    throw InvalidArgument("PriorityResolver::setDamping: level " + std::to_string(level) +
                          ", lambda " + std::to_string(lambda) + ": need a valid level, lambda >= 0");
  }
  damping_[level] = lambda;
}

void PriorityResolver::setTolerance(double tolerance) {
  above_.setTolerance(tolerance);
  level_.setTolerance(tolerance);
}

SolveStatus PriorityResolver::solve(const TaskStack& stack, Prioritization method,
                                    Eigen::Ref<Eigen::VectorXd> qdot) {
  switch (method) {
    case Prioritization::Augmented: return solveAugmented(stack, qdot);
    case Prioritization::Recursive: return solveRecursive(stack, qdot);
    case Prioritization::SingularityRobust: return solveSingularityRobust(stack, qdot);
  }
  return SolveStatus::Singular;  // unreachable
}

int PriorityResolver::appendLevel(const TaskStack& stack, int level) {
  if (stack.nv() != nv_ || stack.maxTotalRows() > Jhat_.rows() ||
      stack.maxLevels() > static_cast<int>(damping_.size())) {
    throw InvalidArgument("PriorityResolver: stack capacity (nv " + std::to_string(stack.nv()) +
                          ") differs from the one the resolver was built for (nv " +
                          std::to_string(nv_) + ")");
  }
  const int free_rows = static_cast<int>(Jhat_.rows()) - stacked_rows_;
  const int k = stack.gatherLevel(level, Jhat_.bottomRows(free_rows), xhat_.tail(free_rows));
  stacked_rows_ += k;
  return k;
}

// Equation (12): q̇ = Ĵ_N# x̂̇_N — one inversion of the whole stack.
SolveStatus PriorityResolver::solveAugmented(const TaskStack& stack,
                                             Eigen::Ref<Eigen::VectorXd> qdot) {
  stacked_rows_ = 0;
  double lambda = 0.0;
  for (int level = 0; level < stack.maxLevels(); ++level)
    if (appendLevel(stack, level) > 0) lambda = damping_[level];
  const SolveStatus status = above_.compute(Jhat_.topRows(stacked_rows_), lambda);
  above_.solve(xhat_.head(stacked_rows_), qdot);
  return status;
}

// Equation (14): q̇_i = q̇_{i−1} + (J_i N̂_{i−1})# (ẋ_i − J_i q̇_{i−1}).
// (J_i N̂_{i−1})# maps into range(N̂_{i−1} J_iᵀ) ⊂ null(Ĵ_{i−1}): no extra projection needed.
SolveStatus PriorityResolver::solveRecursive(const TaskStack& stack,
                                             Eigen::Ref<Eigen::VectorXd> qdot) {
  SolveStatus status = SolveStatus::Ok;
  qdot.setZero();
  stacked_rows_ = 0;
  for (int level = 0; level < stack.maxLevels(); ++level) {
    const int start = stacked_rows_;
    const int k = appendLevel(stack, level);
    if (k == 0) continue;
    const auto J = Jhat_.middleRows(start, k);
    auto residual = residual_.head(k);
    residual.noalias() = xhat_.segment(start, k) - J * qdot;  // ẋ_i − J_i q̇_{i−1}
    if (start == 0) {
      level_.setMatrix(J);  // N̂_0 = I
    } else {
      status = worst(status, above_.compute(Jhat_.topRows(start)));  // N̂_{i−1}
      auto Jbar = Jbar_.topRows(k);
      above_.projectNullSpaceRight(J, Jbar);  // J_i N̂_{i−1}
      level_.setMatrix(Jbar);
    }
    level_.analyze();
    status = worst(status, level_.factorize(damping_[level]));
    level_.solve(residual, step_);
    qdot += step_;
  }
  return status;
}

// Equation (16), N levels: q̇_i = q̇_{i−1} + N̂_{i−1} J_i# ẋ_i.
SolveStatus PriorityResolver::solveSingularityRobust(const TaskStack& stack,
                                                     Eigen::Ref<Eigen::VectorXd> qdot) {
  SolveStatus status = SolveStatus::Ok;
  qdot.setZero();
  stacked_rows_ = 0;
  for (int level = 0; level < stack.maxLevels(); ++level) {
    const int start = stacked_rows_;
    const int k = appendLevel(stack, level);
    if (k == 0) continue;
    status = worst(status, level_.compute(Jhat_.middleRows(start, k), damping_[level]));
    level_.solve(xhat_.segment(start, k), step_);  // J_i# ẋ_i
    if (start > 0) {
      status = worst(status, above_.compute(Jhat_.topRows(start)));
      above_.projectNullSpace(step_, step_);  // N̂_{i−1} J_i# ẋ_i
    }
    qdot += step_;
  }
  return status;
}

}  // namespace legik
