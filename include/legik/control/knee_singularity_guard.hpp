// A one-sided joint-space barrier that keeps each knee on its branch, away from the straight
// leg (torque mode; issue 10).
//
// Why: a roll-pitch-pitch leg's foot Jacobian loses rank when the knee-to-foot vector lines up
// with the hip-pitch-to-knee vector (the straight leg; projected on the plane normal to the
// parallel pitch axes). There the knee may leave the singularity on either side: the
// acceleration-level tasks fix the foot, not the branch. Measured on LittleDog in torque mode
// (`legik walk --control torque`, any board, methods 1 and 3): the right-hind leg, set down a
// stride ahead of its hip at the first step, is stretched to the straight angle (+0.263 rad)
// by 1.9 s while the COG height task holds the body at its reference (servo mode sags ~1 cm and
// keeps the knee at ≥ 0.59 rad), and the knee comes out at −1.0 rad, MuJoCo's joint limit on
// the other branch. Every torque-mode fall on the terrain boards had a knee flipped onto its
// limit: a swing leg there cannot fold to lift its foot (method 1: the knee pressed at the limit
// with its full 1 N·m, the hip swinging the foot 25 cm off its path), a stance leg there cannot
// lift the body onto the mesa (method 3).
//
// The straight angle θ* of a knee (joint frame = its body frame, axis a) in closed form: with p
// the foot point in the knee's frame (for a foot below the knee's body, beyond an ankle: the joint
// point of the knee body's child towards it, the ankle) and o the parent joint's origin (where the hip-pitch axis
// passes) in the knee's frame at θ = 0, both projected on the plane normal to a, the distance
// ‖Rot(a, θ) p − o‖ is largest where Rot(a, θ*) p points along −o:
//   θ* = atan2(a · (p⊥ × (−o⊥)), p⊥ · (−o⊥)).
// The branch β = sign(wrap(q_ref − θ*)) from a reference posture (the stance), the clearance
// d = β wrap(q − θ*) > 0 on that branch, and inside the margin m the knee gets
//   τ += β (k (m − d) + c ((m − d)/m) max(0, −β q̇)),
// a spring pushing it back towards its branch plus a damping of the approach only, both zero at
// d = m (the torque is continuous). Outside the margin nothing changes. Allocation-free.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "legik/ik/joint_bounds.hpp"
#include "legik/model/model.hpp"

namespace legik {

struct KneeGuardSettings {
  // Margin m [rad] from the straight angle in which the barrier acts (0 = off). 0.2 rad: on
  // LittleDog the servo mode's knees stay ≥ 0.32 rad from straight (measured, method 1 on the
  // flat and slope boards: 0.59 − 0.263 at the first hind step, the most stretched), so the
  // barrier leaves the postures servo mode walks with alone and acts on the over-stretch. Not
  // 0.3: it also stops every flip on the terrain boards, but it reaches the right-front stance
  // knee of the static-plan 2.5 s crawl, which then unloads and slides (method 1 fell at 2.9 s).
  double margin = 0.2;
  // k [N·m/rad]: 3 gives 0.6 N·m at the straight angle, within LittleDog's 1 N·m knee limit and
  // above the 0.1–0.5 N·m (medians) its stance knees carry in torque mode, so the barrier wins
  // over the height task that stretches the leg.
  double stiffness = 3.0;
  // c [N·m·s/rad]: 0.05 ≈ 0.37 of the critical 2 √(k I) for a knee with its rotor
  // (I ≈ 0.0015 kg·m²), so a swinging knee does not ring on the barrier.
  double damping = 0.05;
};

class KneeSingularityGuard {
 public:
  // One entry per leg: the knee's joint index, the foot frame (on the knee's body or below it),
  // and the joints' reference angles (n: the posture whose branch each knee keeps). Throws
  // InvalidArgument on sizes, indices, a foot frame not below the knee, a reference at the
  // straight angle, or settings out of range (negative, not finite).
  KneeSingularityGuard(const Model& model, const std::vector<int>& knee_joints, const std::vector<int>& foot_frames,
                       const Eigen::Ref<const Eigen::VectorXd>& reference_joints, const KneeGuardSettings& settings = {});

  // θ* of one knee (the closed form above). Throws InvalidArgument if the foot frame is not on
  // the knee's body or below it, or the knee is not revolute.
  static double straightAngle(const Model& model, int knee_joint, int foot_frame);

  int legCount() const { return static_cast<int>(knees_.size()); }
  int kneeJoint(int leg) const { return knees_[leg]; }
  double straightAngle(int leg) const { return straight_[leg]; }
  int branch(int leg) const { return branch_[leg]; }  // +1 or −1
  // d = β wrap(q − θ*) [rad]: > 0 on the reference branch.
  double clearance(int leg, const Eigen::Ref<const Eigen::VectorXd>& joints) const;
  const KneeGuardSettings& settings() const { return settings_; }

  // The branch as a joint limit instead of a barrier (issue 20, item 4): each knee's range in
  // `limits` narrowed to its branch, `margin` rad from θ* (lower = θ* + margin for β = +1, upper
  // = θ* − margin for β = −1), for the solve to hold above every task (joint_bounds.hpp). The
  // torques of addTorques are then not needed. Throws InvalidArgument for a margin that is not
  // in (0, π), limits not sized for the model, or a reference knee closer than `margin` to θ*.
  void narrowToBranches(double margin, const Eigen::Ref<const Eigen::VectorXd>& reference_joints,
                        JointLimits& limits) const;

  // Adds the barrier torques to tau (n) for the joints' angles and velocities (n each).
  // Returns how many knees were inside the margin.
  int addTorques(const Eigen::Ref<const Eigen::VectorXd>& joints, const Eigen::Ref<const Eigen::VectorXd>& joint_velocities,
                 Eigen::Ref<Eigen::VectorXd> tau) const;

 private:
  KneeGuardSettings settings_;
  int joint_count_;
  std::vector<int> knees_, branch_;
  std::vector<double> straight_;
  std::vector<std::string> knee_names_;
};

}  // namespace legik
