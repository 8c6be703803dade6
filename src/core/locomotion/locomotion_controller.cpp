#include "legik/locomotion/locomotion_controller.hpp"

#include <cmath>
#include <string>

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

int legCountOf(std::span<const int> foot_frames) {
  const int n = static_cast<int>(foot_frames.size());
  if (n < 1 || n > kMaxLegs)
    throw InvalidArgument("LocomotionController: a robot has 1 to " + std::to_string(kMaxLegs) + " feet, got " +
                          std::to_string(n));
  return n;
}

// [n]× for the ground normal n = world z: [z]× ω = z × ω = (−ω_y, ω_x, 0).
void addRollingRows(double r, const Matrix3X& angular, Matrix3X& J) {
  J.row(0) -= r * angular.row(1);
  J.row(1) += r * angular.row(0);
}
Eigen::Vector3d rolling(double r, const Eigen::Vector3d& omega) { return {-r * omega.y(), r * omega.x(), 0.0}; }

// One contact per foot (none given: point feet).
std::array<GroundContact, kMaxLegs> contactsOf(std::span<const GroundContact> contacts, int legs) {
  std::array<GroundContact, kMaxLegs> out{};
  if (contacts.empty()) return out;
  if (static_cast<int>(contacts.size()) != legs)
    throw InvalidArgument("LocomotionController: " + std::to_string(contacts.size()) + " foot contacts for " +
                          std::to_string(legs) + " feet");
  for (int leg = 0; leg < legs; ++leg) {
    for (const Eigen::Vector3d& p : contacts[leg].sole)
      if (!p.allFinite()) throw InvalidArgument("LocomotionController: foot " + std::to_string(leg) + "'s sole point is not finite");
    out[leg] = contacts[leg];
  }
  return out;
}
int stanceRowsOf(const std::array<GroundContact, kMaxLegs>& c, int legs) {
  int rows = 0;
  for (int leg = 0; leg < legs; ++leg) rows += c[leg].stanceRows();
  return rows;
}
int contactPointsOf(const std::array<GroundContact, kMaxLegs>& c, int legs) {
  int points = 0;
  for (int leg = 0; leg < legs; ++leg) points += c[leg].contactPoints();
  return points;
}
Eigen::Matrix3d skew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0.0, -r.z(), r.y(), r.z(), 0.0, -r.x(), -r.y(), r.x(), 0.0;
  return S;
}
}  // namespace

LocomotionController::LocomotionController(const Model& model, std::span<const int> foot_frames,
                                           const BalanceConfig& config, const TaskGains& gains)
    : LocomotionController(model, foot_frames, {}, config, ControlLevel::Velocity, velocityLevelGains(gains)) {}

LocomotionController::LocomotionController(const Model& model, std::span<const int> foot_frames,
                                           const BalanceConfig& config, const AccelerationGains& gains)
    : LocomotionController(model, foot_frames, {}, config, ControlLevel::Acceleration, gains) {}

LocomotionController::LocomotionController(const Model& model, std::span<const int> foot_frames,
                                           std::span<const GroundContact> contacts, const BalanceConfig& config,
                                           const TaskGains& gains)
    : LocomotionController(model, foot_frames, contacts, config, ControlLevel::Velocity, velocityLevelGains(gains)) {}

LocomotionController::LocomotionController(const Model& model, std::span<const int> foot_frames,
                                           std::span<const GroundContact> contacts, const BalanceConfig& config,
                                           const AccelerationGains& gains)
    : LocomotionController(model, foot_frames, contacts, config, ControlLevel::Acceleration, gains) {}

LocomotionController::LocomotionController(const Model& model, std::span<const int> foot_frames,
                                           std::span<const GroundContact> contacts, const BalanceConfig& config,
                                           ControlLevel level, const AccelerationGains& gains)
    : model_(model),
      legs_(legCountOf(foot_frames)),
      level_(level),
      gains_(gains),
      data_(model),
      contacts_(contactsOf(contacts, legs_)),
      stance_capacity_(stanceRowsOf(contacts_, legs_)),
      point_capacity_(contactPointsOf(contacts_, legs_)),
      foot_jacobian_(legs_, Matrix3X(3, model.velocityCount())),
      contact_jacobian_(legs_, Matrix3X(3, model.velocityCount())),
      foot_angular_jacobian_(legs_, Matrix3X(3, model.velocityCount())),
      contact_points_(3 * point_capacity_, model.velocityCount()),
      angular_jacobian_(3, model.velocityCount()),
      cog_jacobian_(3, model.velocityCount()),
      v_(Eigen::VectorXd::Zero(model.velocityCount())),
      stance_target_(Eigen::VectorXd::Zero(stance_capacity_)),
      stance_(stance_capacity_, model.velocityCount()),
      swing_(stance_capacity_, model.velocityCount()),
      cogxy_(2, model.velocityCount()),
      posture_(4, model.velocityCount()),
      swing_velocity_(Eigen::VectorXd::Zero(stance_capacity_)),
      cogxy_velocity_(2),
      posture_velocity_(4),
      joint_lower_(Eigen::VectorXd::Zero(model.jointCount())),
      joint_upper_(Eigen::VectorXd::Zero(model.jointCount())),
      solver_(BalanceCapacity{model.velocityCount(), stance_capacity_, stance_capacity_, 2, 4}, config),
      result_(model.velocityCount()),
      distortion_solver_(model.velocityCount(), stance_capacity_, 2, stance_capacity_) {
  for (int leg = 0; leg < legs_; ++leg) {
    if (foot_frames[leg] < 0 || foot_frames[leg] >= model.frameCount())
      throw InvalidArgument("LocomotionController: foot " + std::to_string(leg) + "'s frame " +
                            std::to_string(foot_frames[leg]) + " is not one of the model's " +
                            std::to_string(model.frameCount()) + " frames");
    feet_[leg] = foot_frames[leg];
  }
  for (const FeedbackGains* g : {&gains.cog_xy, &gains.swing, &gains.cog_height, &gains.orientation})
    if (!(g->kp >= 0.0) || !(g->kd >= 0.0) || !std::isfinite(g->kp) || !std::isfinite(g->kd))
      throw InvalidArgument("LocomotionController: task gains must be finite and >= 0 (got kp " +
                            std::to_string(g->kp) + ", kd " + std::to_string(g->kd) + ")");
  if (!(gains.stance_damping >= 0.0) || !std::isfinite(gains.stance_damping))
    throw InvalidArgument("LocomotionController: stance damping must be finite and >= 0, got " +
                          std::to_string(gains.stance_damping));
  for (auto* a : {&foot_velocity_, &foot_drift_, &contact_velocity_, &contact_drift_}) a->fill(Eigen::Vector3d::Zero());
}

void LocomotionController::setContactRadius(double radius) {
  if (!std::isfinite(radius) || radius < 0.0)
    throw InvalidArgument("LocomotionController: contact radius must be finite and >= 0, got " + std::to_string(radius));
  contact_radius_ = radius;
}

void LocomotionController::setJointBounds(const Eigen::Ref<const Eigen::VectorXd>& lower,
                                          const Eigen::Ref<const Eigen::VectorXd>& upper) {
  const int n = model_.jointCount();
  if (lower.size() != n || upper.size() != n)
    throw InvalidArgument("LocomotionController::setJointBounds: bounds of sizes " + std::to_string(lower.size()) +
                          " and " + std::to_string(upper.size()) + ", expected n = " + std::to_string(n));
  joint_lower_ = lower;
  joint_upper_ = upper;
  bounded_ = true;
}

void LocomotionController::footAngularJacobian(int leg, Matrix3X& J) const {
  J.setZero();
  J.middleCols<3>(model_.baseAngularIndex()).setIdentity();
  for (int b = model_.frame(feet_[leg]).body; b > 0; b = model_.body(b).parent)
    if (model_.body(b).joint_type == JointType::Revolute) J.col(Model::jointOfBody(b)) = data_.joint_axis[b];
}

void LocomotionController::setConfiguration(const Configuration& q) {
  forwardKinematics(model_, data_, q);
  centerOfGravity(model_, data_);
  cogJacobian(model_, data_, cog_jacobian_);
  for (int leg = 0; leg < legs_; ++leg) {
    framePositionJacobian(model_, data_, feet_[leg], foot_jacobian_[leg]);
    contact_jacobian_[leg] = foot_jacobian_[leg];
    if (contacts_[leg].flat()) {
      // A flat foot: its link's angular rows too (the 6-D contact and swing). Its contact point
      // rows are the sole's (buildTasks); no rolling.
      footAngularJacobian(leg, foot_angular_jacobian_[leg]);
    } else if (contact_radius_ > 0.0) {
      // The angular rows of the foot's link: z_j of every revolute joint from the base to it,
      // I₃ for the base's ω (legik's Jacobian convention, SPEC §2).
      footAngularJacobian(leg, angular_jacobian_);
      addRollingRows(contact_radius_, angular_jacobian_, contact_jacobian_[leg]);
    }
  }
  v_.setZero();
  for (auto* a : {&foot_velocity_, &foot_drift_, &contact_velocity_, &contact_drift_, &foot_angular_velocity_,
                  &foot_angular_drift_})
    a->fill(Eigen::Vector3d::Zero());
  cog_velocity_.setZero();
  cog_drift_.setZero();
  base_angular_velocity_.setZero();
}

void LocomotionController::setState(const Configuration& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  if (v.size() != model_.velocityCount())
    throw InvalidArgument("LocomotionController::setState: v has size " + std::to_string(v.size()) +
                          ", expected nv = " + std::to_string(model_.velocityCount()));
  setConfiguration(q);
  v_ = v;
  // Measured task velocities ẋ = J v, and the drifts J̇v from one velocity pass (dynamics.hpp).
  bodyVelocities(model_, data_, v_);
  for (int leg = 0; leg < legs_; ++leg) {
    foot_velocity_[leg].noalias() = foot_jacobian_[leg] * v_;
    foot_drift_[leg] = frameDrift(model_, data_, feet_[leg]);
    contact_velocity_[leg].noalias() = contact_jacobian_[leg] * v_;
    contact_drift_[leg] = foot_drift_[leg];
    if (contacts_[leg].flat()) {
      foot_angular_velocity_[leg].noalias() = foot_angular_jacobian_[leg] * v_;
      foot_angular_drift_[leg] = data_.body_angular_drift[model_.frame(feet_[leg]).body];
    } else if (contact_radius_ > 0.0) {
      contact_drift_[leg] += rolling(contact_radius_, data_.body_angular_drift[model_.frame(feet_[leg]).body]);
    }
  }
  cog_velocity_.noalias() = cog_jacobian_ * v_;
  cog_drift_ = cogDrift(model_, data_);
  base_angular_velocity_ = v_.segment<3>(model_.baseAngularIndex());
}

void LocomotionController::buildTasks(const LocomotionReferences& refs) {
  // Every target below is the right-hand side of J x = target: the feedback law's ẋ* (or ẍ*)
  // minus the task's drift J̇v (zero at the velocity level).
  // Stance constraints: three rows per foot in contact (SPEC §5), its contact point's; target 0
  // at the velocity level, −D ẋ_c − J̇v at the acceleration level (ẍ* = −D ẋ_c: a damped ẍ = 0).
  stance_rows_ = 0;
  swing_rows_ = 0;
  contact_point_count_ = 0;
  for (int leg = 0; leg < legs_; ++leg) {
    if (refs.stance.contains(leg) && !refs.swing.contains(leg)) {
      stance_.middleRows<3>(stance_rows_) = contact_jacobian_[leg];
      stance_target_.segment<3>(stance_rows_) = -gains_.stance_damping * contact_velocity_[leg] - contact_drift_[leg];
      stance_rows_ += 3;
      if (!contacts_[leg].flat()) {
        contact_points_.middleRows<3>(3 * contact_point_count_) = contact_jacobian_[leg];
        contact_point_leg_[contact_point_count_++] = leg;
        continue;
      }
      // A flat foot held whole: its orientation too (ω_foot = J_ω v, its drift J̇_ω v), and its
      // sole's points, v_k = v_p + ω × (R r_k): J_k = J_p − [R r_k]× J_ω.
      stance_.middleRows<3>(stance_rows_) = foot_angular_jacobian_[leg];
      stance_target_.segment<3>(stance_rows_) =
          -gains_.stance_damping * foot_angular_velocity_[leg] - foot_angular_drift_[leg];
      stance_rows_ += 3;
      const Eigen::Matrix3d& R = data_.frame_rotation[feet_[leg]];
      for (const Eigen::Vector3d& r : contacts_[leg].sole) {
        auto rows = contact_points_.middleRows<3>(3 * contact_point_count_);
        rows = foot_jacobian_[leg];
        rows.noalias() -= skew(R * r) * foot_angular_jacobian_[leg];
        contact_point_leg_[contact_point_count_++] = leg;
      }
    } else if (refs.swing.contains(leg)) {
      const SplinePoint3d& ref = refs.swing_targets[leg];
      swing_.middleRows<3>(swing_rows_) = foot_jacobian_[leg];
      const Eigen::Vector3d error = ref.position - data_.frame_position[feet_[leg]];
      swing_velocity_.segment<3>(swing_rows_) =
          taskFeedback<Eigen::Vector3d>(level_, gains_.swing, error, ref.velocity, foot_velocity_[leg], ref.acceleration) -
          foot_drift_[leg];
      swing_rows_ += 3;
      if (contacts_[leg].flat()) {
        // Its orientation, at rest at the reference (the sole lands as the orientation says).
        swing_.middleRows<3>(swing_rows_) = foot_angular_jacobian_[leg];
        const Eigen::Vector3d attitude = rotationLog(refs.swing_orientations[leg] * data_.frame_rotation[feet_[leg]].transpose());
        swing_velocity_.segment<3>(swing_rows_) =
            taskFeedback<Eigen::Vector3d>(level_, gains_.swing, attitude, Eigen::Vector3d::Zero(), foot_angular_velocity_[leg],
                                          Eigen::Vector3d::Zero()) -
            foot_angular_drift_[leg];
        swing_rows_ += 3;
      }
    }
  }
  cogxy_ = cog_jacobian_.topRows<2>();
  const Eigen::Vector2d cog_error = refs.cog.position - data_.cog.head<2>();
  cogxy_velocity_ = taskFeedback<Eigen::Vector2d>(level_, gains_.cog_xy, cog_error, refs.cog.velocity,
                                                  cog_velocity_.head<2>(), refs.cog.acceleration) -
                    cog_drift_.head<2>();
  // J_P = [J_rpy; J_cogz]: base angular velocity rows (constant: no drift), then the COG
  // height row (drift: cogDrift's z). The attitude's desired angular velocity and acceleration
  // are the heading's (its turn rate; 0 on a straight walk).
  posture_.setZero();
  posture_.block<3, 3>(0, model_.baseAngularIndex()).setIdentity();
  posture_.row(3) = cog_jacobian_.row(2);
  const Eigen::Matrix3d& R = data_.body_rotation[0];
  const Eigen::Vector3d attitude_error = rotationLog(refs.base_orientation * R.transpose());
  posture_velocity_.head<3>() = taskFeedback<Eigen::Vector3d>(level_, gains_.orientation, attitude_error,
                                                              refs.base_angular_velocity, base_angular_velocity_,
                                                              refs.base_angular_acceleration);
  posture_velocity_[3] = taskFeedback<double>(level_, gains_.cog_height, refs.cog_height - data_.cog.z(), 0.0,
                                              cog_velocity_.z(), 0.0) -
                         cog_drift_.z();
}

const BalanceResult& LocomotionController::solve(const LocomotionReferences& refs) {
  buildTasks(refs);
  // The velocity level keeps the stance target implicit (0); the acceleration level passes it.
  const int stance_target_rows = level_ == ControlLevel::Acceleration ? stance_rows_ : 0;
  const int bound_rows = bounded_ ? model_.jointCount() : 0;
  const BalanceTasks tasks{stance_.topRows(stance_rows_),      cogxy_,
                           posture_,                           cogxy_velocity_,
                           posture_velocity_,                  swing_.topRows(swing_rows_),
                           swing_velocity_.head(swing_rows_),  stance_target_.head(stance_target_rows),
                           joint_lower_.head(bound_rows),      joint_upper_.head(bound_rows)};
  solver_.solve(tasks, result_);
  distortion_computed_ = compute_distortion_ && swing_rows_ > 0;
  if (distortion_computed_) {
    // The λ this tick applied (adaptive method 3 chooses it per tick), and method 2's reading.
    distortion_solver_.compute(stance_.topRows(stance_rows_), swing_.topRows(swing_rows_), cogxy_, result_.lambda,
                               distortion_, solver_.config().method2_swing == SwingInverse::JointColumns);
  } else {
    distortion_.E2.resize(0, 0);
    distortion_.E3.resize(0, 0);
    distortion_.norm_E2 = distortion_.norm_E3 = 0.0;
    distortion_.status = SolveStatus::Ok;
  }
  return result_;
}

}  // namespace legik
