#include "legik/sim/walk_settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "legik/error.hpp"
#include "legik/model/physical_bounds.hpp"
#include "legik/sim/walk_log.hpp"

namespace legik::sim {

namespace {

void requireFinitePositive(double x, const char* what) {
  if (!std::isfinite(x) || x <= 0)
    throw InvalidArgument(std::string("walk: ") + what + " must be finite and > 0, got " + std::to_string(x));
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

const char* toString(JointLimitMode mode) {
  return mode == JointLimitMode::Off ? "off" : (mode == JointLimitMode::Position ? "position" : "all");
}

ForceCone parseForceCone(const std::string& name) {
  if (name == "weighted") return ForceCone::Weighted;
  if (name == "pyramid") return ForceCone::Pyramid;
  throw InvalidArgument("--force-cone must be weighted or pyramid, got '" + name + "'");
}

JointLimitMode parseJointLimitMode(const std::string& name) {
  if (name == "off") return JointLimitMode::Off;
  if (name == "position") return JointLimitMode::Position;
  if (name == "all") return JointLimitMode::PositionAndVelocity;
  throw InvalidArgument("unknown joint limits '" + name + "' (choose position, all or off)");
}

std::vector<int> defaultSwingOrder(Footprint footprint) {
  // Right side (y < 0) first, each side from the hindmost (smallest x) forward; ties by index.
  std::vector<int> order(footprint.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const bool right_a = footprint[a].y() < 0.0, right_b = footprint[b].y() < 0.0;
    if (right_a != right_b) return right_a;
    return footprint[a].x() < footprint[b].x();
  });
  return order;
}

GaitPattern makeGaitPattern(const GaitChoice& c, Footprint footprint, bool dynamic) {
  if (c.name == "custom") {
    GaitPattern g = customGait(c.period, c.lift_off, c.swing);
    validate(g);
    return g;
  }
  const double f = c.swing_fraction > 0.0 ? c.swing_fraction : defaultSwingFraction(dynamic);
  if (c.swing_fraction != 0.0 && !(c.swing_fraction > 0.0 && c.swing_fraction < 1.0))
    throw InvalidArgument("gait: swing_fraction must be in (0, 1), got " + std::to_string(c.swing_fraction));
  const std::vector<int> order = c.order.empty() ? defaultSwingOrder(footprint) : c.order;
  GaitPattern g = gaitPreset(c.name, c.period, footprint, order, f);
  validate(g);
  return g;
}

WalkSettings WalkSettings::forRobot(const RobotDescription& robot) {
  WalkSettings s;
  s.pattern.period = robot.gait.period;
  s.pattern.order = robot.gait.swing_order;
  s.gait.stride = robot.gait.stride;
  s.gait.lift_height = robot.gait.lift;
  s.gait.stability_margin = robot.gait.margin;
  // More than four legs: the wave (one at a time) by default, the crawl's generalization.
  if (robot.legs.size() > 4) s.pattern.name = "wave";
  // Two legs: the biped's walk (one foot or both down, never three).
  if (robot.legs.size() == 2) s.pattern.name = "walk";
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
  if (!std::isfinite(knee_branch) || knee_branch < 0 || knee_branch >= 3.14159)
    throw InvalidArgument("walk: the knee branch margin must be in [0, pi) rad, got " + std::to_string(knee_branch));
  if (!std::isfinite(joint_limit_brake) || joint_limit_brake <= 0)
    throw InvalidArgument("walk: the joint-limit braking acceleration must be finite and > 0, got " +
                          std::to_string(joint_limit_brake));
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
  if (!std::isfinite(duration) || duration < 0 || duration > 1e6)
    throw InvalidArgument("walk: duration must be in [0, 1e6] s, got " + std::to_string(duration));
  if (!commands.empty() && !goal.empty()) throw InvalidArgument("walk: give commands or a goal, not both");
  legik::validate(goal_settings);
  for (const PlanarPose& p : goal)
    if (!p.position.allFinite() || !std::isfinite(p.yaw) || p.position.norm() > 1e3 || std::abs(p.yaw) > 1e3)
      throw InvalidArgument("walk: a goal pose must be finite and within 1 km, got (" + std::to_string(p.position.x()) +
                            ", " + std::to_string(p.position.y()) + ", " + std::to_string(p.yaw) + ")");
  if (!std::isfinite(pattern.period) || !(pattern.period > 0))
    throw InvalidArgument("gait: period must be finite and > 0, got " + std::to_string(pattern.period));
  if (pattern.period > bounds::max_gait_period) {
    std::ostringstream os;
    os << "gait: period " << pattern.period << " s is beyond the " << bounds::max_gait_period << " s any robot walks";
    throw InvalidArgument(os.str());
  }
  legik::validateExceptPattern(gait);
  if (!std::isfinite(pattern.swing_fraction) || pattern.swing_fraction < 0 || pattern.swing_fraction >= 1)
    throw InvalidArgument("gait: swing_fraction must be in (0, 1) (0: by the COG plan), got " +
                          std::to_string(pattern.swing_fraction));

  // The walk preallocates its log, one sample per control tick to the end of the gait (the
  // cycles, a final move, the settling and a second of standing), so a long walk is refused
  // here rather than by std::bad_alloc.
  constexpr double max_log_bytes = 1024.0 * 1024.0 * 1024.0;
  const double walk_time = commanded() ? (duration > 0 ? duration : commands.lastTime() + gait.cycles * pattern.period)
                                       : gait.cycles * pattern.period + pattern.period / 4.0;
  const double ticks = (walk_time + settle_time + 1.5) * control_rate;
  const double bytes = ticks * static_cast<double>(sizeof(WalkSample));  // joint vectors come on top
  if (bytes > max_log_bytes) {
    char m[256];
    std::snprintf(m, sizeof m,
                  "walk: %g s of walk logs %.3g control ticks, at least %.3g bytes, beyond the 1 GiB a walk log may "
                  "take (at most %d cycles of this period)",
                  walk_time, ticks, bytes,
                  static_cast<int>(std::max(0.0, (max_log_bytes / sizeof(WalkSample) / control_rate - pattern.period / 4.0 -
                                                  settle_time - 1.5) / pattern.period)));
    throw InvalidArgument(m);
  }
}

}  // namespace legik::sim
