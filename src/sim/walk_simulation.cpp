#include "legik/sim/walk_simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "legik/error.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/locomotion/support_polygon.hpp"
#include "legik/sim/leg_reach.hpp"
#include "legik/terrain/boards.hpp"

namespace legik::sim {

namespace {
// A late foot moves from where its swing left it to its planned foothold in this time.
constexpr double kLateBlend = 0.1;  // s
// ... when it is within this (xy) of it: one farther was not carried there by its swing (method
// 2's literal reading leaves feet centimetres short) and descends from where it is.
constexpr double kLateFromFootholdWithin = 0.01;  // m

// The part of a swing (from this fraction of it on) in which a ground contact counts as its
// touch-down: torque mode on flat ground, and on terrain (where maps and edges make it likelier).
constexpr double kEarlyTouchdownProgress = 0.75;
constexpr double kEarlyTouchdownOnTerrain = 0.5;
// s between the goal law's commands (each re-plans the pending footholds).
constexpr double kGoalUpdatePeriod = 0.1;
// s the robot stands, its goal reached, before a goal walk ends.
constexpr double kGoalSettle = 1.0;

Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

void setBaseForce(mjData* d, int base_body, const Eigen::Vector3d& force) {
  mjtNum* f = d->xfrc_applied + 6 * base_body;
  for (int k = 0; k < 3; ++k) {
    f[k] = force[k];
    f[3 + k] = 0.0;  // MuJoCo applies it at the body's centre of mass: no torque
  }
}

}  // namespace

std::vector<Eigen::Vector2d> stanceFootprint(const RobotDescription& robot, const Model& model) {
  Configuration q = Configuration::neutral(model);
  q.joints = robot.stanceJoints(model);
  Data data(model);
  forwardKinematics(model, data, q);
  centerOfGravity(model, data);
  std::vector<Eigen::Vector2d> out;
  for (int f : robot.footFrames(model)) out.push_back(data.frame_position[f].head<2>() - data.cog.head<2>());
  return out;
}

GaitPattern gaitPatternFor(const RobotDescription& robot, const Model& model, const WalkSettings& settings) {
  const std::vector<Eigen::Vector2d> footprint = stanceFootprint(robot, model);
  GaitChoice choice = settings.pattern;
  if (!choice.order.empty() && choice.order.size() != footprint.size())
    throw InvalidArgument(robot.source + ": the swing order has " + std::to_string(choice.order.size()) + " legs, the robot " +
                          std::to_string(footprint.size()));
  return makeGaitPattern(choice, footprint, settings.cog_plan == CogPlan::Zmp);
}

WalkSimulation::WalkSimulation(const RobotDescription& robot, const WalkSettings& settings)
    : robot_(robot), settings_(settings), model_(robot.buildModel()) {
  settings_.validate();
  legs_ = static_cast<int>(robot_.legs.size());
  if (legs_ < 1 || legs_ > kMaxLegs)
    throw InvalidArgument(robot_.source + ": a walk needs 1 to " + std::to_string(kMaxLegs) + " legs, the robot has " +
                          std::to_string(legs_));
  feet_ = robot_.footFrames(model_);
  contacts_ = robot_.groundContacts();
  for (const LegDescription& leg : robot_.legs) knees_.push_back(leg.knee_joint.empty() ? -1 : model_.jointIndex(leg.knee_joint));

  // The gait, made for this robot's legs.
  gait_settings_ = settings_.gait;
  gait_settings_.pattern = gaitPatternFor(robot_, model_, settings_);
  if (settings_.commanded()) gait_settings_.cycles = 0;  // open-ended: the commands decide
  {
    // The dynamic plan's cart-table height is measured after settling (below): checked as dynamic.
    GaitSettings checked = gait_settings_;
    if (settings_.cog_plan == CogPlan::Zmp && checked.zmp_height == 0.0) checked.zmp_height = kZmpHeightToBeMeasured;
    legik::validate(checked);
  }
  // A swing the control rate cannot resolve is not tracked, it is skipped: the quintic swing
  // spline needs a handful of ticks to be followed at all; 10 is the least we accept.
  constexpr double min_swing_ticks = 10.0;
  double shortest = std::numeric_limits<double>::infinity();
  for (int leg = 0; leg < legs_; ++leg)
    if (gait_settings_.pattern.swing[leg] > 0.0) shortest = std::min(shortest, gait_settings_.pattern.swingDuration(leg));
  if (std::isfinite(shortest) && !(shortest * settings_.control_rate >= min_swing_ticks)) {
    char m[256];
    std::snprintf(m, sizeof m,
                  "walk: a period of %g s gives swings of %g control ticks at %g Hz; a swing needs at least %g "
                  "(a period >= %g s)",
                  gait_settings_.pattern.period, shortest * settings_.control_rate, settings_.control_rate,
                  min_swing_ticks, gait_settings_.pattern.period * min_swing_ticks / (shortest * settings_.control_rate));
    throw InvalidArgument(m);
  }
  requireSwingWithinReach(robot_, model_, gait_settings_.stride, gait_settings_.lift_height);  // the CLI checks it earlier
  if (!std::isfinite(gait_settings_.max_step))
    gait_settings_.max_step = std::max(maxStride(robot_, model_, gait_settings_.lift_height), gait_settings_.stride);

  SceneOptions scene;
  scene.timestep = settings_.physics_dt;
  scene.floor_friction = settings_.floor_friction;
  if (settings_.terrain)
    physics_terrain_ = settings_.map_error > 0 ? withBumps(*settings_.terrain, settings_.map_error, settings_.map_error_seed)
                                               : *settings_.terrain;
  scene.terrain = &physics_terrain_;
  mujoco_ = std::make_unique<MujocoRobot>(model_, robot_, generateMjcf(model_, robot_, scene));
  if (!physics_terrain_.empty()) mujoco_->fillHeightField(physics_terrain_);
  if (settings_.control == ControlMode::Servo) {
    velocity_controller_ =
        std::make_unique<LocomotionController>(model_, feet_, contacts_, settings_.controller, settings_.gains);
    controller_ = velocity_controller_.get();
  } else {
    TorqueControlSettings torque;
    torque.controller = settings_.controller;
    torque.gains = settings_.torque_gains;
    torque.friction = settings_.floor_friction >= 0 ? settings_.floor_friction : robot_.friction;
    torque.force_cone = settings_.torque_force_cone;
    // The scene's rotor inertia (generateMjcf): the controller adds one armature to every joint,
    // the revolute joints'; the prismatic joints' own, when it differs, is added in driveTorques.
    torque.joint_armature = robot_.servo.armature;
    torque.torque_limits = robot_.torqueLimits(model_);
    torque_controller_ = std::make_unique<LocomotionTorqueController>(model_, feet_, contacts_, torque);
    controller_ = &torque_controller_->tasks();
    // The barrier needs every leg's knee (a description may name none); the branch to keep is
    // the stance posture's.
    if (settings_.torque_knee_guard.margin > 0 && std::all_of(knees_.begin(), knees_.end(), [](int k) { return k >= 0; }))
      knee_guard_ = std::make_unique<KneeSingularityGuard>(model_, knees_, feet_, robot_.stanceJoints(model_),
                                                           settings_.torque_knee_guard);
  }
  if (settings_.rolling_contact) controller_->setContactRadius(robot_.foot_radius);
  if (!settings_.goal.empty()) {
    GoalSettings g = settings_.goal_settings;
    const double period = gait_settings_.pattern.period;
    // The walk's own pace (its stride per period), not the reach's limit (max_step): at the 1.2 s
    // crawl the reach allows 0.12 m/s, which its balance does not (it fell within 2.3 s).
    if (g.max_speed == 0.0) g.max_speed = gait_settings_.stride / period;
    if (g.max_yaw_rate == 0.0) {
      // The turn whose farthest foothold moves one stride per cycle.
      double farthest = 0.0;
      for (const Eigen::Vector2d& r : stanceFootprint(robot_, model_)) farthest = std::max(farthest, r.norm());
      g.max_yaw_rate = 2.0 * std::asin(std::min(1.0, 0.5 * gait_settings_.stride / std::max(farthest, 1e-9))) / period;
    }
    goal_.emplace(settings_.goal, g);
  }
  substeps_ = static_cast<int>(std::lround(1.0 / (settings_.control_rate * settings_.physics_dt)));
  q_ = Configuration::neutral(model_);
  const int n = model_.jointCount();
  servo_gains_ = robot_.servo.perJoint(model_);
  extra_armature_ = servo_gains_.armature.array() - robot_.servo.armature;
  has_extra_armature_ = (extra_armature_.array() != 0.0).any();
  v_ = Eigen::VectorXd::Zero(model_.velocityCount());
  q_desired_ = robot_.stanceJoints(model_);
  qdot_desired_ = Eigen::VectorXd::Zero(n);
  torque_ = Eigen::VectorXd::Zero(n);
  torque_limit_ = robot_.torqueLimits(model_);
  urdf_limits_ = JointLimits::of(model_);
  joint_limits_ = urdf_limits_;
  const double inf = std::numeric_limits<double>::infinity();
  if (settings_.joint_limits == JointLimitMode::Off) {
    joint_limits_.lower.setConstant(-inf);
    joint_limits_.upper.setConstant(inf);
  }
  if (settings_.joint_limits != JointLimitMode::PositionAndVelocity) joint_limits_.velocity.setConstant(inf);
  if (settings_.knee_branch > 0) {
    if (!std::all_of(knees_.begin(), knees_.end(), [](int k) { return k >= 0; }))
      throw InvalidArgument("walk: a knee branch limit needs every leg's knee_joint in " + robot_.source);
    KneeGuardSettings branch;
    branch.margin = settings_.knee_branch;
    KneeSingularityGuard(model_, knees_, feet_, robot_.stanceJoints(model_), branch)
        .narrowToBranches(settings_.knee_branch, robot_.stanceJoints(model_), joint_limits_);
  }
  hold_joint_limits_ = settings_.joint_limits != JointLimitMode::Off || settings_.knee_branch > 0;
  joint_lower_ = Eigen::VectorXd::Zero(n);
  joint_upper_ = Eigen::VectorXd::Zero(n);
  forces_ = Eigen::VectorXd::Zero(legs_);
  feedforward_ = Eigen::VectorXd::Zero(n);
  shares_.fill(1.0);
  touchdown_time_.fill(-1e300);
  constrained_ = LegSet::all(legs_);
  if (settings_.control == ControlMode::Servo && settings_.servo_feedforward != ServoFeedforward::None) {
    const int nv = model_.velocityCount();
    ff_h_ = Eigen::VectorXd::Zero(nv);
    ff_a_ = Eigen::VectorXd::Zero(nv);
    ff_M_ = Eigen::MatrixXd::Zero(nv, nv);
    ff_data_ = std::make_unique<Data>(model_);
    ff_solver_ = std::make_unique<ContactConsistentTorques>(n, velocity_controller_->contactPointCapacity());
  }
}

WalkSimulation::~WalkSimulation() = default;

void WalkSimulation::computeFeedforward(const Eigen::VectorXd& qdot_command) {
  const int n = model_.jointCount();
  mujoco_->readVelocity(v_);
  ff_a_.setZero();
  if (settings_.servo_feedforward == ServoFeedforward::Dynamics)
    ff_a_.head(n) = (qdot_command - qdot_desired_) * settings_.control_rate;
  massMatrix(model_, *ff_data_, q_, ff_M_);
  ff_M_.diagonal().head(n) += servo_gains_.armature;  // the scene's rotor inertia
  nonlinearEffects(model_, *ff_data_, q_, v_, ff_h_);
  // Mistry et al. 2010 (SPEC §10): the torques of M a + h in the contact-free directions of
  // the stance feet this tick's solve held.
  feedforward_ = ff_solver_->solve(ff_M_, ff_h_, velocity_controller_->contactPointJacobian(), ff_a_).tau;
}

void WalkSimulation::servo(const Eigen::VectorXd& q_desired, const Eigen::VectorXd& qdot_desired, WalkSample* sample) {
  const int n = model_.jointCount();
  mujoco_->readConfiguration(q_);
  mujoco_->readVelocity(v_);
  torque_ = feedforward_ + servo_gains_.kp.cwiseProduct(q_desired - q_.joints) +
            servo_gains_.kd.cwiseProduct(qdot_desired - v_.head(n));
  send(sample);
}

void WalkSimulation::driveTorques(const ContactTorques& solution, WalkSample& sample) {
  const int n = model_.jointCount();
  const double dt = 1.0 / settings_.control_rate;
  // τ from the inverse dynamics, plus a damping of the joints' deviation from the velocity the
  // previous solve planned for now (q̇ + a dt then): it acts only on what the model missed.
  torque_ = solution.tau;
  // The armature the controller's M lacks (ΔA, diagonal on the joints' rows): M a + h = Sᵀτ + J_cᵀf
  // with M + ΔA holds for the same a and f and τ + ΔA a, the base rows having no ΔA.
  if (has_extra_armature_) torque_ += extra_armature_.cwiseProduct(torque_controller_->acceleration().head(n));
  // The knees' barrier (KneeSingularityGuard): inside its margin from the straight leg a knee
  // is pushed back to its branch; elsewhere nothing is added.
  if (knee_guard_) knee_guard_->addTorques(q_.joints, v_.head(n), torque_);
  if (ticks_since_torque_start_++ > 0) torque_ += settings_.torque_joint_damping * (qdot_desired_ - v_.head(n));
  qdot_desired_ = v_.head(n) + dt * torque_controller_->acceleration().head(n);
  send(&sample);
}

void WalkSimulation::loadShares(const LocomotionReferences& refs) {
  // A foot that lands takes no load at once (MuJoCo's contact builds its force over its ~5 ms
  // time constant while the controller's torques would assume it all within the 2 ms tick), and
  // a foot that lifts has been unloaded first: shares go 0 → 1 and 1 → 0 by a minimum-jerk
  // profile, so the planned forces and the torques change smoothly across every contact switch.
  // A foot is unloaded only while every other foot is down (the crawl's shift), at most over a
  // third of that time; with no fully loaded foot left (a trot's pairs) the load moves at once.
  const GaitPattern& p = gait_settings_.pattern;
  double first = 1.0;
  for (int leg = 0; leg < legs_; ++leg) first = std::min(first, p.lift_off[leg]);
  const double transit = first * p.period;
  const double ramp = transit > 0.0 ? std::min(settings_.torque_load_ramp, transit / 3.0) : settings_.torque_load_ramp;
  const bool all_down = refs.stance == LegSet::all(legs_);
  double loaded = 0.0;
  for (int leg = 0; leg < legs_; ++leg) {
    const bool constrained = refs.stance.contains(leg) && !refs.swing.contains(leg);
    if (constrained && !constrained_.contains(leg)) touchdown_time_[leg] = t_;
    constrained_.set(leg, constrained);
    shares_[leg] = 1.0;
    if (!constrained) continue;
    double s = std::clamp((t_ - touchdown_time_[leg]) / ramp, 0.0, 1.0);
    if (all_down) {
      // Its next lift-off, if it comes before any other leg lifts.
      double next = std::numeric_limits<double>::infinity();
      for (int i = 0; i < gait_->stepCount(); ++i) {
        const PlannedStep& step = gait_->step(i);
        if (step.lift_off > t_) {
          if (step.leg == leg) next = step.lift_off;
          break;
        }
      }
      s = std::min(s, std::clamp((next - t_) / ramp, 0.0, 1.0));
    }
    shares_[leg] = std::clamp(minimumJerk(s).value, 0.0, 1.0);  // the polynomial rounds past 1
    loaded = std::max(loaded, shares_[leg]);
  }
  if (loaded < 1.0)
    for (int leg = 0; leg < legs_; ++leg) shares_[leg] = 1.0;
}

void WalkSimulation::send(WalkSample* sample) {
  const int n = model_.jointCount();
  bool saturated = false;
  for (int j = 0; j < n; ++j) {
    if (std::abs(torque_[j]) >= torque_limit_[j]) saturated = true;
    torque_[j] = std::clamp(torque_[j], -torque_limit_[j], torque_limit_[j]);
  }
  mujoco_->setTorques(torque_);
  applyPushes(sample != nullptr);
  torques_.push_back(torque_);
  for (int k = 0; k < substeps_; ++k) mj_step(mujoco_->mjModelPtr(), mujoco_->mjDataPtr());
  if (sample) {
    sample->torque = torque_;
    sample->saturated = saturated;
  }
}

void WalkSimulation::setCommand(const VelocityCommand& command) {
  program_steered_ = true;
  if (!gait_) {
    pending_command_ = command;
    return;
  }
  gait_->setCommand(command);
}

void WalkSimulation::push(const Eigen::Vector3d& force, double duration) {
  if (!force.allFinite() || !std::isfinite(duration) || duration < 0.0) return;
  program_push_ = force;
  program_push_end_ = t_ + duration;
}

void WalkSimulation::forgetLog() {
  log_.clear();
  torques_.clear();
  pushes_applied_.clear();
  log_forgotten_ = true;
}

void WalkSimulation::settle() {
  mjModel* m = mujoco_->mjModelPtr();
  mjData* d = mujoco_->mjDataPtr();
  mj_resetDataKeyframe(m, d, 0);
  mj_forward(m, d);
  nominal_height_ = d->qpos[2];
  const int ticks = static_cast<int>(std::lround(settings_.settle_time * settings_.control_rate));
  for (int i = 0; i < ticks; ++i) servo(q_desired_, qdot_desired_, nullptr);
  mujoco_->readConfiguration(q_);
  controller_->setConfiguration(q_);
  FootPositions feet;
  for (int leg = 0; leg < legs_; ++leg) feet.push_back(controller_->footPosition(leg));
  GaitSettings gait = gait_settings_;
  gait.soles = soleOutlines(contacts_);
  if (settings_.cog_plan == CogPlan::Zmp && gait.zmp_height == 0.0) {
    // The cart-table height: the COG above the floor under the feet (foot centres − radius).
    double floor = 0.0;
    for (const Eigen::Vector3d& f : feet) floor += f.z() / legs_;
    gait.zmp_height = controller_->cog().z() - (floor - robot_.foot_radius);
  }
  // A program steering the walk makes it open-ended.
  if (program_steered_) gait.cycles = 0;
  const PlanarPose start{controller_->cog().head<2>(), rollPitchYaw(q_.base_orientation).z()};
  if (settings_.terrain) {
    GaitTerrain terrain;
    terrain.map = *settings_.terrain;
    terrain.swing.clearance = settings_.terrain_clearance;
    terrain.swing.foot_radius = robot_.foot_radius;
    terrain.step_down.enabled = settings_.control == ControlMode::Servo;  // why: StepDownRules
    gait_ = std::make_unique<Gait>(gait, feet, start, &terrain);
  } else {
    gait_ = std::make_unique<Gait>(gait, feet, start);
  }
  gait_settings_ = gait;
  // The first command, before the walk (at once, no blend): the timeline's at t ≤ 0, the
  // program's, or the goal law's; none: standing until the first comes.
  if (settings_.commanded() || program_steered_) gait_->setCommand({0.0, 0.0, 0.0});
  if (pending_command_) gait_->setCommand(*pending_command_);
  steer();
  cog_height_ = controller_->cog().z();
  const double period = gait.pattern.period;
  if (program_steered_ && !settings_.commanded()) end_time_ = std::numeric_limits<double>::infinity();
  else if (settings_.duration > 0.0) end_time_ = settings_.duration;
  else if (!settings_.commands.empty()) end_time_ = settings_.commands.lastTime() + settings_.gait.cycles * period;
  else if (goal_) {
    // Long enough to walk there at the law's speeds, turn twice, and settle; it ends early once
    // the goal is reached and the robot has stood still for kGoalSettle.
    const GoalSettings& g = goal_->settings();
    const double d = goal_->distance(start) + 0.5 * static_cast<double>(settings_.goal.size() - 1);
    end_time_ = 3.0 * (d / g.max_speed + 2.0 * std::numbers::pi / g.max_yaw_rate) + 4.0 * period;
  } else {
    end_time_ = gait_->endTime() + 0.5;
  }
  t_ = gait_->startTime();  // 0, or the dynamic COG plan's lead-in before the first cycle
  const double span = std::isfinite(end_time_) ? end_time_ - t_ + 1 : 60.0;
  log_.reserve(static_cast<size_t>(span * settings_.control_rate));
  torques_.reserve(torques_.size() + log_.capacity());
  pushes_applied_.reserve(torques_.capacity());
}

void WalkSimulation::applyPushes(bool walking) {
  // The force acts over the control period that starts at t_ (held for its physics substeps);
  // logged per tick so that the physics-floor replay applies it too.
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  if (walking)
    for (const Push& push : settings_.pushes)
      if (t_ >= push.start && t_ < push.start + push.duration) force += push.force;
  if (walking && t_ < program_push_end_) force += program_push_;
  setBaseForce(mujoco_->mjDataPtr(), mujoco_->baseBody(), force);
  pushes_applied_.push_back(force);
}

bool WalkSimulation::fallen() const {
  return hasFallen(q_.base_position.z(), rollPitchYaw(q_.base_orientation), nominal_height_);
}

void WalkSimulation::steer() {
  if (!settings_.commands.empty()) {
    const TimedCommand* entry = settings_.commands.at(t_);
    if (entry && entry != timeline_entry_) gait_->setCommand(entry->command);
    timeline_entry_ = entry;
  } else if (goal_ && t_ >= goal_next_update_) {
    goal_next_update_ = t_ + kGoalUpdatePeriod;
    const PlanarPose pose{controller_->cog().head<2>(), rollPitchYaw(q_.base_orientation).z()};
    gait_->setCommand(goal_->command(pose));
    if (goal_->reached() && std::isnan(goal_reached_time_)) goal_reached_time_ = t_;
  }
}

void WalkSimulation::references(const GaitPhase& phase, LocomotionReferences& refs) {
  refs.stance = phase.stance;
  refs.swing = phase.swinging;
  for (int leg = 0; leg < legs_; ++leg)
    if (refs.swing.contains(leg)) refs.swing_targets[leg] = gait_->foot(leg, t_);
  // A flat foot swings level, facing the heading, and so lands.
  const Eigen::Matrix3d level = Eigen::AngleAxisd(gait_->heading().yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (int leg = 0; leg < legs_; ++leg)
    if (refs.swing.contains(leg) && contacts_[leg].flat()) refs.swing_orientations[leg] = level;
  // Where a swing that ends now was headed: the foothold it planned. (Once it has ended, the
  // gait's stance position is the measured foot, which for a foot still in the air is above it.)
  for (int leg = 0; leg < legs_; ++leg)
    if (refs.swing.contains(leg)) swing_end_[leg] = refs.swing_targets[leg].position;
  // Early touch-down: a swing foot that meets the ground before its swing ends has landed. It
  // stands from then on (latched until its swing phase ends, so it does not flip back while its
  // load is still small) instead of being pressed along the rest of its path through the ground.
  // On terrain from mid-swing on (a map too low, an edge); in torque mode on flat ground in the
  // last quarter (the spline is followed within millimetres, the ground is not; the load ramps in
  // from 0, loadShares). Servo mode on flat ground keeps the paper's schedule.
  const LegSet landed_early = early_;  // last tick's: a swing that just ended may have landed early
  early_ = early_ & phase.swinging;
  const double early_from = gait_->onTerrain() ? kEarlyTouchdownOnTerrain
                            : torque_controller_ ? kEarlyTouchdownProgress
                                                 : std::numeric_limits<double>::infinity();
  for (int leg = 0; leg < legs_; ++leg) {
    if (!refs.swing.contains(leg)) continue;
    if (!early_.contains(leg) && phase.progress[leg] >= early_from && forces_[leg] >= settings_.touchdown_force) {
      early_.insert(leg);
      ++early_touchdowns_;
    }
    if (early_.contains(leg)) {
      refs.stance.insert(leg);
      refs.swing.erase(leg);
    }
  }
  // A swing that ended without touching down: the leg stays unconstrained and keeps descending
  // slowly until its contact force confirms the touch-down, or until the next lift-off (of any
  // leg: the other legs must then hold the body without it).
  if ((phase.swinging.bits() & ~previous_swing_.bits()) != 0) late_ = LegSet();
  for (int leg = 0; leg < legs_; ++leg) {
    const bool ended = previous_swing_.contains(leg) && !phase.swinging.contains(leg);
    if (ended && !landed_early.contains(leg) && forces_[leg] < settings_.touchdown_force) {
      late_.insert(leg);
      // Towards the foothold its swing planned (swing_end_, not updated on the tick the swing
      // ended), from where the foot is, over kLateBlend s, when the tracking lag alone left it
      // short (the 1.2 s gap crawl's foot hung 8 mm above it and was still in the air at the
      // next lift-off when it descended from there).
      late_start_[leg] = controller_->footPosition(leg);
      const bool over_foothold = (late_start_[leg] - swing_end_[leg]).head<2>().norm() <= kLateFromFootholdWithin;
      late_target_[leg] = over_foothold ? swing_end_[leg] : late_start_[leg];
      late_since_[leg] = t_;
    }
    if (!late_.contains(leg)) continue;
    if (forces_[leg] >= settings_.touchdown_force) {
      late_.erase(leg);
      continue;
    }
    refs.stance.erase(leg);
    refs.swing.insert(leg);
    SplinePoint3d& s = refs.swing_targets[leg];
    const ScalarProfile blend = minimumJerk(std::min(1.0, (t_ - late_since_[leg]) / kLateBlend));
    const Eigen::Vector3d gap = late_target_[leg] - late_start_[leg];
    const double in_blend = t_ - late_since_[leg] < kLateBlend ? 1.0 : 0.0;
    s.position = late_start_[leg] + blend.value * gap -
                 Eigen::Vector3d::UnitZ() * settings_.touchdown_speed * (t_ - late_since_[leg]);
    s.velocity = in_blend * (blend.first / kLateBlend) * gap - settings_.touchdown_speed * Eigen::Vector3d::UnitZ();
    s.acceleration = in_blend * (blend.second / (kLateBlend * kLateBlend)) * gap;
  }
  // The swing spline starts at the planned foothold; the foot's sphere has rolled a little
  // since. Blending the measured offset out with a minimum-jerk profile makes the swing task
  // start exactly where the foot is, so (24) asks for no jump at the lift-off.
  for (int leg = 0; leg < legs_; ++leg) {
    if (!(phase.swinging.contains(leg) && refs.swing.contains(leg))) continue;
    SplinePoint3d& s = refs.swing_targets[leg];
    if (!previous_swing_.contains(leg)) swing_offset_[leg] = controller_->footPosition(leg) - s.position;
    const ScalarProfile blend = minimumJerk(phase.progress[leg]);
    const double duration = phase.swing_end[leg] - phase.swing_start[leg];
    s.position += (1.0 - blend.value) * swing_offset_[leg];
    s.velocity -= (blend.first / duration) * swing_offset_[leg];
    s.acceleration -= (blend.second / (duration * duration)) * swing_offset_[leg];
  }
  refs.cog = gait_->cog(t_);
  refs.cog_height = cog_height_;
  // The base follows the heading (the yaw the command integrates) and, on terrain, the ground
  // the feet stand on (height and pitch about the heading frame's y).
  const Gait::Heading heading = gait_->heading();
  double pitch = 0.0;
  if (gait_->onTerrain()) {
    refs.cog_height += gait_->cogHeightOffset(t_);
    pitch = gait_->basePitch(t_);
  }
  refs.base_orientation = (Eigen::AngleAxisd(heading.yaw, Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()))
                              .toRotationMatrix();
  refs.base_angular_velocity = heading.rate * Eigen::Vector3d::UnitZ();
  refs.base_angular_acceleration = heading.acceleration * Eigen::Vector3d::UnitZ();
}

bool WalkSimulation::tick() {
  if (!gait_) settle();
  if (t_ >= end_time_ || fallen()) return false;
  const double dt = 1.0 / settings_.control_rate;

  mujoco_->readConfiguration(q_);
  mujoco_->readVelocity(v_);
  if (torque_controller_) torque_controller_->setState(q_, v_);  // kinematics, drifts, M, h
  else controller_->setConfiguration(q_);
  steer();
  FootPositions feet;
  for (int leg = 0; leg < legs_; ++leg) feet.push_back(controller_->footPosition(leg));
  gait_->update(t_, feet, controller_->cogVelocityOf(v_).head<2>());
  const GaitPhase phase = gait_->phase(t_);
  mujoco_->footNormalForces(forces_);

  LocomotionReferences refs;
  references(phase, refs);
  const bool lift_off = (phase.swinging.bits() & ~previous_swing_.bits()) != 0;  // a leg left the ground
  previous_swing_ = phase.swinging;

  const bool distortion = settings_.distortion_every > 0 && ticks_++ % settings_.distortion_every == 0;
  controller_->setComputeDistortion(distortion);
  log_.emplace_back();
  WalkSample& s = log_.back();
  s.lift_off = lift_off;
  if (torque_controller_) {
    if (hold_joint_limits_) {
      // Accelerations from which every joint can still stop at its limit (joint_bounds.hpp).
      jointAccelerationBounds(joint_limits_, q_.joints, v_.head(model_.jointCount()), dt, settings_.joint_limit_brake,
                              joint_lower_, joint_upper_);
      controller_->setJointBounds(joint_lower_, joint_upper_);
    }
    const ContactTorques* solution;
    if (settings_.torque_load_ramp > 0) {
      loadShares(refs);
      solution = &torque_controller_->solve(refs, std::span<const double>(shares_.data(), legs_));
    } else {
      solution = &torque_controller_->solve(refs);
    }
    record(refs, controller_->result(), s);
    s.joint_qdot = v_.head(model_.jointCount());  // measured: the command is τ
    for (int leg = 0, k = 0; leg < legs_; ++leg) {
      s.planned_force[leg].setZero();
      if (refs.stance.contains(leg) && !refs.swing.contains(leg)) s.planned_force[leg] = solution->forces.segment<3>(3 * k++);
    }
    s.forces_feasible = solution->all_pushing && solution->all_in_cone;
    s.cone_usage = solution->cone_usage;
    s.cone_fallback = solution->cone_fallback;
    driveTorques(*solution, s);
  } else {
    if (hold_joint_limits_) {
      // The rates that keep the integrated command q* inside the joints' ranges (joint_bounds.hpp).
      jointVelocityBounds(joint_limits_, q_desired_, dt, joint_lower_, joint_upper_);
      controller_->setJointBounds(joint_lower_, joint_upper_);
    }
    const BalanceResult& result = controller_->solve(refs);
    if (ff_solver_) computeFeedforward(result.joint_qdot);
    q_desired_ += dt * result.joint_qdot;
    qdot_desired_ = result.joint_qdot;
    record(refs, result, s);
    servo(q_desired_, qdot_desired_, &s);
  }
  t_ += dt;
  // A goal walk ends once the goal is reached and the robot has stood still for a while.
  if (goal_) {
    const bool standing = goal_->reached() && !gait_->phase(t_).walking;
    if (!standing) standing_since_ = std::numeric_limits<double>::quiet_NaN();
    else if (std::isnan(standing_since_)) standing_since_ = t_;
    if (standing && t_ - standing_since_ >= kGoalSettle) end_time_ = std::min(end_time_, t_);
  }
  return true;
}

void WalkSimulation::record(const LocomotionReferences& refs, const BalanceResult& result, WalkSample& s) {
  s.t = t_;
  s.cog = controller_->cog();
  s.cog_desired << refs.cog.position, refs.cog_height;
  s.zmp_reference = gait_->zmpReference(t_).position;
  s.stance = LegSet();
  s.swing = refs.swing;
  s.swing_leg = -1;
  for (int leg = 0; leg < legs_; ++leg) {
    s.foot[leg] = controller_->footPosition(leg);
    s.foot_desired[leg] = refs.swing.contains(leg) ? refs.swing_targets[leg].position : gait_->foot(leg, t_).position;
    s.stance.set(leg, refs.stance.contains(leg) && !refs.swing.contains(leg));
    s.contact_force[leg] = forces_[leg];
    s.contact_velocity[leg] = controller_->contactVelocityOf(leg, v_);
    if (s.swing_leg < 0 && refs.swing.contains(leg)) s.swing_leg = leg;
  }
  s.joint_qdot = result.joint_qdot;
  s.joints_held = result.saturated_joints;
  s.stop_depth = 0.0;
  for (int j = 0; j < model_.jointCount(); ++j)
    s.stop_depth = std::max({s.stop_depth, q_.joints[j] - urdf_limits_.upper[j], urdf_limits_.lower[j] - q_.joints[j]});
  s.sigma_min_A = result.sigma_min_A;
  s.sigma_min_B = result.sigma_min_B;
  s.lambda = result.lambda;
  s.constraint_residual = result.constraint_residual;
  const bool measured = refs.swing.empty() || controller_->distortionComputed();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.norm_E2 = measured ? controller_->distortion().norm_E2 : nan;
  s.norm_E3 = measured ? controller_->distortion().norm_E3 : nan;
  if (!refs.swing.empty()) {
    FootPositions feet;
    for (int leg = 0; leg < legs_; ++leg) feet.push_back(s.foot[leg]);
    s.stability_margin =
        SupportPolygon::ofFeet(feet, s.stance, gait_settings_.soles, rollPitchYaw(q_.base_orientation).z()).margin(s.cog.head<2>());
  }
  s.base_position = q_.base_position;
  s.base_rpy = rollPitchYaw(q_.base_orientation);
  // The base's twist in its heading frame, the command and the heading reference.
  const int n = model_.jointCount();
  const double c = std::cos(s.base_rpy.z()), sn = std::sin(s.base_rpy.z());
  const Eigen::Vector3d v = v_.segment<3>(n);
  s.base_twist << c * v.x() + sn * v.y(), -sn * v.x() + c * v.y(), v_[n + 5];
  s.command_target = gait_->commandTarget().vector();
  s.command = gait_->command().vector();
  s.heading_reference = gait_->heading().yaw;
}

WalkMetrics WalkSimulation::metrics() const {
  const int method = settings_.controller.method == BalanceMethod::Method1 ? 1
                   : settings_.controller.method == BalanceMethod::Method2 ? 2 : 3;
  WalkMetrics metrics = computeMetrics(log_, legs_, knees_, method, settings_.touchdown_force,
                                       gait_ ? gait_->headingFrame().filter().blendTime() : 0.0,
                                       gait_settings_.pattern.period);
  if (gait_) {
    const GaitDegradation& degraded = gait_->degradation();
    metrics.gait_reduced_margins = degraded.reduced_margins;
    metrics.gait_rejected_measurements = degraded.rejected_measurements;
    metrics.gait_smallest_margin = degraded.smallest_margin;
    metrics.clamped_commands = degraded.clamped_commands;
    metrics.deferred_commands = degraded.deferred_commands;
    metrics.smallest_command_scale = degraded.smallest_command_scale;
    metrics.foothold_fallbacks = degraded.foothold_fallbacks;
  }
  for (const LegDescription& leg : robot_.legs) {
    metrics.leg_names.push_back(leg.name);
    metrics.knee_joints.push_back(leg.knee_joint);
  }
  metrics.controller = toString(settings_.controller.method);
  metrics.control = toString(settings_.control);
  metrics.gait = gait_settings_.pattern.name;
  metrics.lambda = method == 1 ? 0.0 : settings_.controller.lambda;
  metrics.fell = fallen() || metrics.fell;
  if (metrics.fell) {
    char end[48];
    std::snprintf(end, sizeof end, "fell at t = %.2f s", t_);
    metrics.end = end;
  }
  metrics.planned_distance = settings_.commanded() || program_steered_ ? 0.0 : gait_settings_.cycles * gait_settings_.stride;
  if (goal_ && !log_.empty()) {
    const PlanarPose end{log_.back().cog.head<2>(), log_.back().base_rpy.z()};
    metrics.goal_distance = goal_->distance(end);
    metrics.goal_heading_error = goal_->headingError(end);
    metrics.goal_reached_time = goal_reached_time_;
  }
  if (gait_ && gait_->onTerrain()) terrainMetrics(metrics);
  metrics.early_touchdowns = early_touchdowns_;
  metrics.physics_warnings = mujoco_->warningCount();
  metrics.wall_time = wall_time_;
  metrics.real_time_factor = wall_time_ > 0 ? (settings_.settle_time + t_) / wall_time_ : 0.0;
  return metrics;
}

WalkMetrics WalkSimulation::run() {
  const auto start = std::chrono::steady_clock::now();
  settle();
  while (tick()) {
  }
  wall_time_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return metrics();
}

void WalkSimulation::terrainMetrics(WalkMetrics& m) const {
  // Swing samples more than this far (xy) from their swing's lift-off and touch-down points:
  // nearer, the foot is leaving or reaching the ground, and its clearance is ~0 by design.
  constexpr double kNearFoothold = 0.02;
  const double r = robot_.foot_radius;
  double actual = std::numeric_limits<double>::infinity(), planned = actual;
  for (int leg = 0; leg < legs_; ++leg) {
    for (size_t a = 0; a < log_.size();) {
      if (!log_[a].swing.contains(leg)) {
        ++a;
        continue;
      }
      size_t b = a + 1;
      while (b < log_.size() && log_[b].swing.contains(leg)) ++b;
      const Eigen::Vector2d up = log_[a].foot[leg].head<2>(), down = log_[b - 1].foot[leg].head<2>();
      for (size_t k = a; k < b; ++k) {
        const Eigen::Vector3d& f = log_[k].foot[leg];
        if ((f.head<2>() - up).norm() > kNearFoothold && (f.head<2>() - down).norm() > kNearFoothold)
          actual = std::min(actual, footClearance(physics_terrain_, f, r));
        const Eigen::Vector3d& d = log_[k].foot_desired[leg];
        if ((d.head<2>() - up).norm() > kNearFoothold && (d.head<2>() - down).norm() > kNearFoothold)
          planned = std::min(planned, footClearance(physics_terrain_, d, r));
      }
      a = b;
    }
  }
  if (std::isfinite(actual)) m.min_swing_clearance = actual;
  if (std::isfinite(planned)) m.min_planned_swing_clearance = planned;
}

double WalkSimulation::replayTorques() const {
  if (log_forgotten_) throw std::logic_error("walk: replayTorques() after forgetLog(): the torques from the start are gone");
  const mjModel* m = mujoco_->mjModelPtr();
  mjData* d = mj_makeData(m);
  mj_resetDataKeyframe(m, d, 0);
  mj_forward(m, d);  // as settle() does: the same warm start, so the same trajectory bit for bit
  const int n = model_.jointCount();
  std::vector<int> actuator(n);
  for (int j = 0; j < n; ++j) actuator[j] = mj_name2id(m, mjOBJ_ACTUATOR, model_.jointName(j).c_str());
  const auto start = std::chrono::steady_clock::now();
  for (size_t tick = 0; tick < torques_.size(); ++tick) {
    const Eigen::VectorXd& tau = torques_[tick];
    for (int j = 0; j < n; ++j) d->ctrl[actuator[j]] = tau[j];
    setBaseForce(d, mujoco_->baseBody(), pushes_applied_[tick]);
    for (int k = 0; k < substeps_; ++k) mj_step(m, d);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  replay_matches_ = std::equal(d->qpos, d->qpos + m->nq, mujoco_->mjDataPtr()->qpos);
  mj_deleteData(d);
  return wall;
}

}  // namespace legik::sim
