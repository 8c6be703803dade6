#include "legik/control/knee_singularity_guard.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "legik/error.hpp"

namespace legik {

namespace {

// The angle in (−π, π].
double wrapAngle(double x) { return std::remainder(x, 2.0 * std::numbers::pi); }

void requireFiniteNonNegative(double x, const char* what) {
  if (!std::isfinite(x) || x < 0)
    throw InvalidArgument(std::string("KneeSingularityGuard: ") + what + " must be finite and >= 0, got " +
                          std::to_string(x));
}

}  // namespace

double KneeSingularityGuard::straightAngle(const Model& model, int knee_joint, int foot_frame) {
  if (knee_joint < 0 || knee_joint >= model.jointCount())
    throw InvalidArgument("KneeSingularityGuard: knee joint index " + std::to_string(knee_joint) + " out of range");
  if (foot_frame < 0 || foot_frame >= model.frameCount())
    throw InvalidArgument("KneeSingularityGuard: foot frame index " + std::to_string(foot_frame) + " out of range");
  const int b = Model::bodyOfJoint(knee_joint);
  const Body& knee = model.body(b);
  const Frame& foot = model.frame(foot_frame);
  if (knee.joint_type != JointType::Revolute)
    throw InvalidArgument("KneeSingularityGuard: knee joint '" + knee.joint_name + "' is not revolute");
  // The point the knee straightens towards: the foot on the knee's body, or (an ankle beyond the
  // knee, as a biped's) the joint point of the knee body's child on the way to the foot, the ankle:
  // the leg is straight when hip, knee and ankle line up, whatever the ankle then does.
  Eigen::Vector3d p = foot.translation;
  if (foot.body != b) {
    int child = foot.body;
    while (child > 0 && model.body(child).parent != b) child = model.body(child).parent;
    if (child <= 0)
      throw InvalidArgument("KneeSingularityGuard: foot frame '" + foot.name + "' is not below knee joint '" +
                            knee.joint_name + "'");
    p = model.body(child).origin_translation;
  }
  const Eigen::Vector3d a = knee.axis.normalized();
  // The parent's origin (its joint's point) in the knee's frame at θ = 0: x_parent = R0 x + t.
  const Eigen::Vector3d o = -knee.origin_rotation.transpose() * knee.origin_translation;
  const Eigen::Vector3d p_perp = p - a.dot(p) * a, target = -(o - a.dot(o) * a);
  if (p_perp.norm() < 1e-12 || target.norm() < 1e-12)
    throw InvalidArgument("KneeSingularityGuard: the foot or the parent joint of knee '" + knee.joint_name +
                          "' lies on the knee's axis: no straight angle");
  return std::atan2(a.dot(p_perp.cross(target)), p_perp.dot(target));
}

KneeSingularityGuard::KneeSingularityGuard(const Model& model, const std::vector<int>& knee_joints,
                                           const std::vector<int>& foot_frames,
                                           const Eigen::Ref<const Eigen::VectorXd>& reference_joints,
                                           const KneeGuardSettings& settings)
    : settings_(settings), joint_count_(model.jointCount()), knees_(knee_joints) {
  requireFiniteNonNegative(settings.margin, "margin");
  requireFiniteNonNegative(settings.stiffness, "stiffness");
  requireFiniteNonNegative(settings.damping, "damping");
  if (settings.margin >= std::numbers::pi)
    throw InvalidArgument("KneeSingularityGuard: margin must be < pi, got " + std::to_string(settings.margin));
  if (knee_joints.size() != foot_frames.size())
    throw InvalidArgument("KneeSingularityGuard: " + std::to_string(knee_joints.size()) + " knees but " +
                          std::to_string(foot_frames.size()) + " feet");
  if (reference_joints.size() != joint_count_)
    throw InvalidArgument("KneeSingularityGuard: reference has " + std::to_string(reference_joints.size()) +
                          " joint angles, the model " + std::to_string(joint_count_));
  for (size_t leg = 0; leg < knees_.size(); ++leg) {
    const double straight = straightAngle(model, knees_[leg], foot_frames[leg]);
    const double offset = wrapAngle(reference_joints[knees_[leg]] - straight);
    if (std::abs(offset) < 1e-6)
      throw InvalidArgument("KneeSingularityGuard: the reference angle of knee '" + model.jointName(knees_[leg]) +
                            "' is its straight angle " + std::to_string(straight) + ": no branch to keep");
    straight_.push_back(straight);
    branch_.push_back(offset > 0 ? 1 : -1);
    knee_names_.push_back(model.jointName(knees_[leg]));
  }
}

void KneeSingularityGuard::narrowToBranches(double margin, const Eigen::Ref<const Eigen::VectorXd>& reference_joints,
                                            JointLimits& limits) const {
  if (!(margin > 0.0) || margin >= std::numbers::pi)
    throw InvalidArgument("KneeSingularityGuard: a branch margin must be in (0, pi), got " + std::to_string(margin));
  if (limits.size() != joint_count_ || reference_joints.size() != joint_count_)
    throw InvalidArgument("KneeSingularityGuard: limits or reference not sized for the model's " +
                          std::to_string(joint_count_) + " joints");
  for (size_t leg = 0; leg < knees_.size(); ++leg) {
    const int k = knees_[leg];
    if (clearance(static_cast<int>(leg), reference_joints) < margin)
      throw InvalidArgument("KneeSingularityGuard: the reference angle of knee '" + knee_names_[leg] + "' is within " +
                            std::to_string(margin) + " rad of its straight angle: no room for the branch limit");
    // The bound nearest the reference on the straight angle's side (θ* ± margin, unwrapped to it).
    const double q = reference_joints[k];
    const double edge = q - branch_[leg] * (clearance(static_cast<int>(leg), reference_joints) - margin);
    if (branch_[leg] > 0) limits.lower[k] = std::max(limits.lower[k], edge);
    else limits.upper[k] = std::min(limits.upper[k], edge);
  }
}

double KneeSingularityGuard::clearance(int leg, const Eigen::Ref<const Eigen::VectorXd>& joints) const {
  return branch_[leg] * wrapAngle(joints[knees_[leg]] - straight_[leg]);
}

int KneeSingularityGuard::addTorques(const Eigen::Ref<const Eigen::VectorXd>& joints,
                                     const Eigen::Ref<const Eigen::VectorXd>& joint_velocities,
                                     Eigen::Ref<Eigen::VectorXd> tau) const {
  if (joints.size() != joint_count_ || joint_velocities.size() != joint_count_ || tau.size() != joint_count_)
    throw InvalidArgument("KneeSingularityGuard::addTorques: expected " + std::to_string(joint_count_) +
                          " joint angles, velocities and torques, got " + std::to_string(joints.size()) + ", " +
                          std::to_string(joint_velocities.size()) + ", " + std::to_string(tau.size()));
  const double m = settings_.margin;
  int active = 0;
  if (m <= 0) return 0;
  for (int leg = 0; leg < legCount(); ++leg) {
    const double depth = m - clearance(leg, joints);  // > 0 inside the margin
    if (depth <= 0) continue;
    const int j = knees_[leg];
    const double beta = branch_[leg];
    const double approach = std::max(0.0, -beta * joint_velocities[j]);  // towards straight
    tau[j] += beta * (settings_.stiffness * depth + settings_.damping * (depth / m) * approach);
    ++active;
  }
  return active;
}

}  // namespace legik
