// What a walk in MuJoCo is asked to do (WalkSimulation): the controller and its control mode,
// the gait, the commands or the goal, the disturbances and the ground. Defaults for a robot come
// from its description (forRobot); validate() refuses what no walk could do, in one line.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "legik/control/contact_force_distribution.hpp"
#include "legik/control/knee_singularity_guard.hpp"
#include "legik/locomotion/gait.hpp"
#include "legik/locomotion/goal_controller.hpp"
#include "legik/locomotion/locomotion_controller.hpp"
#include "legik/terrain/height_map.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::sim {

// A disturbance: a constant force at the base's centre of mass (world, N) from `start` for `duration` s
// of gait time (`legik walk --push T,FX,FY,DURATION`).
struct Push {
  double start = 0.0;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  double duration = 0.1;
};

enum class ControlMode { Servo, Torque };
const char* toString(ControlMode mode);
// "servo" | "torque"; InvalidArgument naming the text otherwise.
ControlMode parseControlMode(const std::string& name);

// The COG reference of the gait: the paper's static plan (COG in the support regions), or the
// dynamic one (ZMP in them, GaitSettings::zmp_height) on the cart-table height the robot stands
// at after settling.
// The cycle time of the dynamic gaits (trot, walking_trot, pace, bound) when none is given (the
// robot's own period is a crawl's). One for every robot, measured: the trot walks 10 cycles in
// torque mode at 0.3-0.6 s on LittleDog (0.7 s falls with method 1) and at 0.3-0.75 s on the
// 13 kg trotbot (0.8 s falls), and 3 cycles at 0.6 s in both modes and methods on every quadruped
// in robots/. Scaling LittleDog's 0.6 s by an equal Froude number (T ∝ √L) gave the trotbot
// 0.93 s, where torque mode fell within 0.84 s: the window does not grow with the legs.
inline constexpr double kDynamicGaitPeriod = 0.6;  // s

enum class CogPlan { Static, Zmp };
const char* toString(CogPlan plan);
// "static" | "zmp"; InvalidArgument naming the text otherwise.
CogPlan parseCogPlan(const std::string& name);
// The zmp_height a gait is validated with before the walk measures the real one (any positive
// value: it marks the plan as the dynamic one, which takes line and point support).
inline constexpr double kZmpHeightToBeMeasured = 1.0;

// Servo mode: a feed-forward torque added to the joint PD servos, τ = τ_ff + K(q_d − q) + B(q̇_d − q̇).
// Gravity: the contact-consistent torques holding the measured state against h(q, v) (a = 0);
// Dynamics: the same with the commanded joint accelerations, a = [q̈_d ; 0], q̈_d the change of
// the commanded q̇ over one control period. None: the paper's servos.
enum class ServoFeedforward { None, Gravity, Dynamics };
const char* toString(ServoFeedforward f);
// "none" | "gravity" | "dynamics"; InvalidArgument naming the text otherwise.
ServoFeedforward parseServoFeedforward(const std::string& name);

// Which of the URDF's joint limits the solve holds (WalkSettings::joint_limits).
enum class JointLimitMode { Off, Position, PositionAndVelocity };
const char* toString(JointLimitMode mode);
// "off" | "position" | "all"; InvalidArgument naming the text otherwise.
JointLimitMode parseJointLimitMode(const std::string& name);

// "weighted" | "pyramid" (WalkSettings::torque_force_cone); InvalidArgument naming the text otherwise.
ForceCone parseForceCone(const std::string& name);

// Which gait pattern a walk uses (gaitPreset), made for the robot's legs when the walk starts.
struct GaitChoice {
  std::string name = "crawl";       // a preset name (gaitPresetNames()) or "custom"
  double period = 6.0;              // s per cycle
  // One-leg-at-a-time gaits (crawl, wave): the swing's share of a slot; 0: by the COG plan
  // (defaultSwingFraction: 0.5 static, 0.7 dynamic).
  double swing_fraction = 0.0;
  std::vector<int> order;           // their swing order (leg indices); empty: each side hind to front, right first
  std::vector<double> lift_off, swing;  // "custom": per leg, φ_i and s_i (GaitPattern)
};

// The swing order of a robot whose legs stand at `footprint` (heading frame): each side from the
// hindmost leg forward, the right side first (LittleDog: hr, fr, hl, fl; the paper's crawl).
std::vector<int> defaultSwingOrder(Footprint footprint);

struct WalkSettings {
  BalanceConfig controller;        // method and λ
  ControlMode control = ControlMode::Servo;
  TaskGains gains;                 // servo mode: law (24)
  AccelerationGains torque_gains;  // torque mode: the PD law at the acceleration level
  // Torque mode: τ += D (q̇_planned − q̇) per joint, q̇_planned = q̇ + a dt (N·m·s/rad; 0: none).
  double torque_joint_damping = 0.0;
  // Torque mode: the load of a stance foot is ramped in over this many seconds after its
  // touch-down and out over as many before its lift-off (at most a third of the feet-down time
  // before it), by the weighted contact-force distribution; 0: the minimum-norm torques, no ramp.
  double torque_load_ramp = 0.1;
  // Torque mode: the knees' barrier away from the straight leg (KneeSingularityGuard; margin 0
  // turns it off). Without it the stretched hind legs flip onto their joint limits.
  KneeGuardSettings torque_knee_guard;
  // Torque mode with a load ramp: the distributed forces' friction cones, encouraged by the
  // tangential weight (Weighted, the paper's walk) or held as hard constraints (Pyramid: the
  // inscribed friction pyramids in a QP; see docs/friction-cones.md).
  ForceCone torque_force_cone = ForceCone::Weighted;
  GaitChoice pattern;              // which legs swing when
  GaitSettings gait;               // the rest of the gait (its pattern is made from `pattern`)
  // Zmp with gait.zmp_height = 0: z_c is the COG's height above the feet after settling.
  CogPlan cog_plan = CogPlan::Static;
  ServoFeedforward servo_feedforward = ServoFeedforward::None;
  // The stance rows hold each foot sphere's contact point (rolling contact, LocomotionController)
  // rather than its centre: the description's foot radius, or 0 with this off.
  bool rolling_contact = true;
  // Joint limits (the URDF's) held as hard constraints above every task of the solve
  // (BalanceController's saturation in the null space): servo mode bounds the commanded q̇ so
  // that the integrated command stays in range; torque mode bounds the accelerations so that a
  // joint can still stop at its limit braking at joint_limit_brake. Position: the ranges;
  // PositionAndVelocity: the velocity limits too. Off (the default, the paper's IK): walks that
  // lean on a joint's stop fall with them held (docs/joint-limits.md).
  JointLimitMode joint_limits = JointLimitMode::Off;
  double joint_limit_brake = 50.0;  // rad/s² (m/s² for a slide), torque mode
  // > 0: each knee kept this far [rad] from its straight angle on the stance's branch by a joint
  // limit the solve holds (KneeSingularityGuard::narrowToBranches), whatever joint_limits says
  // of the other joints; 0: off. With torque_knee_guard.margin = 0 it replaces the barrier.
  double knee_branch = 0.0;
  // Commands (issue 17): a timeline of body-velocity commands (`--command T:VX,VY,WZ`), or a goal
  // (a pose or a path of poses) reached by the goal law. With either the gait is open-ended and
  // the walk lasts `duration` s of gait time (0: the timeline's last time + gait.cycles periods;
  // a goal: until reached and stood still, at most gait.cycles periods... see WalkSimulation).
  CommandTimeline commands;
  std::vector<PlanarPose> goal;    // empty: none
  GoalSettings goal_settings;
  double duration = 0.0;           // s of gait time; 0: from the timeline or the goal (above)
  double physics_dt = 0.001;       // s
  double control_rate = 500.0;     // Hz; a multiple of the physics rate's divisor
  double settle_time = 0.5;        // s of standing before the gait starts
  double touchdown_force = 0.3;    // N: contact force confirming a touch-down
  double touchdown_speed = 0.02;   // m/s: a late foot keeps descending at this speed
  // Log ‖E_2‖_F, ‖E_3‖_F (a diagnostic costing three more factorizations) on every N-th tick
  // of the swings, NaN on the others; 0: never. 5 = 100 Hz, enough for Fig. 6.
  int distortion_every = 5;
  std::vector<Push> pushes;        // disturbances on the base while walking
  double floor_friction = -1.0;    // < 0: the robot description's
  // Terrain (docs/terrain.md): the map the gait plans on; nullptr: the flat floor. The physics
  // gets the same map plus, with map_error > 0, unmodelled bumps of up to ±map_error m (4 cm
  // tiles, seeded by map_error_seed) that the planner does not know.
  std::shared_ptr<const HeightMap> terrain;
  double terrain_clearance = 0.01; // m, the swing foot's clearance over the ground between footholds
  double map_error = 0.0;
  unsigned map_error_seed = 1;

  // Defaults for a robot: its description's gait settings.
  static WalkSettings forRobot(const RobotDescription& robot);
  // Whether the walk is driven by commands or a goal (an open-ended gait) rather than the
  // paper's fixed walk.
  bool commanded() const { return !commands.empty() || !goal.empty(); }
  // Throws InvalidArgument on a bad value (NaN, non-positive rates, ...).
  void validate() const;
};

// The gait pattern of `choice` for legs standing at `footprint` (heading frame), with the
// swing fraction resolved by `dynamic` (the COG plan). Throws InvalidArgument on a bad choice.
GaitPattern makeGaitPattern(const GaitChoice& choice, Footprint footprint, bool dynamic);

}  // namespace legik::sim
