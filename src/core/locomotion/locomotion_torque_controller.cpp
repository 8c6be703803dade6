#include "legik/locomotion/locomotion_torque_controller.hpp"

#include <cmath>
#include <string>

#include "legik/error.hpp"
#include "legik/model/dynamics.hpp"

namespace legik {

namespace {
BalanceConfig withPostureDamping(BalanceConfig config, double damping) {
  config.posture_damping = damping;
  return config;
}
}  // namespace

LocomotionTorqueController::LocomotionTorqueController(const Model& model, std::span<const int> foot_frames,
                                                       const TorqueControlSettings& settings)
    : LocomotionTorqueController(model, foot_frames, {}, settings) {}

LocomotionTorqueController::LocomotionTorqueController(const Model& model, std::span<const int> foot_frames,
                                                       std::span<const GroundContact> contacts,
                                                       const TorqueControlSettings& settings)
    : model_(model),
      armature_(settings.joint_armature),
      posture_damping_(settings.posture_damping),
      tasks_(model, foot_frames, contacts, withPostureDamping(settings.controller, settings.posture_damping), settings.gains),
      dynamics_data_(model),
      M_(Eigen::MatrixXd::Zero(model.velocityCount(), model.velocityCount())),
      h_(Eigen::VectorXd::Zero(model.velocityCount())),
      inverse_dynamics_(model.jointCount(), tasks_.contactPointCapacity()),
      stance_shares_(Eigen::VectorXd::Ones(tasks_.contactPointCapacity())) {
  if (!std::isfinite(armature_) || armature_ < 0)
    throw InvalidArgument("LocomotionTorqueController: joint armature must be finite and >= 0, got " +
                          std::to_string(armature_));
  if (!std::isfinite(settings.friction) || settings.friction < 0)
    throw InvalidArgument("LocomotionTorqueController: friction must be finite and >= 0, got " +
                          std::to_string(settings.friction));
  inverse_dynamics_.setFriction(settings.friction);
  inverse_dynamics_.distribution().setCone(settings.force_cone);
  if (settings.torque_limits.size() > 0) inverse_dynamics_.setTorqueLimits(settings.torque_limits);
}

void LocomotionTorqueController::setConfig(const BalanceConfig& config) {
  tasks_.setConfig(withPostureDamping(config, posture_damping_));
}

void LocomotionTorqueController::setState(const Configuration& q, const Eigen::Ref<const Eigen::VectorXd>& v) {
  tasks_.setState(q, v);
  legik::massMatrix(model_, dynamics_data_, q, M_);
  M_.diagonal().head(model_.jointCount()).array() += armature_;
  legik::nonlinearEffects(model_, dynamics_data_, q, v, h_);
}

const ContactTorques& LocomotionTorqueController::solve(const LocomotionReferences& refs) {
  const BalanceResult& a = tasks_.solve(refs);
  // J_c = the contact points of the feet the solve held: the forces act where a keeps the feet.
  return inverse_dynamics_.solve(M_, h_, tasks_.contactPointJacobian(), a.qdot);
}

const ContactTorques& LocomotionTorqueController::solve(const LocomotionReferences& refs,
                                                        std::span<const double> shares) {
  const BalanceResult& a = tasks_.solve(refs);
  // The contact points in order, each with its leg's share (a flat foot's points alike).
  const int k = tasks_.contactPointCount();
  for (int i = 0; i < k; ++i) stance_shares_[i] = shares[tasks_.contactPointLeg(i)];
  return inverse_dynamics_.solveDistributed(M_, h_, tasks_.contactPointJacobian(), a.qdot, stance_shares_.head(k));
}

}  // namespace legik
