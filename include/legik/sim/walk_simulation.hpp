// A described legged robot walking in MuJoCo: the gait gives references and, at the control rate
// (500 Hz), one of two control modes turns them into motor torques while MuJoCo steps the physics
// (1 ms):
//  - Servo (the paper's setup): the LocomotionController gives q̇_r, integrated into desired
//    joint positions, and joint PD servos τ = K(q_d − q) + B(q̇_d − q̇) drive the motors.
//  - Torque: the LocomotionTorqueController solves the same tasks at the acceleration level from
//    the measured state (q, v) and gives τ by contact-consistent inverse dynamics; τ (plus an
//    optional joint damping around the planned velocity) drives the motors directly.
// Torques are clamped to the limits. Contact switches follow the gait, a touch-down being
// confirmed by the foot's contact force. The settling before the gait uses the servos in both
// modes (the standing posture is a joint-space target). Commands (a timeline, a goal, or
// setCommand() from a program) steer it. Deterministic.
#pragma once

#include <limits>
#include <memory>
#include <vector>

#include "legik/control/knee_singularity_guard.hpp"
#include "legik/ik/joint_bounds.hpp"
#include "legik/locomotion/gait.hpp"
#include "legik/locomotion/locomotion_controller.hpp"
#include "legik/locomotion/locomotion_torque_controller.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/mujoco_robot.hpp"
#include "legik/sim/walk_log.hpp"
#include "legik/sim/walk_settings.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::sim {

// Each leg's foot in the robot's heading frame relative to its COG, at the description's stance
// pose: what the gait presets lay their patterns out by.
std::vector<Eigen::Vector2d> stanceFootprint(const RobotDescription& robot, const Model& model);

// The gait pattern a walk with `settings` uses for `robot` (model = robot.buildModel()).
GaitPattern gaitPatternFor(const RobotDescription& robot, const Model& model, const WalkSettings& settings);

class WalkSimulation {
 public:
  // Throws InvalidArgument (one line) on bad settings, an impossible gait or a bad robot.
  WalkSimulation(const RobotDescription& robot, const WalkSettings& settings);
  ~WalkSimulation();

  // Settles, then walks to the end (or until the robot falls). Returns the metrics.
  WalkMetrics run();
  // Stepwise use (e.g. rendering, a viewer): settle() once, then tick() until it returns false;
  // metrics() after.
  void settle();
  bool tick();
  WalkMetrics metrics() const;

  // Steers the walk from a program (a viewer, Python): the command (body frame) from now on,
  // blended in by the gait; before settle() it is the first command. Never throws: non-finite
  // commands are ignored and commands beyond the gait's limits scaled, both counted in the
  // metrics. Makes the walk open-ended if it was not commanded: it then lasts until
  // setEndTime() (default: +∞, until stop()) or a fall.
  void setCommand(const VelocityCommand& command);
  // Ends the walk at gait time t (≥ now).
  void setEndTime(double t) { end_time_ = t; }
  double endTime() const { return end_time_; }
  // Pushes the base from a program (a viewer's key): `force` (world, N) at the base's centre of
  // mass over the next `duration` s of gait time, added to the settings' pushes as one of them
  // would be (and logged for the replay alike). One at a time: a new push replaces one under way.
  // Allocation-free; never throws: a non-finite force or duration is ignored.
  void push(const Eigen::Vector3d& force, double duration);
  // Empties the log (and the replay's torques and pushes) keeping its memory, so that an
  // open-ended walk (a viewer's) runs for hours in bounded memory. Allocation-free. The log,
  // metrics() and the replay then cover only the ticks since; replayTorques() refuses once called.
  void forgetLog();

  const std::vector<WalkSample>& log() const { return log_; }
  const Model& model() const { return model_; }
  const RobotDescription& robot() const { return robot_; }
  const WalkSettings& settings() const { return settings_; }
  MujocoRobot& mujoco() { return *mujoco_; }
  const MujocoRobot& mujoco() const { return *mujoco_; }
  const Gait& gait() const { return *gait_; }
  bool settled() const { return gait_ != nullptr; }
  int legCount() const { return legs_; }
  // The ground MuJoCo simulates (the planner's map plus the map error; empty: the flat floor).
  const HeightMap& physicsTerrain() const { return physics_terrain_; }
  double time() const { return t_; }
  // Servo mode: the joint command q* the servos track (the solve's q̇ integrated), n.
  const Eigen::VectorXd& commandedJoints() const { return q_desired_; }
  bool fallen() const;
  // The goal law (when the walk has a goal).
  const GoalController* goal() const { return goal_ ? &*goal_ : nullptr; }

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
  void loadShares(const LocomotionReferences& refs);
  // The commands of this tick: the timeline's entry, or the goal law's (every 0.1 s).
  void steer();
  // The references of this tick from the gait, with the touch-downs the forces confirm.
  void references(const GaitPhase& phase, LocomotionReferences& refs);
  // torque_ clamped into the limits to the motors, the pushes, the physics substeps.
  void send(WalkSample* sample);
  void record(const LocomotionReferences& refs, const BalanceResult& result, WalkSample& s);
  void applyPushes(bool walking);
  void terrainMetrics(WalkMetrics& m) const;

  RobotDescription robot_;
  WalkSettings settings_;
  Model model_;
  int legs_ = 0;
  std::vector<int> feet_, knees_;
  std::vector<GroundContact> contacts_;  // each foot's: a point, or a flat sole's points
  std::unique_ptr<MujocoRobot> mujoco_;
  std::unique_ptr<LocomotionController> velocity_controller_;       // servo mode
  std::unique_ptr<LocomotionTorqueController> torque_controller_;  // torque mode
  std::unique_ptr<KneeSingularityGuard> knee_guard_;               // torque mode, legs with knees
  LocomotionController* controller_ = nullptr;  // the tasks of either: kinematics, feet, COG
  GaitSettings gait_settings_;                  // the walk's gait, its pattern made for the robot
  std::unique_ptr<Gait> gait_;
  std::optional<GoalController> goal_;
  std::optional<VelocityCommand> pending_command_;  // setCommand() before settle()
  bool program_steered_ = false;
  Configuration q_;
  Eigen::VectorXd v_, q_desired_, qdot_desired_, torque_, torque_limit_, forces_;
  JointLimits urdf_limits_;                       // the model's (the stops of the log's stop_depth)
  JointLimits joint_limits_;                      // the limits the solve holds (joint_limits, knee_branch)
  bool hold_joint_limits_ = false;
  Eigen::VectorXd joint_lower_, joint_upper_;     // this tick's bounds on q̇ (servo) or a (torque)
  JointServoGains servo_gains_;  // the description's servo per joint (ServoSettings::perJoint)
  // Torque mode: each joint's armature beyond the one the torque controller adds to all (the
  // revolute joints'): nonzero on prismatic joints with an armature of their own.
  Eigen::VectorXd extra_armature_;
  bool has_extra_armature_ = false;
  // Servo feed-forward: its torques (zero when off and while settling) and workspace.
  Eigen::VectorXd feedforward_, ff_h_, ff_a_;
  Eigen::MatrixXd ff_M_;
  std::unique_ptr<Data> ff_data_;
  std::unique_ptr<ContactConsistentTorques> ff_solver_;
  int substeps_ = 2;
  double t_ = 0.0, end_time_ = 0.0, cog_height_ = 0.0, nominal_height_ = 0.0;
  HeightMap physics_terrain_;
  // Touch-downs: a swing that met the ground before its end (latched until its swing phase
  // ends), one that ended without contact (descending until it finds the ground), and the
  // measured offset of each swing's start, blended out over the swing.
  int early_touchdowns_ = 0;
  LegSet early_, late_, previous_swing_;
  // swing_end_: each swinging leg's planned position on its last swing tick (where a late foot
  // goes on descending from).
  PerLeg<Eigen::Vector3d> late_start_{}, late_target_{}, swing_offset_{}, swing_end_{};
  PerLeg<double> late_since_{};
  long ticks_ = 0;
  long ticks_since_torque_start_ = 0;
  // Torque mode: when each leg last joined the stance (long before the walk: fully loaded), the
  // stance rows last tick, and this tick's shares.
  PerLeg<double> touchdown_time_{};
  LegSet constrained_;
  PerLeg<double> shares_{};
  double goal_next_update_ = -1e300;
  const TimedCommand* timeline_entry_ = nullptr;
  std::vector<WalkSample> log_;
  std::vector<Eigen::VectorXd> torques_;  // per control tick, for the replay
  mutable bool replay_matches_ = false;
  std::vector<Eigen::Vector3d> pushes_applied_;  // per control tick, for the replay
  Eigen::Vector3d program_push_ = Eigen::Vector3d::Zero();  // push(): its force, until program_push_end_
  double program_push_end_ = -std::numeric_limits<double>::infinity();
  bool log_forgotten_ = false;
  double wall_time_ = 0.0;
  double goal_reached_time_ = std::numeric_limits<double>::quiet_NaN();
  double standing_since_ = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace legik::sim
