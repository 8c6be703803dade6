// The paper's controllers as joint torques (SPEC §10; issue 8): the quadruped's tasks at the
// acceleration level (LocomotionController, ControlLevel::Acceleration: J a = ẍ* − J̇v solved by
// method 1, 2, 3 or adaptive 3), then floating-base inverse dynamics with the stance feet as
// point contacts (ContactConsistentTorques): the minimum-norm joint torques τ and contact forces
// f with M a + h = Sᵀ τ + J_cᵀ f. One tick = kinematics + drifts + M, h + the prioritized solve
// + the torques; allocation-free after construction, any contact set on any tick.
//
// Rotor inertia: a geared motor's armature I_a adds I_a q̈_j to joint j's torque, which the
// rigid-body M lacks; MuJoCo simulates it (the scene's joint `armature`), so the controller adds
// it to M's joint diagonal. On LittleDog (I_a = 0.0015 kg·m², shank inertias ~1e-5) it is
// most of each knee's inertia.
#pragma once

#include <Eigen/Core>
#include <span>

#include "legik/control/contact_consistent_torques.hpp"
#include "legik/locomotion/locomotion_controller.hpp"

namespace legik {

struct TorqueControlSettings {
  BalanceConfig controller;       // method and λ, as at the velocity level
  // Replaces controller.posture_damping (the λ of the compensated posture solve, 0.01 there).
  // Why smaller: on LittleDog σ_min(J_P N J_P#) ≈ 4e-4 in the COG-height direction (the
  // minimum-norm J_P# raises the COG mostly through the legs' joints, which N nearly cancels),
  // so λ = 0.01 passes σ²/(σ² + λ²) ≈ 2e-3 of the height target: the posture level holds the
  // attitude but not the height. At the velocity level the joint servos hold the legs and the
  // height stays; under torque control gravity sinks the body (measured: 6 cm in 3 s, then a
  // fall). λ = 1e-4 passes 94 % there. Why not smaller: the damped inverse's gain σ/(σ² + λ²)
  // peaks at 1/(2λ), and J_P N has passing directions with σ ~ 1e-5 late in some swings; with
  // λ = 1e-5 (gain 5e4) their accelerations leak through method 3's damped N_A^λ into the swing
  // foot, which then diverged (measured: LittleDog's right-front swing of the second cycle, the
  // walk fell at 11.4 s; λ = 1e-4, 3e-4 and 1e-3 all walk four cycles).
  double posture_damping = 1e-4;
  AccelerationGains gains;        // the PD gains of ẍ*
  double friction = 1.0;          // μ of the friction-cone check (and of the pyramids)
  // How the distributed forces meet the cones (ContactForceDistribution): Weighted (encouraged
  // by the tangential weight; the default) or Pyramid (hard constraints, a QP).
  ForceCone force_cone = ForceCone::Weighted;
  double joint_armature = 0.0;    // kg·m², added to every joint's diagonal entry of M
  Eigen::VectorXd torque_limits;  // n, N·m; empty: unlimited
};

class LocomotionTorqueController {
 public:
  // `foot_frames`: the feet's frame indices, in leg order. Throws InvalidArgument on bad
  // settings (negative armature or friction, limits of the wrong size or ≤ 0).
  LocomotionTorqueController(const Model& model, std::span<const int> foot_frames,
                             const TorqueControlSettings& settings = {});
  // With each foot's contact (GroundContact: a flat foot's forces act at its sole's points).
  LocomotionTorqueController(const Model& model, std::span<const int> foot_frames, std::span<const GroundContact> contacts,
                             const TorqueControlSettings& settings = {});

  // Stage 1: the measured state (q; v, nv): kinematics, task velocities and drifts, M(q) (with
  // the armature) and h(q, v). The feet and COG of tasks() are then current.
  void setState(const Configuration& measured, const Eigen::Ref<const Eigen::VectorXd>& v);
  // Stage 2: a from the prioritized solve, then τ and f. Valid until the next solve.
  // Without shares: the minimum-norm torques (ContactConsistentTorques::solve). With shares (per
  // leg, in [0, 1]; the stance legs' are used): the forces by the weighted, pushing distribution
  // (ContactConsistentTorques::solveDistributed), so a leg's load can be ramped in after its
  // touch-down and out before its lift-off.
  const ContactTorques& solve(const LocomotionReferences& refs);
  const ContactTorques& solve(const LocomotionReferences& refs, std::span<const double> shares);

  // Keeps this controller's posture damping (see TorqueControlSettings).
  void setConfig(const BalanceConfig& config);
  // The acceleration-level task controller: its kinematics, targets and result (result().qdot = a).
  const LocomotionController& tasks() const { return tasks_; }
  LocomotionController& tasks() { return tasks_; }
  const Eigen::VectorXd& acceleration() const { return tasks_.result().qdot; }
  const ContactTorques& torques() const { return inverse_dynamics_.result(); }
  const Eigen::MatrixXd& massMatrix() const { return M_; }        // with the armature
  const Eigen::VectorXd& nonlinearEffects() const { return h_; }  // h(q, v)

 private:
  const Model& model_;
  double armature_, posture_damping_;
  LocomotionController tasks_;
  Data dynamics_data_;
  Eigen::MatrixXd M_;
  Eigen::VectorXd h_;
  ContactConsistentTorques inverse_dynamics_;
  Eigen::VectorXd stance_shares_;  // the shares of the constrained legs' contact points, in order
};

}  // namespace legik
