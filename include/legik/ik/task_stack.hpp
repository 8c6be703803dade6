// Tasks and a stack of priority levels (SPEC §4, §5). A task is a name, k Jacobian rows
// (k × nv) and a desired velocity (k); a level holds any number of tasks, stacked in the order
// they were added; level 0 has the highest priority. Solve a stack with PriorityResolver
// (prioritization.hpp).
//
// Allocation: the constructor reserves every task slot (Jacobian, velocity and gain storage,
// and the name's characters); afterwards addTask (names up to kNameCapacity characters),
// removeTask, setEnabled, setRows and gatherLevel allocate nothing — contacts change every step.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

namespace legik {

// Feedback law (24): ẋ = ẋ_d + K_p (x_d − x), K_p diagonal (one gain per row).
// All vectors the same size; out may alias any input.
void feedbackVelocity(const Eigen::Ref<const Eigen::VectorXd>& xdot_desired,
                      const Eigen::Ref<const Eigen::VectorXd>& x_desired,
                      const Eigen::Ref<const Eigen::VectorXd>& x_measured,
                      const Eigen::Ref<const Eigen::VectorXd>& gains,
                      Eigen::Ref<Eigen::VectorXd> out);

class Task {
 public:
  const std::string& name() const { return name_; }
  int level() const { return level_; }
  int rows() const { return rows_; }
  int maxRows() const { return static_cast<int>(jacobian_.rows()); }
  bool enabled() const { return enabled_; }

  // J (rows × nv) and the desired velocity ẋ (rows): write them every tick.
  Eigen::Block<Eigen::MatrixXd> jacobian() { return jacobian_.topRows(rows_); }
  Eigen::Block<const Eigen::MatrixXd> jacobian() const { return jacobian_.topRows(rows_); }
  Eigen::VectorBlock<Eigen::VectorXd> velocity() { return velocity_.head(rows_); }
  Eigen::VectorBlock<const Eigen::VectorXd> velocity() const { return velocity_.head(rows_); }
  // K_p of law (24), one gain per row (default 0: pure feed-forward).
  Eigen::VectorBlock<Eigen::VectorXd> gains() { return gains_.head(rows_); }
  Eigen::VectorBlock<const Eigen::VectorXd> gains() const { return gains_.head(rows_); }

  // velocity() = ẋ_d + K_p (x_d − x), law (24) with this task's gains.
  void setFeedbackVelocity(const Eigen::Ref<const Eigen::VectorXd>& xdot_desired,
                           const Eigen::Ref<const Eigen::VectorXd>& x_desired,
                           const Eigen::Ref<const Eigen::VectorXd>& x_measured);
  // velocity() = ẋ_d + K_p e, for errors that are not a difference (orientation: e = log(R_d R_bᵀ)).
  void setFeedbackVelocityFromError(const Eigen::Ref<const Eigen::VectorXd>& xdot_desired,
                                    const Eigen::Ref<const Eigen::VectorXd>& error);

 private:
  friend class TaskStack;
  std::string name_;
  int level_ = 0;
  int rows_ = 0;
  bool enabled_ = true;
  bool in_use_ = false;
  Eigen::MatrixXd jacobian_;  // max_rows × nv
  Eigen::VectorXd velocity_;  // max_rows
  Eigen::VectorXd gains_;     // max_rows
};

class TaskStack {
 public:
  static constexpr int kNameCapacity = 47;

  // nv columns; at most max_levels levels, max_tasks tasks of at most max_task_rows rows each.
  TaskStack(int nv, int max_levels, int max_tasks, int max_task_rows);

  // Adds a task with `rows` rows (≤ max_task_rows) at `level`; returns its id (stable until
  // removed). Jacobian, velocity and gains start at zero; the task starts enabled.
  // Throws InvalidArgument when full, on a bad level or row count.
  int addTask(std::string_view name, int level, int rows);
  void removeTask(int id);
  // A disabled task stays in the stack but is skipped by gatherLevel and the resolvers.
  void setEnabled(int id, bool enabled);
  // Changes a task's row count (≤ its max rows), e.g. a contact block of 3 × contacts rows.
  void setRows(int id, int rows);

  Task& task(int id);
  const Task& task(int id) const;
  // The id of the task with this name, or -1.
  int findTask(std::string_view name) const;

  int nv() const { return nv_; }
  int maxLevels() const { return max_levels_; }
  int maxTasks() const { return static_cast<int>(tasks_.size()); }
  int maxTaskRows() const { return max_task_rows_; }
  // Rows of all tasks together at capacity: bound for a level or for the whole stack.
  int maxTotalRows() const { return maxTasks() * max_task_rows_; }
  // Rows of the enabled tasks of one level / of all levels.
  int levelRows(int level) const;
  int totalRows() const;

  // Copies the enabled tasks of `level`, in id order, into the first rows of J (≥ rows × nv)
  // and xdot; returns the number of rows written.
  int gatherLevel(int level, Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> xdot) const;

 private:
  void checkId(int id) const;
  int nv_, max_levels_, max_task_rows_;
  std::vector<Task> tasks_;  // the slots
};

}  // namespace legik
