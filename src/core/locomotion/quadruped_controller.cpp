#include "legik/locomotion/quadruped_controller.hpp"

#include "legik/error.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"

namespace legik {

namespace {
// Law (24) is the acceleration law's K_p term alone: its gains are K_p with K_d = 0.
AccelerationGains velocityLevelGains(const TaskGains& g) {
  AccelerationGains out;
  out.cog_xy = {g.cog_xy, 0.0};
  out.swing = {g.swing, 0.0};
  out.cog_height = {g.cog_height, 0.0};
  out.orientation = {g.orientation, 0.0};
  out.stance_damping = 0.0;
  return out;
}
}  // namespace

QuadrupedController::QuadrupedController(const Model& model, const std::array<int, 4>& foot_frames,
                                         const BalanceConfig& config, const TaskGains& gains)
    : QuadrupedController(model, foot_frames, config, ControlLevel::Velocity, velocityLevelGains(gains)) {}

QuadrupedController::QuadrupedController(const Model& model, const std::array<int, 4>& foot_frames,
                                         const BalanceConfig& config, const AccelerationGains& gains)
    : QuadrupedController(model, foot_frames, config, ControlLevel::Acceleration, gains) {}

QuadrupedController::QuadrupedController(const Model& model, const std::array<int, 4>& foot_frames,
                                         const BalanceConfig& config, ControlLevel level,
                                         const AccelerationGains& gains)
    : model_(model),
      feet_(foot_frames),
      level_(level),
      gains_(gains),
      data_(model),
      cog_jacobian_(3, model.velocityCount()),
      v_(Eigen::VectorXd::Zero(model.velocityCount())),
      stance_target_(Eigen::VectorXd::Zero(12)),
      stance_(12, model.velocityCount()),
      swing_(3, model.velocityCount()),
      cogxy_(2, model.velocityCount()),
      posture_(4, model.velocityCount()),
      swing_velocity_(3),
      cogxy_velocity_(2),
      posture_velocity_(4),
      solver_(BalanceCapacity{model.velocityCount(), 12, 3, 2, 4}, config),
      result_(model.velocityCount()),
      distortion_solver_(model.velocityCount(), 12, 2) {
  for (const FeedbackGains* g : {&gains.cog_xy, &gains.swing, &gains.cog_height, &gains.orientation})
    if (!(g->kp >= 0.0) || !(g->kd >= 0.0) || !std::isfinite(g->kp) || !std::isfinite(g->kd))
      throw InvalidArgument("QuadrupedController: task gains must be finite and >= 0 (got kp " +
                            std::to_string(g->kp) + ", kd " + std::to_string(g->kd) + ")");
  if (!(gains.stance_damping >= 0.0) || !std::isfinite(gains.stance_damping))
    throw InvalidArgument("QuadrupedController: stance damping must be finite and >= 0, got " +
                          std::to_string(gains.stance_damping));
  for (Matrix3X& J : foot_jacobian_) J.resize(3, model.velocityCount());
  foot_velocity_.fill(Eigen::Vector3d::Zero());
  foot_drift_.fill(Eigen::Vector3d::Zero());
}

void QuadrupedController::setConfiguration(const Configuration& q) {
  forwardKinematics(model_, data_, q);
  centerOfGravity(model_, data_);
  cogJacobian(model_, data_, cog_jacobian_);
  for (int leg = 0; leg < 4; ++leg) framePositionJacobian(model_, data_, feet_[leg], foot_jacobian_[leg]);
  v_.setZero();
  foot_velocity_.fill(Eigen::Vector3d::Zero());
  foot_drift_.fill(Eigen::Vector3d::Zero());
  cog_velocity_.setZero();
  cog_drift_.setZero();
  base_angular_velocity_.setZero();
}

void QuadrupedController::setState(const Configuration& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (v.size() != model_.velocityCount())
    throw InvalidArgument("QuadrupedController::setState: v has size " + std::to_string(v.size()) + ", expected nv = " +
                          std::to_string(model_.velocityCount()));
  setConfiguration(q);
  v_ = v;
  // Measured task velocities ẋ = J v, and the drifts J̇v from one velocity pass (dynamics.hpp).
  bodyVelocities(model_, data_, v_);
  for (int leg = 0; leg < 4; ++leg) {
    foot_velocity_[leg].noalias() = foot_jacobian_[leg] * v_;
    foot_drift_[leg] = frameDrift(model_, data_, feet_[leg]);
  }
  cog_velocity_.noalias() = cog_jacobian_ * v_;
  cog_drift_ = cogDrift(model_, data_);
  base_angular_velocity_ = v_.segment<3>(model_.baseAngularIndex());
}

void QuadrupedController::buildTasks(const QuadrupedReferences& refs) {
  // Every target below is the right-hand side of J x = target: the feedback law's ẋ* (or ẍ*)
  // minus the task's drift J̇v (zero at the velocity level).
  // Stance constraints: three rows per foot in contact (SPEC §5); target 0 at the velocity
  // level, −D ẋ_foot − J̇v at the acceleration level (ẍ* = −D ẋ_foot: a damped ẍ = 0).
  stance_rows_ = 0;
  for (int leg = 0; leg < 4; ++leg) {
    if (!refs.stance[leg] || leg == refs.swing_leg) continue;
    stance_.middleRows<3>(stance_rows_) = foot_jacobian_[leg];
    stance_target_.segment<3>(stance_rows_) = -gains_.stance_damping * foot_velocity_[leg] - foot_drift_[leg];
    stance_rows_ += 3;
  }
  cogxy_ = cog_jacobian_.topRows<2>();
  const Eigen::Vector2d cog_error = refs.cog.position - data_.cog.head<2>();
  cogxy_velocity_ = taskFeedback<Eigen::Vector2d>(level_, gains_.cog_xy, cog_error, refs.cog.velocity,
                                                  cog_velocity_.head<2>(), refs.cog.acceleration) -
                    cog_drift_.head<2>();
  if (refs.swing_leg >= 0) {
    swing_ = foot_jacobian_[refs.swing_leg];
    const Eigen::Vector3d swing_error = refs.swing.position - data_.frame_position[feet_[refs.swing_leg]];
    swing_velocity_ = taskFeedback<Eigen::Vector3d>(level_, gains_.swing, swing_error, refs.swing.velocity,
                                                    foot_velocity_[refs.swing_leg], refs.swing.acceleration) -
                      foot_drift_[refs.swing_leg];
  }
  // J_P = [J_rpy; J_cogz]: base angular velocity rows (constant: no drift), then the COG
  // height row (drift: cogDrift's z). The attitude's desired angular velocity and
  // acceleration are 0 (the gait holds the base's orientation).
  posture_.setZero();
  posture_.block<3, 3>(0, model_.baseAngularIndex()).setIdentity();
  posture_.row(3) = cog_jacobian_.row(2);
  const Eigen::Matrix3d& R = data_.body_rotation[0];
  const Eigen::Vector3d attitude_error = rotationLog(refs.base_orientation * R.transpose());
  posture_velocity_.head<3>() = taskFeedback<Eigen::Vector3d>(level_, gains_.orientation, attitude_error,
                                                              Eigen::Vector3d::Zero(), base_angular_velocity_,
                                                              Eigen::Vector3d::Zero());
  posture_velocity_[3] = taskFeedback<double>(level_, gains_.cog_height, refs.cog_height - data_.cog.z(), 0.0,
                                              cog_velocity_.z(), 0.0) -
                         cog_drift_.z();
}

const BalanceResult& QuadrupedController::solve(const QuadrupedReferences& refs) {
  buildTasks(refs);
  const bool swinging = refs.swing_leg >= 0;
  const int swing_rows = swinging ? 3 : 0;  // no swing block in four-leg stance
  // The velocity level keeps the stance target implicit (0); the acceleration level passes it.
  const int stance_target_rows = level_ == ControlLevel::Acceleration ? stance_rows_ : 0;
  const BalanceTasks tasks{stance_.topRows(stance_rows_),      cogxy_,
                           posture_,                           cogxy_velocity_,
                           posture_velocity_,                  swing_.topRows(swing_rows),
                           swing_velocity_.head(swing_rows),   stance_target_.head(stance_target_rows)};
  solver_.solve(tasks, result_);
  distortion_computed_ = compute_distortion_ && swinging;
  if (distortion_computed_)
    // The λ this tick applied (adaptive method 3 chooses it per tick), and method 2's reading.
    distortion_solver_.compute(stance_.topRows(stance_rows_), swing_, cogxy_, result_.lambda, distortion_,
                               solver_.config().method2_swing == SwingInverse::JointColumns);
  else
    distortion_ = SwingDistortionResult{};
  return result_;
}

}  // namespace legik
