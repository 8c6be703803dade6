#include "legik/ik/task_stack.hpp"

#include <string>

#include "legik/error.hpp"

namespace legik {

void feedbackVelocity(const Eigen::Ref<const Eigen::VectorXd>& xdot_desired,
                      const Eigen::Ref<const Eigen::VectorXd>& x_desired,
                      const Eigen::Ref<const Eigen::VectorXd>& x_measured,
                      const Eigen::Ref<const Eigen::VectorXd>& gains,
                      Eigen::Ref<Eigen::VectorXd> out) {
  // (24), coefficient-wise so that out may alias an input.
  out = xdot_desired.array() + gains.array() * (x_desired.array() - x_measured.array());
}

void Task::setFeedbackVelocity(const Eigen::Ref<const Eigen::VectorXd>& xdot_desired,
                               const Eigen::Ref<const Eigen::VectorXd>& x_desired,
                               const Eigen::Ref<const Eigen::VectorXd>& x_measured) {
  feedbackVelocity(xdot_desired, x_desired, x_measured, gains(), velocity());
}

void Task::setFeedbackVelocityFromError(const Eigen::Ref<const Eigen::VectorXd>& xdot_desired,
                                        const Eigen::Ref<const Eigen::VectorXd>& error) {
  velocity() = xdot_desired.array() + gains().array() * error.array();
}

TaskStack::TaskStack(int nv, int max_levels, int max_tasks, int max_task_rows)
    : nv_(nv), max_levels_(max_levels), max_task_rows_(max_task_rows) {
  if (nv <= 0 || max_levels <= 0 || max_tasks <= 0 || max_task_rows <= 0) {
    throw InvalidArgument("TaskStack: nv, max_levels, max_tasks, max_task_rows must be > 0, got " +
                          std::to_string(nv) + ", " + std::to_string(max_levels) + ", " +
                          std::to_string(max_tasks) + ", " + std::to_string(max_task_rows));
  }
  tasks_.resize(max_tasks);
  for (Task& t : tasks_) {
    t.name_.reserve(kNameCapacity);
    t.jacobian_.setZero(max_task_rows, nv);
    t.velocity_.setZero(max_task_rows);
    t.gains_.setZero(max_task_rows);
  }
}

int TaskStack::addTask(std::string_view name, int level, int rows) {
  if (level < 0 || level >= max_levels_) {
    throw InvalidArgument("TaskStack::addTask: task '" + std::string(name) + "': level " +
                          std::to_string(level) + " outside [0, " + std::to_string(max_levels_) +
                          ")");
  }
  if (rows < 0 || rows > max_task_rows_) {
    throw InvalidArgument("TaskStack::addTask: task '" + std::string(name) + "': " +
                          std::to_string(rows) + " rows outside [0, " +
                          std::to_string(max_task_rows_) + "]");
  }
  for (int id = 0; id < maxTasks(); ++id) {
    Task& t = tasks_[id];
    if (t.in_use_) continue;
    t.in_use_ = true;
    t.name_.assign(name);  // no allocation up to kNameCapacity characters
    t.level_ = level;
    t.rows_ = rows;
    t.enabled_ = true;
    t.jacobian_.setZero();
    t.velocity_.setZero();
    t.gains_.setZero();
    return id;
  }
  throw InvalidArgument("TaskStack::addTask: task '" + std::string(name) + "': all " +
                        std::to_string(maxTasks()) + " task slots are in use");
}

void TaskStack::checkId(int id) const {
  if (id < 0 || id >= maxTasks() || !tasks_[id].in_use_) {
    throw InvalidArgument("TaskStack: no task with id " + std::to_string(id));
  }
}

void TaskStack::removeTask(int id) {
  checkId(id);
  tasks_[id].in_use_ = false;
  tasks_[id].name_.clear();
}

void TaskStack::setEnabled(int id, bool enabled) {
  checkId(id);
  tasks_[id].enabled_ = enabled;
}

void TaskStack::setRows(int id, int rows) {
  checkId(id);
  if (rows < 0 || rows > max_task_rows_) {
    throw InvalidArgument("TaskStack::setRows: task '" + tasks_[id].name_ + "': " +
                          std::to_string(rows) + " rows outside [0, " +
                          std::to_string(max_task_rows_) + "]");
  }
  tasks_[id].rows_ = rows;
}

Task& TaskStack::task(int id) {
  checkId(id);
  return tasks_[id];
}

const Task& TaskStack::task(int id) const {
  checkId(id);
  return tasks_[id];
}

int TaskStack::findTask(std::string_view name) const {
  for (int id = 0; id < maxTasks(); ++id)
    if (tasks_[id].in_use_ && tasks_[id].name_ == name) return id;
  return -1;
}

int TaskStack::levelRows(int level) const {
  int rows = 0;
  for (const Task& t : tasks_)
    if (t.in_use_ && t.enabled_ && t.level_ == level) rows += t.rows_;
  return rows;
}

int TaskStack::totalRows() const {
  int rows = 0;
  for (const Task& t : tasks_)
    if (t.in_use_ && t.enabled_) rows += t.rows_;
  return rows;
}

int TaskStack::gatherLevel(int level, Eigen::Ref<Eigen::MatrixXd> J,
                           Eigen::Ref<Eigen::VectorXd> xdot) const {
  int row = 0;
  for (const Task& t : tasks_) {
    if (!t.in_use_ || !t.enabled_ || t.level_ != level) continue;
    J.middleRows(row, t.rows_) = t.jacobian();
    xdot.segment(row, t.rows_) = t.velocity();
    row += t.rows_;
  }
  return row;
}

}  // namespace legik
