#include "legik/locomotion/quadruped_controller.hpp"

#include "legik/model/kinematics.hpp"

namespace legik {

QuadrupedController::QuadrupedController(const Model& model, const std::array<int, 4>& foot_frames,
                                         const BalanceConfig& config, const TaskGains& gains)
    : model_(model),
      feet_(foot_frames),
      gains_(gains),
      data_(model),
      cog_jacobian_(3, model.velocityCount()),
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
  for (Matrix3X& J : foot_jacobian_) J.resize(3, model.velocityCount());
}

void QuadrupedController::setConfiguration(const Configuration& q) {
  forwardKinematics(model_, data_, q);
  centerOfGravity(model_, data_);
  cogJacobian(model_, data_, cog_jacobian_);
  for (int leg = 0; leg < 4; ++leg) framePositionJacobian(model_, data_, feet_[leg], foot_jacobian_[leg]);
}

void QuadrupedController::buildTasks(const QuadrupedReferences& refs) {
  // Stance constraints: three rows per foot in contact, target 0 (SPEC §5).
  stance_rows_ = 0;
  for (int leg = 0; leg < 4; ++leg) {
    if (!refs.stance[leg] || leg == refs.swing_leg) continue;
    stance_.middleRows<3>(stance_rows_) = foot_jacobian_[leg];
    stance_rows_ += 3;
  }
  // Law (24) for each task with a reference: ẋ = ẋ_d + K_p (x_d − x), x measured.
  cogxy_ = cog_jacobian_.topRows<2>();
  cogxy_velocity_ = refs.cog.velocity + gains_.cog_xy * (refs.cog.position - data_.cog.head<2>());
  if (refs.swing_leg >= 0) {
    swing_ = foot_jacobian_[refs.swing_leg];
    swing_velocity_ = refs.swing.velocity +
                      gains_.swing * (refs.swing.position - data_.frame_position[feet_[refs.swing_leg]]);
  }
  // J_P = [J_rpy; J_cogz]: base angular velocity rows, then the COG height row.
  posture_.setZero();
  posture_.block<3, 3>(0, model_.baseAngularIndex()).setIdentity();
  posture_.row(3) = cog_jacobian_.row(2);
  const Eigen::Matrix3d& R = data_.body_rotation[0];
  posture_velocity_.head<3>() = gains_.orientation * rotationLog(refs.base_orientation * R.transpose());
  posture_velocity_[3] = gains_.cog_height * (refs.cog_height - data_.cog.z());
}

const BalanceResult& QuadrupedController::solve(const QuadrupedReferences& refs) {
  buildTasks(refs);
  const bool swinging = refs.swing_leg >= 0;
  const int swing_rows = swinging ? 3 : 0;  // no swing block in four-leg stance
  const BalanceTasks tasks{stance_.topRows(stance_rows_), cogxy_,          posture_,
                           cogxy_velocity_,               posture_velocity_, swing_.topRows(swing_rows),
                           swing_velocity_.head(swing_rows)};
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
