#include "legik/sim/walk_simulation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>

#include "legik/error.hpp"
#include "legik/model/dynamics.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/locomotion/support_polygon.hpp"
#include "legik/sim/leg_reach.hpp"
#include "legik/terrain/boards.hpp"
#include "legik/terrain/swing_clearance.hpp"

namespace legik::sim {

namespace {

// The part of a swing (from this fraction of it on) in which a ground contact counts as its
// touch-down: torque mode on flat ground, and on terrain (where maps and edges make it likelier).
constexpr double kEarlyTouchdownProgress = 0.75;
constexpr double kEarlyTouchdownOnTerrain = 0.5;

Eigen::Vector3d rollPitchYaw(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

void setBaseForce(const mjModel*, mjData* d, int base_body, const Eigen::Vector3d& force) {
  mjtNum* f = d->xfrc_applied + 6 * base_body;
  for (int k = 0; k < 3; ++k) {
    f[k] = force[k];
    f[3 + k] = 0.0;  // MuJoCo applies it at the body's centre of mass: no torque
  }
}

void requireFinitePositive(double x, const char* what) {
  if (!std::isfinite(x) || x <= 0) throw InvalidArgument(std::string("walk: ") + what + " must be finite and > 0, got " + std::to_string(x));
}

}  // namespace

const char* toString(ControlMode mode) { return mode == ControlMode::Servo ? "servo" : "torque"; }

ControlMode parseControlMode(const std::string& name) {
  if (name == "servo") return ControlMode::Servo;
  if (name == "torque") return ControlMode::Torque;
  throw InvalidArgument("unknown control mode '" + name + "' (choose servo or torque)");
}

const char* toString(CogPlan plan) { return plan == CogPlan::Static ? "static" : "zmp"; }

CogPlan parseCogPlan(const std::string& name) {
  if (name == "static") return CogPlan::Static;
  if (name == "zmp") return CogPlan::Zmp;
  throw InvalidArgument("unknown COG plan '" + name + "' (choose static or zmp)");
}

const char* toString(ServoFeedforward f) {
  return f == ServoFeedforward::None ? "none" : (f == ServoFeedforward::Gravity ? "gravity" : "dynamics");
}

ServoFeedforward parseServoFeedforward(const std::string& name) {
  if (name == "none") return ServoFeedforward::None;
  if (name == "gravity") return ServoFeedforward::Gravity;
  if (name == "dynamics") return ServoFeedforward::Dynamics;
  throw InvalidArgument("unknown servo feed-forward '" + name + "' (choose none, gravity or dynamics)");
}

WalkSettings WalkSettings::forRobot(const RobotDescription& robot) {
  WalkSettings s;
  s.gait.period = robot.gait.period;
  s.gait.stride = robot.gait.stride;
  s.gait.lift_height = robot.gait.lift;
  s.gait.stability_margin = robot.gait.margin;
  if (robot.gait.swing_order.size() == 4)
    for (int k = 0; k < 4; ++k) s.gait.swing_order[k] = robot.gait.swing_order[k];
  return s;
}

void WalkSettings::validate() const {
  requireFinitePositive(physics_dt, "physics_dt");
  requireFinitePositive(control_rate, "control rate");
  requireFinitePositive(touchdown_force, "touch-down force");
  requireFinitePositive(touchdown_speed, "touch-down speed");
  if (distortion_every < 0) throw InvalidArgument("walk: distortion_every must be >= 0");
  if (!std::isfinite(settle_time) || settle_time < 0) throw InvalidArgument("walk: settle time must be finite and >= 0");
  const double substeps = 1.0 / (control_rate * physics_dt);
  if (std::abs(substeps - std::round(substeps)) > 1e-9 || std::round(substeps) < 1)
    throw InvalidArgument("walk: the control period must be a whole number of physics steps");
  for (double g : {gains.cog_xy, gains.swing, gains.cog_height, gains.orientation})
    if (!std::isfinite(g) || g < 0) throw InvalidArgument("walk: task gains must be finite and >= 0");
  for (const FeedbackGains& g : {torque_gains.cog_xy, torque_gains.swing, torque_gains.cog_height, torque_gains.orientation})
    if (!std::isfinite(g.kp) || g.kp < 0 || !std::isfinite(g.kd) || g.kd < 0)
      throw InvalidArgument("walk: torque-mode gains must be finite and >= 0");
  if (!std::isfinite(torque_gains.stance_damping) || torque_gains.stance_damping < 0)
    throw InvalidArgument("walk: stance damping must be finite and >= 0");
  if (!std::isfinite(torque_load_ramp) || torque_load_ramp < 0)
    throw InvalidArgument("walk: torque load ramp must be finite and >= 0, got " + std::to_string(torque_load_ramp));
  for (const double x : {torque_knee_guard.margin, torque_knee_guard.stiffness, torque_knee_guard.damping})
    if (!std::isfinite(x) || x < 0)
      throw InvalidArgument("walk: the knee guard's margin, stiffness and damping must be finite and >= 0, got " +
                            std::to_string(torque_knee_guard.margin) + ", " + std::to_string(torque_knee_guard.stiffness) +
                            ", " + std::to_string(torque_knee_guard.damping));
  if (!std::isfinite(torque_joint_damping) || torque_joint_damping < 0)
    throw InvalidArgument("walk: torque joint damping must be finite and >= 0, got " + std::to_string(torque_joint_damping));
  for (const Push& push : pushes) {
    if (!std::isfinite(push.start) || push.start < 0 || !push.force.allFinite() || !std::isfinite(push.duration) ||
        push.duration <= 0)
      throw InvalidArgument("walk: a push needs a finite start >= 0, a finite force and a duration > 0");
    if (push.force.norm() > 1e4) throw InvalidArgument("walk: a push of more than 1e4 N is not a disturbance");
  }
  if (!std::isfinite(floor_friction)) throw InvalidArgument("walk: floor friction must be finite");
  // Bumps of a few centimetres are a wrong map; 5 cm is half a LittleDog leg, no longer a map.
  if (!std::isfinite(map_error) || map_error < 0 || map_error > 0.05)
    throw InvalidArgument("walk: map error must be in [0, 0.05] m, got " + std::to_string(map_error));
  if (map_error > 0 && !terrain) throw InvalidArgument("walk: a map error needs a terrain");
  if (!std::isfinite(terrain_clearance) || terrain_clearance < 0 || terrain_clearance > 0.1)
    throw InvalidArgument("walk: terrain clearance must be in [0, 0.1] m, got " + std::to_string(terrain_clearance));
  legik::validate(gait);

  // A swing the control rate cannot resolve is not tracked, it is skipped: the quintic swing
  // spline needs a handful of ticks to be followed at all; 10 is the least we accept.
  constexpr double min_swing_ticks = 10.0;
  const double swing_ticks = gait.period / 4.0 * gait.swing_fraction * control_rate;
  if (!(swing_ticks >= min_swing_ticks)) {
    char m[256];
    std::snprintf(m, sizeof m,
                  "walk: a period of %g s gives swings of %g control ticks at %g Hz; a swing needs at least %g "
                  "(a period >= %g s)",
                  gait.period, swing_ticks, control_rate, min_swing_ticks,
                  4.0 * min_swing_ticks / (gait.swing_fraction * control_rate));
    throw InvalidArgument(m);
  }
  // The walk preallocates its log, one sample per control tick to the end of the gait (the
  // cycles, the final COG shift of a quarter-cycle, the settling and a second of standing),
  // so a long walk is refused here rather than by std::bad_alloc.
  constexpr double max_log_bytes = 1024.0 * 1024.0 * 1024.0;
  const double ticks = (gait.cycles * gait.period + gait.period / 4.0 + settle_time + 1.5) * control_rate;
  const double bytes = ticks * static_cast<double>(sizeof(WalkSample));  // joint vectors come on top
  if (bytes > max_log_bytes) {
    char m[256];
    std::snprintf(m, sizeof m,
                  "walk: %d cycles of %g s log %.3g control ticks, at least %.3g bytes, beyond the 1 GiB a walk "
                  "log may take (at most %d cycles of this period)",
                  gait.cycles, gait.period, ticks, bytes,
                  static_cast<int>(std::max(0.0, (max_log_bytes / sizeof(WalkSample) / control_rate - gait.period / 4.0 -
                                                  settle_time - 1.5) / gait.period)));
    throw InvalidArgument(m);
  }
}

WalkSimulation::WalkSimulation(const RobotDescription& robot, const WalkSettings& settings)
    : robot_(robot), settings_(settings), model_(robot.buildModel()) {
  settings_.validate();
  if (robot_.legs.size() != 4) throw InvalidArgument(robot_.source + ": the crawl gait needs exactly four legs");
  const std::vector<int> feet = robot_.footFrames(model_);
  for (int leg = 0; leg < 4; ++leg) {
    feet_[leg] = feet[leg];
    knees_[leg] = robot_.legs[leg].knee_joint.empty() ? -1 : model_.jointIndex(robot_.legs[leg].knee_joint);
  }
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
    velocity_controller_ = std::make_unique<QuadrupedController>(model_, feet_, settings_.controller, settings_.gains);
    controller_ = velocity_controller_.get();
  } else {
    TorqueControlSettings torque;
    torque.controller = settings_.controller;
    torque.gains = settings_.torque_gains;
    torque.friction = settings_.floor_friction >= 0 ? settings_.floor_friction : robot_.friction;
    torque.joint_armature = robot_.servo.armature;  // the scene's rotor inertia (generateMjcf)
    torque.torque_limits = robot_.torqueLimits(model_);
    torque_controller_ = std::make_unique<QuadrupedTorqueController>(model_, feet_, torque);
    controller_ = &torque_controller_->tasks();
    // The barrier needs every leg's knee (a description may name none); the branch to keep is
    // the stance posture's.
    if (settings_.torque_knee_guard.margin > 0 && std::all_of(knees_.begin(), knees_.end(), [](int k) { return k >= 0; }))
      knee_guard_ = std::make_unique<KneeSingularityGuard>(model_, std::vector<int>(knees_.begin(), knees_.end()),
                                                           std::vector<int>(feet_.begin(), feet_.end()),
                                                           robot_.stanceJoints(model_), settings_.torque_knee_guard);
  }
  requireSwingWithinReach(robot_, model_, settings_.gait);  // the CLI checks the same, earlier
  substeps_ = static_cast<int>(std::lround(1.0 / (settings_.control_rate * settings_.physics_dt)));
  q_ = Configuration::neutral(model_);
  const int n = model_.jointCount();
  v_ = Eigen::VectorXd::Zero(model_.velocityCount());
  q_desired_ = robot_.stanceJoints(model_);
  qdot_desired_ = Eigen::VectorXd::Zero(n);
  torque_ = Eigen::VectorXd::Zero(n);
  torque_limit_ = robot_.torqueLimits(model_);
  forces_ = Eigen::VectorXd::Zero(4);
  feedforward_ = Eigen::VectorXd::Zero(n);
  if (settings_.control == ControlMode::Servo && settings_.servo_feedforward != ServoFeedforward::None) {
    const int nv = model_.velocityCount();
    ff_h_ = Eigen::VectorXd::Zero(nv);
    ff_a_ = Eigen::VectorXd::Zero(nv);
    ff_M_ = Eigen::MatrixXd::Zero(nv, nv);
    ff_data_ = std::make_unique<Data>(model_);
    ff_solver_ = std::make_unique<ContactConsistentTorques>(n, 4);
  }
}

void WalkSimulation::computeFeedforward(const Eigen::VectorXd& qdot_command) {
  const int n = model_.jointCount();
  mujoco_->readVelocity(v_);
  ff_a_.setZero();
  if (settings_.servo_feedforward == ServoFeedforward::Dynamics)
    ff_a_.head(n) = (qdot_command - qdot_desired_) * settings_.control_rate;
  massMatrix(model_, *ff_data_, q_, ff_M_);
  ff_M_.diagonal().head(n).array() += robot_.servo.armature;  // the scene's rotor inertia
  nonlinearEffects(model_, *ff_data_, q_, v_, ff_h_);
  // Mistry et al. 2010 (SPEC §10): the torques of M a + h in the contact-free directions of
  // the stance feet this tick's solve held.
  feedforward_ = ff_solver_->solve(ff_M_, ff_h_, velocity_controller_->stanceJacobian(), ff_a_).tau;
}

WalkSimulation::~WalkSimulation() = default;

void WalkSimulation::servo(const Eigen::VectorXd& q_desired, const Eigen::VectorXd& qdot_desired, WalkSample* sample) {
  const int n = model_.jointCount();
  mujoco_->readConfiguration(q_);
  mujoco_->readVelocity(v_);
  torque_ = feedforward_ + robot_.servo.kp * (q_desired - q_.joints) + robot_.servo.kd * (qdot_desired - v_.head(n));
  send(sample);
}

void WalkSimulation::driveTorques(const ContactTorques& solution, WalkSample& sample) {
  const int n = model_.jointCount();
  const double dt = 1.0 / settings_.control_rate;
  // τ from the inverse dynamics, plus a damping of the joints' deviation from the velocity the
  // previous solve planned for now (q̇ + a dt then): it acts only on what the model missed.
  torque_ = solution.tau;
  // The knees' barrier (KneeSingularityGuard): inside its margin from the straight leg a knee
  // is pushed back to its branch; elsewhere nothing is added.
  if (knee_guard_) knee_guard_->addTorques(q_.joints, v_.head(n), torque_);
  if (ticks_since_torque_start_++ > 0) torque_ += settings_.torque_joint_damping * (qdot_desired_ - v_.head(n));
  qdot_desired_ = v_.head(n) + dt * torque_controller_->acceleration().head(n);
  send(&sample);
}

std::array<double, 4> WalkSimulation::loadShares(const QuadrupedReferences& refs, const GaitPhase& phase) {
  // A foot that lands takes no load at once (MuJoCo's contact builds its force over its ~5 ms
  // time constant while the controller's torques would assume it all within the 2 ms tick), and
  // a foot that lifts has been unloaded first: shares go 0 → 1 and 1 → 0 by a minimum-jerk
  // profile, so the planned forces and the torques change smoothly across every contact switch.
  const double ramp = std::min(settings_.torque_load_ramp, gait_->schedule().shiftDuration() / 3.0);
  std::array<double, 4> shares{1.0, 1.0, 1.0, 1.0};
  for (int leg = 0; leg < 4; ++leg) {
    const bool constrained = refs.stance[leg] && leg != refs.swing_leg;
    if (constrained && !constrained_[leg]) touchdown_time_[leg] = t_;
    constrained_[leg] = constrained;
    if (!constrained) continue;
    double s = std::clamp((t_ - touchdown_time_[leg]) / ramp, 0.0, 1.0);
    // The leg that lifts at the end of this shift.
    if (phase.kind == PhaseKind::Shift && phase.quarter < gait_->schedule().quarterCount() &&
        gait_->schedule().swingLeg(phase.quarter) == leg)
      s = std::min(s, std::clamp((phase.end - t_) / ramp, 0.0, 1.0));
    shares[leg] = std::clamp(minimumJerk(s).value, 0.0, 1.0);  // the polynomial rounds past 1
  }
  return shares;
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
  for (int leg = 0; leg < 4; ++leg) feet[leg] = controller_->footPosition(leg);
  GaitParameters gait = settings_.gait;
  if (settings_.cog_plan == CogPlan::Zmp && gait.zmp_height == 0.0) {
    // The cart-table height: the COG above the floor under the feet (foot centres − radius).
    double floor = 0.0;
    for (const Eigen::Vector3d& f : feet) floor += 0.25 * f.z();
    gait.zmp_height = controller_->cog().z() - (floor - robot_.foot_radius);
  }
  if (settings_.terrain) {
    GaitTerrain terrain;
    terrain.map = *settings_.terrain;
    terrain.swing.clearance = settings_.terrain_clearance;
    terrain.swing.foot_radius = robot_.foot_radius;
    terrain.step_down.enabled = settings_.control == ControlMode::Servo;  // why: StepDownRules
    gait_ = std::make_unique<CrawlGait>(gait, feet, controller_->cog().head<2>(), terrain);
  } else {
    gait_ = std::make_unique<CrawlGait>(gait, feet, controller_->cog().head<2>());
  }
  cog_height_ = controller_->cog().z();
  end_time_ = gait_->schedule().endTime() + 0.5;
  t_ = gait_->startTime();  // 0, or the dynamic COG plan's lead-in before the first shift
  log_.reserve(static_cast<size_t>((end_time_ - t_ + 1) * settings_.control_rate));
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
  setBaseForce(mujoco_->mjModelPtr(), mujoco_->mjDataPtr(), mujoco_->baseBody(), force);
  pushes_applied_.push_back(force);
}

bool WalkSimulation::fallen() const {
  return hasFallen(q_.base_position.z(), rollPitchYaw(q_.base_orientation), nominal_height_);
}

bool WalkSimulation::tick() {
  if (!gait_) settle();
  if (t_ >= end_time_ || fallen()) return false;
  const double dt = 1.0 / settings_.control_rate;

  mujoco_->readConfiguration(q_);
  if (torque_controller_) {
    mujoco_->readVelocity(v_);
    torque_controller_->setState(q_, v_);  // kinematics, drifts, M, h
  } else {
    controller_->setConfiguration(q_);
  }
  FootPositions feet;
  for (int leg = 0; leg < 4; ++leg) feet[leg] = controller_->footPosition(leg);
  gait_->update(t_, feet);
  const GaitPhase phase = gait_->phase(t_);
  mujoco_->footNormalForces(forces_);

  QuadrupedReferences refs;
  refs.stance = phase.stance;
  refs.swing_leg = phase.kind == PhaseKind::Swing ? phase.swing_leg : -1;
  if (refs.swing_leg >= 0) refs.swing = gait_->foot(refs.swing_leg, t_);
  // Early touch-down: a swing foot that meets the ground before its swing ends has landed. It
  // stands from then on (latched until the swing phase ends, so it does not flip back while its
  // load is still small) instead of being pressed along the rest of its path through the ground.
  // On terrain from mid-swing on (a map too low, an edge); in torque mode on flat ground in the
  // last quarter (the spline is followed within millimetres, the ground is not; the load ramps in
  // from 0, loadShares). Servo mode on flat ground keeps the paper's schedule.
  const int landed_early = early_leg_;  // last tick's: the swing that just ended may have landed early
  if (phase.kind != PhaseKind::Swing || phase.swing_leg != early_leg_) early_leg_ = -1;
  const double early_from = gait_->onTerrain() ? kEarlyTouchdownOnTerrain
                            : torque_controller_ ? kEarlyTouchdownProgress
                                                 : std::numeric_limits<double>::infinity();
  if (refs.swing_leg >= 0 && early_leg_ < 0 && phase.progress >= early_from &&
      forces_[refs.swing_leg] >= settings_.touchdown_force) {
    early_leg_ = refs.swing_leg;
    ++early_touchdowns_;
  }
  if (early_leg_ >= 0) {
    refs.stance[early_leg_] = true;
    refs.swing_leg = -1;
  }
  // A swing that ended without touching down: the leg stays unconstrained and keeps
  // descending slowly until its contact force confirms the touch-down (or the next swing).
  const bool swing_ended = previous_swing_ >= 0 && !(phase.kind == PhaseKind::Swing && phase.swing_leg == previous_swing_);
  if (swing_ended && previous_swing_ != landed_early && forces_[previous_swing_] < settings_.touchdown_force) {
    late_leg_ = previous_swing_;
    late_target_ = gait_->foot(late_leg_, t_).position;
    late_since_ = t_;
  }
  if (late_leg_ >= 0) {
    if (forces_[late_leg_] >= settings_.touchdown_force || phase.kind == PhaseKind::Swing) {
      late_leg_ = -1;
    } else {
      refs.stance[late_leg_] = false;
      refs.swing_leg = late_leg_;
      refs.swing.position = late_target_ - Eigen::Vector3d::UnitZ() * settings_.touchdown_speed * (t_ - late_since_);
      refs.swing.velocity = -settings_.touchdown_speed * Eigen::Vector3d::UnitZ();
      refs.swing.acceleration.setZero();
    }
  }
  refs.cog = gait_->cog(t_);
  refs.cog_height = cog_height_;
  if (gait_->onTerrain()) {  // the body follows the ground the feet stand on
    refs.cog_height += gait_->cogHeightOffset(t_);
    refs.base_orientation = Eigen::AngleAxisd(gait_->basePitch(t_), Eigen::Vector3d::UnitY()).toRotationMatrix();
  }
  const bool lift_off = phase.kind == PhaseKind::Swing && phase.swing_leg != previous_swing_;
  if (phase.kind == PhaseKind::Swing && refs.swing_leg == phase.swing_leg) {
    // The swing spline starts at the planned foothold; the foot's sphere has rolled a little
    // since. Blending the measured offset out with a minimum-jerk profile makes the swing
    // task start exactly where the foot is, so (24) asks for no jump at the 4→3 switch.
    if (lift_off) swing_offset_ = controller_->footPosition(phase.swing_leg) - refs.swing.position;
    const ScalarProfile blend = minimumJerk(phase.progress);
    const double duration = phase.end - phase.start;
    refs.swing.position += (1.0 - blend.value) * swing_offset_;
    refs.swing.velocity -= (blend.first / duration) * swing_offset_;
    refs.swing.acceleration -= (blend.second / (duration * duration)) * swing_offset_;
  }
  previous_swing_ = phase.kind == PhaseKind::Swing ? phase.swing_leg : -1;

  const bool distortion = settings_.distortion_every > 0 && ticks_++ % settings_.distortion_every == 0;
  controller_->setComputeDistortion(distortion);
  log_.emplace_back();
  WalkSample& s = log_.back();
  s.lift_off = lift_off;
  if (torque_controller_) {
    const ContactTorques& solution = settings_.torque_load_ramp > 0
                                         ? torque_controller_->solve(refs, loadShares(refs, phase))
                                         : torque_controller_->solve(refs);
    record(refs, controller_->result(), s);
    s.joint_qdot = v_.head(model_.jointCount());  // measured: the command is τ
    for (int leg = 0, k = 0; leg < 4; ++leg) {
      s.planned_force[leg].setZero();
      if (refs.stance[leg] && leg != refs.swing_leg) s.planned_force[leg] = solution.forces.segment<3>(3 * k++);
    }
    s.forces_feasible = solution.all_pushing && solution.all_in_cone;
    driveTorques(solution, s);
  } else {
    const BalanceResult& result = controller_->solve(refs);
    if (ff_solver_) computeFeedforward(result.joint_qdot);
    q_desired_ += dt * result.joint_qdot;
    qdot_desired_ = result.joint_qdot;
    record(refs, result, s);
    servo(q_desired_, qdot_desired_, &s);
  }
  t_ += dt;
  return true;
}

void WalkSimulation::record(const QuadrupedReferences& refs, const BalanceResult& result, WalkSample& s) {
  s.t = t_;
  s.cog = controller_->cog();
  s.cog_desired << refs.cog.position, refs.cog_height;
  for (int leg = 0; leg < 4; ++leg) {
    s.foot[leg] = controller_->footPosition(leg);
    s.foot_desired[leg] = leg == refs.swing_leg ? refs.swing.position : gait_->foot(leg, t_).position;
    s.stance[leg] = refs.stance[leg] && leg != refs.swing_leg;
    s.contact_force[leg] = forces_[leg];
  }
  s.swing_leg = refs.swing_leg;
  s.joint_qdot = result.joint_qdot;
  s.sigma_min_A = result.sigma_min_A;
  s.sigma_min_B = result.sigma_min_B;
  s.lambda = result.lambda;
  s.constraint_residual = result.constraint_residual;
  const bool measured = refs.swing_leg < 0 || controller_->distortionComputed();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.norm_E2 = measured ? controller_->distortion().norm_E2 : nan;
  s.norm_E3 = measured ? controller_->distortion().norm_E3 : nan;
  if (refs.swing_leg >= 0) {
    Triangle2d tri;
    int k = 0;
    for (int leg = 0; leg < 4 && k < 3; ++leg)
      if (leg != refs.swing_leg) tri[k++] = s.foot[leg].head<2>();
    s.stability_margin = stabilityMargin(tri, s.cog.head<2>());
  }
  s.base_position = q_.base_position;
  s.base_rpy = rollPitchYaw(q_.base_orientation);
}

WalkMetrics WalkSimulation::run() {
  const auto start = std::chrono::steady_clock::now();
  settle();
  while (tick()) {
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int method = settings_.controller.method == BalanceMethod::Method1 ? 1
                   : settings_.controller.method == BalanceMethod::Method2 ? 2 : 3;
  WalkMetrics metrics = computeMetrics(log_, knees_, method, settings_.touchdown_force);
  const GaitDegradation& degraded = gait_->degradation();
  metrics.gait_reduced_margins = degraded.reduced_margins;
  metrics.gait_rejected_measurements = degraded.rejected_measurements;
  metrics.gait_smallest_margin = degraded.smallest_margin;
  for (const LegDescription& leg : robot_.legs) {
    metrics.leg_names.push_back(leg.name);
    metrics.knee_joints.push_back(leg.knee_joint);
  }
  metrics.controller = toString(settings_.controller.method);
  metrics.control = toString(settings_.control);
  metrics.lambda = method == 1 ? 0.0 : settings_.controller.lambda;
  metrics.fell = fallen() || metrics.fell;
  if (metrics.fell) {
    char end[48];
    std::snprintf(end, sizeof end, "fell at t = %.2f s", t_);
    metrics.end = end;
  }
  metrics.planned_distance = gait_->plannedForwardDistance(settings_.gait.cycles);
  if (gait_->onTerrain()) terrainMetrics(metrics);
  metrics.physics_warnings = mujoco_->warningCount();
  metrics.wall_time = wall;
  metrics.real_time_factor = (settings_.settle_time + t_) / wall;
  return metrics;
}

void WalkSimulation::terrainMetrics(WalkMetrics& m) const {
  // Swing samples more than this far (xy) from their swing's lift-off and touch-down points:
  // nearer, the foot is leaving or reaching the ground, and its clearance is ~0 by design.
  constexpr double kNearFoothold = 0.02;
  const double r = robot_.foot_radius;
  double actual = std::numeric_limits<double>::infinity(), planned = actual;
  for (size_t a = 0; a < log_.size();) {
    const int leg = log_[a].swing_leg;
    size_t b = a + 1;
    while (b < log_.size() && log_[b].swing_leg == leg && !log_[b].lift_off) ++b;
    if (leg >= 0) {
      const Eigen::Vector2d up = log_[a].foot[leg].head<2>(), down = log_[b - 1].foot[leg].head<2>();
      for (size_t k = a; k < b; ++k) {
        const Eigen::Vector3d& f = log_[k].foot[leg];
        if ((f.head<2>() - up).norm() > kNearFoothold && (f.head<2>() - down).norm() > kNearFoothold)
          actual = std::min(actual, footClearance(physics_terrain_, f, r));
        const Eigen::Vector3d& d = log_[k].foot_desired[leg];
        if ((d.head<2>() - up).norm() > kNearFoothold && (d.head<2>() - down).norm() > kNearFoothold)
          planned = std::min(planned, footClearance(physics_terrain_, d, r));
      }
    }
    a = b;
  }
  m.early_touchdowns = early_touchdowns_;
  if (std::isfinite(actual)) m.min_swing_clearance = actual;
  if (std::isfinite(planned)) m.min_planned_swing_clearance = planned;
}

double WalkSimulation::replayTorques() const {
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
    setBaseForce(m, d, mujoco_->baseBody(), pushes_applied_[tick]);
    for (int k = 0; k < substeps_; ++k) mj_step(m, d);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  replay_matches_ = std::equal(d->qpos, d->qpos + m->nq, mujoco_->mjDataPtr()->qpos);
  mj_deleteData(d);
  return wall;
}

}  // namespace legik::sim
