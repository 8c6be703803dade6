// LittleDog (or any described quadruped) walking in MuJoCo: the crawl gait gives references
// and, at the control rate (500 Hz), one of two control modes turns them into motor torques
// while MuJoCo steps the physics (1 ms):
//  - Servo (the paper's setup): the QuadrupedController gives q̇_r, integrated into desired
//    joint positions, and joint PD servos τ = K(q_d − q) + B(q̇_d − q̇) drive the motors.
//  - Torque: the QuadrupedTorqueController solves the same tasks at the acceleration level from
//    the measured state (q, v) and gives τ by contact-consistent inverse dynamics; τ (plus an
//    optional joint damping around the planned velocity) drives the motors directly.
// Torques are clamped to the limits. Contact switches follow the gait, a touch-down being
// confirmed by the foot's contact force. The settling before the gait uses the servos in both
// modes (the standing posture is a joint-space target). Deterministic.
#pragma once

#include <memory>
#include <vector>

#include "legik/control/knee_singularity_guard.hpp"
#include "legik/locomotion/crawl_gait.hpp"
#include "legik/locomotion/quadruped_controller.hpp"
#include "legik/locomotion/quadruped_torque_controller.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/mujoco_robot.hpp"
#include "legik/sim/walk_log.hpp"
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

// The COG reference of the gait: the paper's static plan (COG in the triangles), or the
// dynamic one (ZMP in the triangles, GaitParameters::zmp_height) on the cart-table height the
// robot stands at after settling.
enum class CogPlan { Static, Zmp };
const char* toString(CogPlan plan);

// Servo mode: a feed-forward torque added to the joint PD servos, τ = τ_ff + K(q_d − q) + B(q̇_d − q̇).
// Gravity: the contact-consistent torques holding the measured state against h(q, v) (a = 0);
// Dynamics: the same with the commanded joint accelerations, a = [q̈_d ; 0], q̈_d the change of
// the commanded q̇ over one control period. None: the paper's servos.
enum class ServoFeedforward { None, Gravity, Dynamics };
const char* toString(ServoFeedforward f);
// "none" | "gravity" | "dynamics"; InvalidArgument naming the text otherwise.
ServoFeedforward parseServoFeedforward(const std::string& name);
// "static" | "zmp"; InvalidArgument naming the text otherwise.
CogPlan parseCogPlan(const std::string& name);

const char* toString(ControlMode mode);
// "servo" | "torque"; InvalidArgument naming the text otherwise.
ControlMode parseControlMode(const std::string& name);

struct WalkSettings {
  BalanceConfig controller;        // method and λ
  ControlMode control = ControlMode::Servo;
  TaskGains gains;                 // servo mode: law (24)
  AccelerationGains torque_gains;  // torque mode: the PD law at the acceleration level
  // Torque mode: τ += D (q̇_planned − q̇) per joint, q̇_planned = q̇ + a dt (N·m·s/rad; 0: none).
  double torque_joint_damping = 0.0;
  // Torque mode: the load of a stance foot is ramped in over this many seconds after its
  // touch-down and out over as many before its lift-off (at most a third of the shift phase),
  // by the weighted contact-force distribution; 0: the minimum-norm torques, no ramp.
  double torque_load_ramp = 0.1;
  // Torque mode: the knees' barrier away from the straight leg (KneeSingularityGuard; margin 0
  // turns it off). Without it the stretched hind legs flip onto their joint limits.
  KneeGuardSettings torque_knee_guard;
  GaitParameters gait;             // from the description's defaults unless changed
  // Zmp with gait.zmp_height = 0: z_c is the COG's height above the feet after settling.
  CogPlan cog_plan = CogPlan::Static;
  ServoFeedforward servo_feedforward = ServoFeedforward::None;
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
  // Terrain (README "Terrain"): the map the gait plans on; nullptr: the flat floor and today's
  // gait. The physics gets the same map plus, with map_error > 0, unmodelled bumps of up to
  // ±map_error m (4 cm tiles, seeded by map_error_seed) that the planner does not know.
  std::shared_ptr<const HeightMap> terrain;
  double terrain_clearance = 0.01; // m, the swing foot's clearance over the ground between footholds
  double map_error = 0.0;
  unsigned map_error_seed = 1;

  // Defaults for a robot: its description's gait settings.
  static WalkSettings forRobot(const RobotDescription& robot);
  // Throws InvalidArgument on a bad value (NaN, non-positive rates, ...).
  void validate() const;
};

class WalkSimulation {
 public:
  WalkSimulation(const RobotDescription& robot, const WalkSettings& settings);
  ~WalkSimulation();

  // Settles, then walks the gait to its end (or until the robot falls). Returns the metrics.
  WalkMetrics run();
  // Stepwise use (e.g. rendering): settle() once, then tick() until it returns false.
  void settle();
  bool tick();

  const std::vector<WalkSample>& log() const { return log_; }
  const Model& model() const { return model_; }
  const RobotDescription& robot() const { return robot_; }
  MujocoRobot& mujoco() { return *mujoco_; }
  const CrawlGait& gait() const { return *gait_; }
  // The ground MuJoCo simulates (the planner's map plus the map error; empty: the flat floor).
  const HeightMap& physicsTerrain() const { return physics_terrain_; }
  double time() const { return t_; }

  // The physics floor: the same scene stepped by MuJoCo alone, the logged torques replayed
  // for the same number of steps. Returns its wall time in seconds.
  double replayTorques() const;
  // Whether the last replay ended in exactly the walk's final state (it should: same physics).
  bool replayMatchedTheWalk() const { return replay_matches_; }

 private:
  void servo(const Eigen::VectorXd& q_desired, const Eigen::VectorXd& qdot_desired, WalkSample* sample);
  // Servo mode: feedforward_ for the new command (ServoFeedforward), from the measured state.
  void computeFeedforward(const Eigen::VectorXd& qdot_command);
  // Torque mode: the inverse-dynamics torques (plus the joint damping) of the solve just made.
  void driveTorques(const ContactTorques& solution, WalkSample& sample);
  // Torque mode: each leg's share of the load on this tick (ramps at touch-down and lift-off).
  std::array<double, 4> loadShares(const QuadrupedReferences& refs, const GaitPhase& phase);
  // torque_ clamped into the limits to the motors, the pushes, the physics substeps.
  void send(WalkSample* sample);
  void record(const QuadrupedReferences& refs, const BalanceResult& result, WalkSample& s);
  bool fallen() const;
  void applyPushes(bool walking);
  void terrainMetrics(WalkMetrics& m) const;

  RobotDescription robot_;
  WalkSettings settings_;
  Model model_;
  std::array<int, 4> feet_{}, knees_{};
  std::unique_ptr<MujocoRobot> mujoco_;
  std::unique_ptr<QuadrupedController> velocity_controller_;       // servo mode
  std::unique_ptr<QuadrupedTorqueController> torque_controller_;  // torque mode
  std::unique_ptr<KneeSingularityGuard> knee_guard_;               // torque mode, legs with knees
  QuadrupedController* controller_ = nullptr;  // the tasks of either: kinematics, feet, COG
  std::unique_ptr<CrawlGait> gait_;
  Configuration q_;
  Eigen::VectorXd v_, q_desired_, qdot_desired_, torque_, torque_limit_, forces_;
  // Servo feed-forward: its torques (zero when off and while settling) and workspace.
  Eigen::VectorXd feedforward_, ff_h_, ff_a_;
  Eigen::MatrixXd ff_M_;
  std::unique_ptr<Data> ff_data_;
  std::unique_ptr<ContactConsistentTorques> ff_solver_;
  int substeps_ = 2;
  double t_ = 0.0, end_time_ = 0.0, cog_height_ = 0.0, nominal_height_ = 0.0;
  std::array<bool, 4> in_contact_{true, true, true, true};  // confirmed stance
  HeightMap physics_terrain_;
  int early_touchdowns_ = 0;
  int early_leg_ = -1;             // the swing leg that touched down before its swing ended (latched)
  int late_leg_ = -1;              // swing finished, touch-down not yet confirmed
  Eigen::Vector3d late_target_ = Eigen::Vector3d::Zero();
  double late_since_ = 0.0;
  int previous_swing_ = -1;
  long ticks_ = 0;
  long ticks_since_torque_start_ = 0;
  std::array<double, 4> touchdown_time_{-1e300, -1e300, -1e300, -1e300};  // torque mode: when each leg last joined the stance (long before the walk: fully loaded)
  std::array<bool, 4> constrained_{true, true, true, true};  // torque mode: stance rows last tick
  Eigen::Vector3d swing_offset_ = Eigen::Vector3d::Zero();  // measured − planned at lift-off
  std::vector<WalkSample> log_;
  std::vector<Eigen::VectorXd> torques_;  // per control tick, for the replay
  mutable bool replay_matches_ = false;
  std::vector<Eigen::Vector3d> pushes_applied_;  // per control tick, for the replay
};

}  // namespace legik::sim
