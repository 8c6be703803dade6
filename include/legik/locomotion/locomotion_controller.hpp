// The paper's balance-and-locomotion tick for a legged robot with any number of point feet
// (SPEC §5–§6, §11): floating-base kinematics at the measured configuration, the task Jacobians
// of §5 (stance constraints, swing feet, COG xy, base orientation, COG height), desired task
// velocities by feedback law (24), and one of the three prioritized controllers. Allocation-free
// after construction; the contact set may change on every tick, and any number of legs may swing
// at once (a crawl one, a trot two, a tripod three).
//
// Two levels, the same tasks and solver (SPEC §10):
//  - Velocity (the paper): J q̇ = ẋ* with ẋ* from law (24); the result is q̇.
//  - Acceleration: J a = ẍ* − J̇v with ẍ* = ẍ_d + K_d (ẋ_d − ẋ) + K_p (x_d − x), the measured
//    task velocities ẋ = J v and drifts J̇v from the measured state (q, v); the stance feet ask
//    ẍ* = −D ẋ_contact (D = stance_damping, 0: the exact constraint ẍ = 0). The result's `qdot`
//    then holds a. Turning a into torques: LocomotionTorqueController.
//
// Rolling contact (issue 17): a point foot is a sphere of radius r on the ground. The stance rows
// hold its contact point c = p − r n (n the ground's normal, world z) still as a point of the
// foot's link: v_c = v_p + ω × (c − p) = v_p + r n × ω, i.e. J_c = J_p + r [n]× J_ω, so the
// sphere may roll (its centre then moves r θ̇ over the ground) as MuJoCo's frictional sphere
// does, and the stance rows ask for no slip. r = 0 holds the centre, the paper's reading.
//
// Flat feet (issue 21; GroundContact): a flat foot in stance is held whole, 6 rows [J_p; J_ω] of its
// frame's position and its link's orientation (ẍ* = −D ẋ − J̇v for both); in swing it tracks its
// position and an orientation (LocomotionReferences::swing_orientations; level by default). Its
// contact forces act at the sole's points, whose Jacobians J_k = J_p − [R r_k]× J_ω (r_k in the
// foot frame) are contactPointJacobian()'s rows for the inverse dynamics. Point feet are as above.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "legik/ik/balance_controller.hpp"
#include "legik/ik/swing_distortion.hpp"
#include "legik/locomotion/legs.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/locomotion/task_feedback.hpp"
#include "legik/model/configuration.hpp"
#include "legik/model/data.hpp"
#include "legik/model/model.hpp"

namespace legik {

// Proportional gains K_p of law (24), ẋ = ẋ_d + K_p (x_d − x), in 1/s.
// Measured on LittleDog with 500 Hz PD servos (kp 25, kd 0.5): task gains near 8/s and above
// excite a rocking of the body on the servo compliance; these walk all controllers.
struct TaskGains {
  double cog_xy = 5.0;
  double swing = 40.0;
  double cog_height = 5.0;
  double orientation = 5.0;
};

// PD gains of the acceleration-level law, K_p in 1/s², K_d in 1/s. Each task is a unit mass
// driven by ẍ = K_p e − K_d ė, critically damped at K_d = 2√K_p, natural frequency ω = √K_p.
// Chosen for LittleDog at 500 Hz (ω·dt ≤ 0.06 everywhere, far inside the sampled loop's
// stability): the COG and the attitude at ω = 10 rad/s (a 0.1 s time constant against a 0.5 s
// swing, 3× faster than the servo mode's 5/s), the swing foot at ω = 30 rad/s (tracks the
// 0.5 s minimum-jerk swing within a millimetre with 25 mm of lift). Stance damping 10/s pulls
// a slipping foot's velocity to 0 in ~0.1 s without fighting the contact.
struct AccelerationGains {
  FeedbackGains cog_xy{100.0, 20.0};
  FeedbackGains swing{900.0, 60.0};
  FeedbackGains cog_height{100.0, 20.0};
  FeedbackGains orientation{100.0, 20.0};
  double stance_damping = 10.0;  // 1/s
};

// What the gait asks for on this tick.
struct LocomotionReferences {
  LegSet stance;                                      // legs in contact (constrained)
  LegSet swing;                                       // legs tracking swing[leg] (not in stance)
  std::array<SplinePoint3d, kMaxLegs> swing_targets;  // desired swing feet (world), by leg
  // Desired orientations (world) of flat swing feet, by leg (point feet ignore them).
  std::array<Eigen::Matrix3d, kMaxLegs> swing_orientations = identities();
  SplinePoint2d cog;                                  // desired COG xy position and velocity, world
  double cog_height = 0.0;                            // desired COG z
  Eigen::Matrix3d base_orientation = Eigen::Matrix3d::Identity();  // desired R_b
  // Its desired angular velocity and acceleration (world): the heading's turn rate about z.
  Eigen::Vector3d base_angular_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angular_acceleration = Eigen::Vector3d::Zero();

  // All `legs` in stance, none swinging.
  static LocomotionReferences standing(int legs) {
    LocomotionReferences r;
    r.stance = LegSet::all(legs);
    return r;
  }
  static std::array<Eigen::Matrix3d, kMaxLegs> identities() {
    std::array<Eigen::Matrix3d, kMaxLegs> r;
    r.fill(Eigen::Matrix3d::Identity());
    return r;
  }
  // Leg `leg` swings (out of the stance), tracking `target`.
  void setSwing(int leg, const SplinePoint3d& target) {
    stance.erase(leg);
    swing.insert(leg);
    swing_targets[leg] = target;
  }
};

class LocomotionController {
 public:
  // `foot_frames`: each leg's foot frame index (the foot sphere's centre), in leg order (1 to
  // kMaxLegs legs). The velocity level (the paper) with law (24)'s gains.
  LocomotionController(const Model& model, std::span<const int> foot_frames, const BalanceConfig& config = {},
                       const TaskGains& gains = {});
  // The acceleration level with its PD gains.
  LocomotionController(const Model& model, std::span<const int> foot_frames, const BalanceConfig& config,
                       const AccelerationGains& gains);
  // Either level, with each foot's contact (one per foot; flat feet's frames at their soles).
  // Throws InvalidArgument unless there is one contact per foot.
  LocomotionController(const Model& model, std::span<const int> foot_frames, std::span<const GroundContact> contacts,
                       const BalanceConfig& config, const TaskGains& gains);
  LocomotionController(const Model& model, std::span<const int> foot_frames, std::span<const GroundContact> contacts,
                       const BalanceConfig& config, const AccelerationGains& gains);

  ControlLevel level() const { return level_; }
  int legCount() const { return legs_; }

  void setConfig(const BalanceConfig& config) { solver_.setConfig(config); }
  const BalanceConfig& config() const { return solver_.config(); }
  // Also compute the swing distortion (25) on swing ticks (a diagnostic, ~2 extra inversions).
  void setComputeDistortion(bool on) { compute_distortion_ = on; }
  // The feet's sphere radius for the stance rows (rolling contact, above); 0 (the default)
  // holds the sphere's centre. Throws InvalidArgument unless finite and ≥ 0.
  void setContactRadius(double radius);
  double contactRadius() const { return contact_radius_; }
  // Bounds on the joints' part of the next solves (n each; q̇ at the velocity level, a at the
  // acceleration level: joint_bounds.hpp), hard constraints above every task; clearJointBounds
  // drops them. Copied; throws InvalidArgument unless both have n entries.
  void setJointBounds(const Eigen::Ref<const Eigen::VectorXd>& lower, const Eigen::Ref<const Eigen::VectorXd>& upper);
  void clearJointBounds() { bounded_ = false; }

  // One tick, in two stages: the kinematics at the measured configuration (after which the
  // feet and COG below are current, e.g. for the gait to re-plan from), then the solve.
  // setConfiguration takes v = 0 (all the velocity level needs); setState also the measured
  // velocity v (nv), for the acceleration level's ẋ = J v and drifts J̇v.
  void setConfiguration(const Configuration& measured);
  void setState(const Configuration& measured, const Eigen::Ref<const Eigen::VectorXd>& v);
  const BalanceResult& solve(const LocomotionReferences& refs);
  // Both stages.
  const BalanceResult& update(const Configuration& measured, const LocomotionReferences& refs) {
    setConfiguration(measured);
    return solve(refs);
  }

  // Kinematics of the last update.
  const Data& data() const { return data_; }
  const Eigen::Vector3d& footPosition(int leg) const { return data_.frame_position[feet_[leg]]; }
  // The measured velocity of each foot's contact point (J_c v, rolling contact; the centre's
  // when the radius is 0), after setState (0 after setConfiguration).
  const Eigen::Vector3d& contactVelocity(int leg) const { return contact_velocity_[leg]; }
  const Eigen::Vector3d& cog() const { return data_.cog; }
  const Eigen::Vector3d& cogVelocity() const { return cog_velocity_; }
  // The same products for a velocity v (nv) that the solve does not use (servo mode logs and
  // feeds the gait the measured velocities while its velocity-level tasks ignore them).
  Eigen::Vector3d contactVelocityOf(int leg, const Eigen::Ref<const Eigen::VectorXd>& v) const {
    return contact_jacobian_[leg] * v;
  }
  Eigen::Vector3d cogVelocityOf(const Eigen::Ref<const Eigen::VectorXd>& v) const { return cog_jacobian_ * v; }
  const BalanceResult& result() const { return result_; }
  // The stacked contact Jacobians of the feet constrained on the last solve (3 rows each, leg
  // order), J_c of the contact-consistent inverse dynamics; and the right-hand sides of the last
  // solve.
  Eigen::Block<const Eigen::MatrixXd> stanceJacobian() const { return stance_.topRows(stance_rows_); }
  // The contact points of the feet constrained on the last solve (3 rows each, leg order; a flat
  // foot's sole points in order): J_c of the inverse dynamics, where the contact forces act. For
  // point feet the same rows as stanceJacobian(). contactPointLeg(k): the leg of point k.
  Eigen::Block<const Eigen::MatrixXd> contactPointJacobian() const { return contact_points_.topRows(3 * contact_point_count_); }
  int contactPointCount() const { return contact_point_count_; }
  int contactPointCapacity() const { return point_capacity_; }  // with every foot in stance
  int contactPointLeg(int k) const { return contact_point_leg_[k]; }
  const GroundContact& footContact(int leg) const { return contacts_[leg]; }
  Eigen::VectorBlock<const Eigen::VectorXd> swingTarget() const { return swing_velocity_.head(swing_rows_); }
  const Eigen::VectorXd& cogxyTarget() const { return cogxy_velocity_; }     // 2
  const Eigen::VectorXd& postureTarget() const { return posture_velocity_; } // 4
  Eigen::VectorBlock<const Eigen::VectorXd> stanceTarget() const { return stance_target_.head(stance_rows_); }
  // Equation (25) of the last swing tick (empty when the last tick had no swing leg).
  const SwingDistortionResult& distortion() const { return distortion_; }
  // Whether the last tick computed (25) (a swing tick with setComputeDistortion(true)).
  bool distortionComputed() const { return distortion_computed_; }

 private:
  LocomotionController(const Model& model, std::span<const int> foot_frames, std::span<const GroundContact> contacts,
                       const BalanceConfig& config, ControlLevel level, const AccelerationGains& gains);
  void buildTasks(const LocomotionReferences& refs);
  // A foot link's angular rows (z_j of each revolute joint up to it, I₃ for the base's ω).
  void footAngularJacobian(int leg, Matrix3X& J) const;

  const Model& model_;
  int legs_;
  std::array<int, kMaxLegs> feet_{};
  ControlLevel level_;
  AccelerationGains gains_;  // K_p only (and no stance damping) at the velocity level
  double contact_radius_ = 0.0;
  Data data_;
  std::array<GroundContact, kMaxLegs> contacts_{};
  int stance_capacity_ = 0, point_capacity_ = 0;
  std::vector<Matrix3X> foot_jacobian_, contact_jacobian_, foot_angular_jacobian_;  // the last: flat feet only
  std::array<Eigen::Vector3d, kMaxLegs> foot_angular_velocity_, foot_angular_drift_;
  Eigen::MatrixXd contact_points_;  // 3 · point capacity × nv
  int contact_point_count_ = 0;
  std::array<int, kMaxLegs * GroundContact::kMaxSolePoints> contact_point_leg_{};
  Matrix3X angular_jacobian_;  // scratch: a foot link's angular rows
  Matrix3X cog_jacobian_;
  // Measured task velocities J v and drifts J̇v (0 at the velocity level, or with v = 0).
  Eigen::VectorXd v_;
  std::array<Eigen::Vector3d, kMaxLegs> foot_velocity_, foot_drift_, contact_velocity_, contact_drift_;
  Eigen::Vector3d cog_velocity_ = Eigen::Vector3d::Zero(), cog_drift_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d base_angular_velocity_ = Eigen::Vector3d::Zero();
  Eigen::VectorXd stance_target_;
  Eigen::MatrixXd stance_, swing_, cogxy_, posture_;  // at capacity; used as top rows
  Eigen::VectorXd swing_velocity_, cogxy_velocity_, posture_velocity_;
  Eigen::VectorXd joint_lower_, joint_upper_;  // n: the bounds of setJointBounds
  bool bounded_ = false;
  int stance_rows_ = 0, swing_rows_ = 0;
  BalanceController solver_;
  BalanceResult result_;
  bool compute_distortion_ = false;
  bool distortion_computed_ = false;
  SwingDistortion distortion_solver_;
  SwingDistortionResult distortion_;
};

}  // namespace legik
