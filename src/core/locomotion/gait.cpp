#include "legik/locomotion/gait.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "legik/error.hpp"
#include "legik/model/physical_bounds.hpp"

namespace legik {
namespace {

[[noreturn]] void fail(const std::string& message) { throw InvalidArgument("gait: " + message); }

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void requirePositive(const char* name, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) fail(std::string(name) + " must be finite and > 0, got " + str(v));
}

// A bound from legik/model/physical_bounds.hpp: no gait of any robot goes beyond it.
void requireAtMost(const char* name, double v, double bound, const char* unit) {
  if (v > bound)
    fail(std::string(name) + " " + str(v) + " " + unit + " is beyond the " + str(bound) + " " + unit + " any robot walks");
}

// The dynamic plan starts moving this many 1/ω before its first cycle: e^{−4}, 2 % of the
// cart-table trajectory's anticipation is left out.
constexpr double kLeadIn = 4.0;
// It needs the reference this many 1/ω past the phase it plans (BalancePlan).
constexpr double kZmpLookAhead = 32.0;
// Events closer than this (s) are one contact switch (a trot's touch-down and lift-off).
constexpr double kSameTime = 1e-9;
// A command component below this counts as zero (m/s, rad/s).
constexpr double kZeroCommand = 1e-6;

// A step down: a foot whose target is lower than its lift-off point by more than this (the
// mesa's 10.7 cm, not the barrier's 6 cm, which the legs reach without the rules below: applied
// there they made torque mode fall on the barrier at 6 s with method 3, 72 % of the way).
constexpr double kStepDown = 0.08;

// On a step down the legs' reach decides, not the ground (measured on the mesa, method 1, whose
// swing task outranks the COG: an unreachable target pulls the body down onto the other legs).
// A hind foot stepping down lands about 0.1 m ahead of its hip (the COG holds over the front feet
// and the other hind foot, which still stands on the high side, its hip ≥ ~5 cm above that foot
// for its knee's torque), so its hip cannot also be low enough for the lower foothold: with the
// foothold 3.8 cm past the mesa's edge the leg was stretched to 0.172 m (its reach 0.177 m), the
// body sank 4.7 cm and the standing hind knee saturated, and method 1 fell at 45.9 s. Two
// footholds move that landing back under the hip:
//  - a front foot stepping down aims StepDownRules::front_reach (4 cm) further ahead (front legs
//    reach forward), so the regions of the next swings, and the COG holds in them, lie further ahead;
//  - a hind foot stepping down may land StepDownRules::hind_wall_radius (2 cm) from a wall's foot
//    instead of FootholdOptions::wall_radius: the foot sphere (1.03 cm) still clears the riser by
//    1 cm on its vertical descent, and the landing moves 1.5 cm nearer its hip.
// Then the base pitches at least StepDownRules::front_pitch (0.25 rad) nose down while a front
// foot steps down: the front hip, lowered by 0.101 m · sin(pitch), reaches a target now further
// ahead (at the 0.15 rad terrain clamp the front leg was stretched to 0.171 m and the walk fell at
// 39.6 s).

// The feet's mean height, and their fore-aft slope dz/dx along `heading` (the least-squares
// line z = a + b x through them, x measured along the heading).
double meanHeight(const FootPositions& feet) {
  double z = 0.0;
  for (const Eigen::Vector3d& f : feet) z += f.z();
  return z / std::max(feet.size(), 1);
}

double foreAftSlope(const FootPositions& feet, double heading) {
  const Eigen::Vector2d along(std::cos(heading), std::sin(heading));
  double mx = 0.0, mz = 0.0;
  const int n = std::max(feet.size(), 1);
  for (const Eigen::Vector3d& f : feet) {
    mx += along.dot(f.head<2>()) / n;
    mz += f.z() / n;
  }
  double sxx = 0.0, sxz = 0.0;
  for (const Eigen::Vector3d& f : feet) {
    const double x = along.dot(f.head<2>()) - mx;
    sxx += x * x;
    sxz += x * (f.z() - mz);
  }
  return sxx > 1e-12 ? sxz / sxx : 0.0;
}

}  // namespace

const char* toString(FootholdAnchor anchor) { return anchor == FootholdAnchor::CycleEnd ? "cycle_end" : "mid_stance"; }

void validate(const GaitSettings& s) {
  validate(s.pattern);
  validateExceptPattern(s);
  if (s.zmp_height == 0.0 && s.pattern.name != "stand" && s.pattern.minimumStanceLegs() < 3)
    fail("the static COG plan needs three feet down in every swing; gait '" + s.pattern.name + "' has " +
         std::to_string(s.pattern.minimumStanceLegs()) + " (use the dynamic plan: --cog-plan zmp)");
}

void validateExceptPattern(const GaitSettings& s) {
  requirePositive("stride", s.stride);
  requirePositive("lift_height", s.lift_height);
  if (!std::isfinite(s.stability_margin) || s.stability_margin < 0.0)
    fail("stability_margin must be finite and >= 0, got " + str(s.stability_margin));
  if (!std::isfinite(s.cog_centering) || s.cog_centering < 0.0 || s.cog_centering > 1.0)
    fail("cog_centering must be in [0, 1], got " + str(s.cog_centering));
  if (!std::isfinite(s.zmp_height) || s.zmp_height < 0.0)
    fail("zmp_height must be finite and >= 0 (0: the static COG plan), got " + str(s.zmp_height));
  requireAtMost("stride", s.stride, bounds::max_length, "m");
  requireAtMost("lift_height", s.lift_height, bounds::max_length, "m");
  requireAtMost("stability_margin", s.stability_margin, bounds::max_length, "m");
  requireAtMost("zmp_height", s.zmp_height, bounds::max_length, "m");
  if (s.cycles < 0) fail("cycles must be >= 0 (0: open-ended), got " + std::to_string(s.cycles));
  if (!std::isfinite(s.command_blend) || s.command_blend < 0.0)
    fail("command_blend must be finite and >= 0 (0: a quarter period), got " + str(s.command_blend));
  if (!(s.max_step > 0.0)) fail("max_step must be > 0, got " + str(s.max_step));
  if (!std::isfinite(s.footsteps.velocity_feedback) || s.footsteps.velocity_feedback < 0.0 ||
      s.footsteps.velocity_feedback > 10.0)
    fail("footstep velocity_feedback must be in [0, 10] s, got " + str(s.footsteps.velocity_feedback));
  if (!std::isfinite(s.footsteps.max_feedback) || s.footsteps.max_feedback < 0.0)
    fail("footstep max_feedback must be finite and >= 0, got " + str(s.footsteps.max_feedback));
}

Gait::Gait(const GaitSettings& settings, const FootPositions& feet, const PlanarPose& start, const GaitTerrain* terrain)
    : settings_(settings), legs_(feet.size()), on_terrain_(terrain != nullptr) {
  validate(settings_);
  const GaitPattern& p = settings_.pattern;
  if (p.legCount() != legs_)
    fail("gait '" + p.name + "' is for " + std::to_string(p.legCount()) + " legs, the robot has " + std::to_string(legs_));
  for (int leg = 0; leg < legs_; ++leg)
    if (!feet[leg].allFinite())
      fail("initial feet: foot " + std::to_string(leg) + " position must be finite, got (" + str(feet[leg].x()) + ", " +
           str(feet[leg].y()) + ", " + str(feet[leg].z()) + ")");
  if (!start.position.allFinite() || !std::isfinite(start.yaw))
    fail("the start pose must be finite, got (" + str(start.position.x()) + ", " + str(start.position.y()) + ", " +
         str(start.yaw) + ")");
  if (on_terrain_) {
    terrain_ = *terrain;
    terrain_.swing.min_lift = settings_.lift_height;
    foothold_search_ = FootholdSearch(terrain_.footholds);
  }
  for (int leg = 0; leg < legs_; ++leg) {
    footprint_.push_back(start.toLocal(feet[leg].head<2>()));
    above_ground_.push_back(feet[leg].z() - (on_terrain_ ? terrain_.map.height(feet[leg].head<2>()) : 0.0));
  }
  stand_ = feet;
  z0_ = meanHeight(feet);
  slope0_ = foreAftSlope(feet, start.yaw);

  // Timing: a cycle's first lift-off comes this long after its start; the final move lasts as
  // long (or a quarter period for a pattern with no feet-down shift).
  double first = 1.0;
  for (int leg = 0; leg < legs_; ++leg) first = std::min(first, p.lift_off[leg]);
  first_transit_ = first * p.period;
  final_move_ = first_transit_ > 0.0 ? first_transit_ : 0.25 * p.period;
  const bool dynamic = settings_.zmp_height > 0.0;
  const double omega = dynamic ? std::sqrt(kCartTableGravity / settings_.zmp_height) : 0.0;
  start_time_ = dynamic ? -kLeadIn / omega : 0.0;
  horizon_ = 1.5 * p.period + (dynamic ? kZmpLookAhead / omega : 0.0);

  // The command: the paper's walk by default (stride per period, straight ahead), at once.
  const double blend = settings_.command_blend > 0.0 ? settings_.command_blend : 0.25 * p.period;
  CommandFilter filter(blend);
  filter.reset({settings_.stride / p.period, 0.0, 0.0});
  frame_ = HeadingFrame(start, 0.0, filter);

  // Storage: the steps of every cycle the horizon can hold, and the modes between their events.
  const int cycles_ahead = static_cast<int>(std::ceil(horizon_ / p.period)) + 3;
  steps_.resize(static_cast<size_t>(legs_) * cycles_ahead);
  landed_.reserve(kLandedHistory);
  const int max_modes = 2 * static_cast<int>(steps_.size()) + 4;
  modes_.resize(static_cast<size_t>(max_modes));
  posture_.resize(2 * static_cast<size_t>(max_modes) + 2);
  BalanceSettings balance;
  balance.stability_margin = settings_.stability_margin;
  balance.cog_centering = settings_.cog_centering;
  balance.zmp_height = settings_.zmp_height;
  balance.final_move = final_move_;
  balance_ = BalancePlan(balance, legs_, start.position, max_modes, horizon_ + p.period);
  balance_.setSoles(settings_.soles);
  degradation_.smallest_margin = settings_.stability_margin;

  checkPlan();
  replan(start_time_, feet);  // before the walk
}

double Gait::commandScale(const VelocityCommand& u) const {
  const auto scaled = [&](double s) { return VelocityCommand{s * u.vx, s * u.vy, s * u.wz}; };
  // The largest s in [0, 1] with ok(s), ok(0) holding (bisection: the limits grow with s).
  const auto largest = [](const auto& ok) {
    if (ok(1.0)) return 1.0;
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < 40; ++i) {
      const double mid = 0.5 * (lo + hi);
      (ok(mid) ? lo : hi) = mid;
    }
    return lo;
  };
  double scale = 1.0;
  if (std::isfinite(settings_.max_step)) {
    // The farthest any foothold moves in one cycle at the command s·u: |Δp + (R(Δψ) − I) r_i|.
    scale = largest([&](double s) {
      const PlanarPose moved = integrateCommand(PlanarPose{}, scaled(s), settings_.pattern.period);
      double d = 0.0;
      for (const Eigen::Vector2d& r : footprint_) d = std::max(d, (moved.toWorld(r) - r).norm());
      return d <= settings_.max_step;
    });
  }
  const double need = 2.0 * settings_.stability_margin;
  if (need > 0.0 && plannedSupportRoom(scaled(scale)) < need && plannedSupportRoom({}) >= need)
    scale *= largest([&](double s) { return plannedSupportRoom(scaled(s * scale)) >= need; });
  return scale;
}

double Gait::plannedSupportRoom(const VelocityCommand& u) const {
  constexpr int kCycles = 3;
  const GaitPattern& p = settings_.pattern;
  struct Landing {
    int leg;
    double lift_off, touch_down;
    Eigen::Vector3d target;
  };
  FixedVector<Landing, kCycles * kMaxLegs> steps;
  for (int k = 0; k < kCycles; ++k)
    for (int leg = 0; leg < legs_; ++leg) {
      if (p.swing[leg] <= 0.0) continue;
      const double lift = (k + p.lift_off[leg]) * p.period, touch = lift + p.swing[leg] * p.period;
      const double anchor = settings_.footsteps.anchor == FootholdAnchor::CycleEnd ? (k + 1) * p.period
                                                                                   : touch + 0.5 * p.stanceDuration(leg);
      const Eigen::Vector2d at = integrateCommand(PlanarPose{}, u, anchor).toWorld(footprint_[leg]);
      steps.push_back({leg, lift, touch, Eigen::Vector3d(at.x(), at.y(), 0.0)});
    }
  double room = std::numeric_limits<double>::infinity();
  for (const Landing& swing : steps) {
    // Just after this lift-off: the legs not in the air, each where its last step landed.
    const double t = swing.lift_off + kSameTime;
    LegSet stance = LegSet::all(legs_);
    FootPositions feet;
    double landed_at[kMaxLegs];
    for (int leg = 0; leg < legs_; ++leg) {
      feet.push_back(Eigen::Vector3d(footprint_[leg].x(), footprint_[leg].y(), 0.0));
      landed_at[leg] = -std::numeric_limits<double>::infinity();
    }
    for (const Landing& s : steps) {
      if (s.lift_off <= t && t < s.touch_down) stance.erase(s.leg);
      if (s.touch_down <= t && s.touch_down > landed_at[s.leg]) {
        landed_at[s.leg] = s.touch_down;
        feet[s.leg] = s.target;
      }
    }
    if (stance.count() < 3) return std::numeric_limits<double>::infinity();
    const SupportPolygon region = SupportPolygon::ofFeet(feet, stance, settings_.soles, frame_.pose().yaw);
    room = std::min(room, region.hasArea() ? region.inradius() : 0.0);
  }
  return room;
}

void Gait::setCommand(const VelocityCommand& command) {
  if (!std::isfinite(command.vx) || !std::isfinite(command.vy) || !std::isfinite(command.wz)) {
    ++degradation_.rejected_commands;
    return;
  }
  VelocityCommand u = command;
  const double scale = commandScale(u);
  if (scale < 1.0) {
    ++degradation_.clamped_commands;
    degradation_.smallest_command_scale = std::min(degradation_.smallest_command_scale, scale);
    u = {scale * u.vx, scale * u.vy, scale * u.wz};
  }
  if (started_) {
    const VelocityCommand& now = frame_.filter().target();
    if (!command_waiting_ && u.vx == now.vx && u.vy == now.vy && u.wz == now.wz) return;  // no change
    const double until = cycleUnderWayEnd();
    if (!std::isnan(until) && footprintShiftAt(until, u) > 2.0 * settings_.stability_margin) {
      if (!command_waiting_) ++degradation_.deferred_commands;
      command_waiting_ = true;
      waiting_command_ = u;
      command_waiting_until_ = until;
      return;
    }
  }
  command_waiting_ = false;
  applyCommand(u);
}

void Gait::applyCommand(const VelocityCommand& u) {
  const VelocityCommand before = frame_.filter().target();
  frame_.filter().setTarget(u);
  if (!started_) frame_.filter().reset(u);  // before the walk: at once
  // A new command re-plans the pending footholds at the next update (and, standing in an
  // open-ended walk, starts a cycle).
  if (u.vx != before.vx || u.vy != before.vy || u.wz != before.wz || !started_)
    next_event_ = -std::numeric_limits<double>::infinity();
}

double Gait::footprintShiftAt(double time, const VelocityCommand& u) const {
  const PlanarPose before = frame_.predict(time);
  HeadingFrame trial = frame_;  // a value: poses and the filter's state
  trial.filter().setTarget(u);
  const PlanarPose after = trial.predict(time);
  double shift = 0.0;
  for (const Eigen::Vector2d& r : footprint_) shift = std::max(shift, (after.toWorld(r) - before.toWorld(r)).norm());
  return shift;
}

double Gait::cycleUnderWayEnd() const {
  long cycle = -1;  // the latest cycle with a step in the air or landed
  double cycle_start = 0.0;
  for (int i = 0; i < step_count_; ++i) {
    const PlannedStep& s = step(i);
    if (s.started && s.cycle > cycle) cycle = s.cycle, cycle_start = s.cycle_start;
  }
  if (!landed_.empty() && landed_.back().cycle > cycle) cycle = landed_.back().cycle, cycle_start = landed_.back().cycle_start;
  if (cycle < 0) return std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < step_count_; ++i)
    if (!step(i).started && step(i).cycle == cycle) return cycle_start + settings_.pattern.period;
  return std::numeric_limits<double>::quiet_NaN();
}

bool Gait::update(double t, const FootPositions& measured_feet, const Eigen::Vector2d& cog_velocity) {
  started_ = true;
  if (command_waiting_ && t >= command_waiting_until_ - kSameTime) {
    command_waiting_ = false;
    applyCommand(waiting_command_);
  }
  // A fixed walk's heading frame stops once its last cycle has ended (its footholds are down):
  // the robot stands, and its heading reference with it.
  if (finished_ && t >= next_cycle_start_ && !frame_.velocity().isZero()) {
    frame_.advanceTo(next_cycle_start_);
    frame_.filter().reset({0.0, 0.0, 0.0});
  }
  frame_.advanceTo(t);
  if (!(t >= next_event_)) return false;
  // At the contact switch's own time (the tick is up to a period after it), so the plan keeps
  // the schedule's timing; a re-plan asked for by a command is at t.
  const double at = next_event_ > last_replan_ ? next_event_ : t;
  replan(at, measured_feet, cog_velocity);
  return true;
}

bool Gait::startCycle(double at) {
  // A fixed walk ends after its cycles; an open-ended one stops once a whole cycle has been
  // walked at a zero command (the feet are then back at the footprint).
  if (settings_.cycles > 0 && next_cycle_ >= settings_.cycles) {
    finished_ = true;
    walking_ = false;
    return false;
  }
  if (settings_.cycles == 0 && zero_command_since_ <= at - settings_.pattern.period) {
    walking_ = false;
    return false;
  }
  const GaitPattern& p = settings_.pattern;
  if (step_count_ + legs_ > static_cast<int>(steps_.size())) return false;  // full: generated later
  // This cycle's steps in lift-off order (insertion into the ring's tail: N ≤ 8).
  const int first = step_count_;
  for (int leg = 0; leg < legs_; ++leg) {
    if (p.swing[leg] <= 0.0) continue;  // the stand pattern
    PlannedStep s;
    s.leg = leg;
    s.cycle = next_cycle_;
    s.cycle_start = at;
    s.lift_off = at + p.lift_off[leg] * p.period;
    s.touch_down = s.lift_off + p.swing[leg] * p.period;
    int i = step_count_++;
    while (i > first && stepAt(i - 1).lift_off > s.lift_off) {
      stepAt(i) = stepAt(i - 1);
      --i;
    }
    stepAt(i) = s;
  }
  ++next_cycle_;
  next_cycle_start_ = at + p.period;
  return true;
}

void Gait::generateSteps(double until) {
  while (walking_ && next_cycle_start_ < until)
    if (!startCycle(next_cycle_start_)) break;
}

double Gait::anchorTime(const PlannedStep& s) const {
  if (settings_.footsteps.anchor == FootholdAnchor::CycleEnd) return s.cycle_start + settings_.pattern.period;
  return s.touch_down + 0.5 * settings_.pattern.stanceDuration(s.leg);
}

void Gait::planStep(PlannedStep& s, const Eigen::Vector3d& start, const Eigen::Vector2d& feedback,
                    const FootPositions& planned_feet) {
  s.start = start;
  const PlanarPose at = frame_.predict(anchorTime(s));
  const Eigen::Vector2d ideal = at.toWorld(footprint_[s.leg]);
  if (!on_terrain_) {
    // The foot centre keeps its height at the start (flat ground), whatever it was measured at
    // since: the paper's footholds.
    s.nominal = Eigen::Vector3d(ideal.x(), ideal.y(), above_ground_[s.leg]);
    s.target = s.nominal;
    s.target.head<2>() += feedback;
    return;
  }
  const HeightMap& map = terrain_.map;
  const double above = above_ground_[s.leg];
  s.nominal = Eigen::Vector3d(ideal.x(), ideal.y(), map.height(ideal) + above);
  // The region this foothold completes: the stance of the next step lifting off after this one
  // lands (the feet planned so far, with this candidate), which must keep the margin.
  int next = -1;
  for (int i = 0; i < step_count_; ++i)
    if (stepAt(i).lift_off >= s.touch_down - kSameTime && stepAt(i).leg != s.leg) {
      next = i;
      break;
    }
  LegSet stance = LegSet::all(legs_);
  if (next >= 0) {
    const double at_lift = stepAt(next).lift_off;
    for (int i = 0; i < step_count_; ++i) {
      const PlannedStep& o = stepAt(i);
      if (o.lift_off <= at_lift + kSameTime && o.touch_down > at_lift + kSameTime) stance.erase(o.leg);
    }
  }
  FootPositions feet = planned_feet;
  const auto keepsMargin = [&](const Eigen::Vector3d& c) {
    if (next < 0) return true;  // a final stand has every foot down
    feet[s.leg] = c;
    return SupportPolygon::ofFeet(feet, stance, settings_.soles, at.yaw).inradius() >= settings_.stability_margin;
  };
  // A step down (judged at the nominal foothold): see StepDownRules above. "Front": ahead of the
  // feet's centroid along the heading.
  FootholdOptions options = terrain_.footholds;
  Eigen::Vector2d aim = ideal + feedback;
  const StepDownRules& rules = terrain_.step_down;
  if (rules.enabled && start.z() - (map.height(ideal) + above) > kStepDown) {
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    for (const Eigen::Vector2d& r : footprint_) centre += r / legs_;
    if (footprint_[s.leg].x() > centre.x())
      aim += rules.front_reach * Eigen::Vector2d(std::cos(at.yaw), std::sin(at.yaw));
    else
      options.wall_radius = std::min(options.wall_radius, rules.hind_wall_radius);
  }
  const std::optional<Eigen::Vector3d> chosen = foothold_search_.choose(map, aim, options, keepsMargin);
  if (chosen) {
    s.target = Eigen::Vector3d(chosen->x(), chosen->y(), chosen->z() + above);
  } else {
    ++degradation_.foothold_fallbacks;
    s.target = Eigen::Vector3d(aim.x(), aim.y(), map.height(aim) + above);
    if (checking_ && failure_.empty()) {
      std::ostringstream os;
      os << "terrain: no flat foothold that keeps the COG margin within (" << terrain_.footholds.search_forward << ", "
         << terrain_.footholds.search_sideways << ") m of leg " << s.leg << "'s nominal foothold (" << ideal.x() << ", "
         << ideal.y() << ") in cycle " << s.cycle;
      failure_ = os.str();
    }
  }
}

void Gait::replan(double t, const FootPositions& measured_feet, const Eigen::Vector2d& cog_velocity) {
  if (measured_feet.size() != legs_) {
    ++degradation_.rejected_measurements;
    return;
  }
  for (const Eigen::Vector3d& f : measured_feet)
    if (!f.allFinite()) {
      ++degradation_.rejected_measurements;
      return;
    }
  frame_.advanceTo(t);
  // Landed steps leave the queue; their feet stand where they were planned to land until measured.
  // (Events within kSameTime of t are at t, here as in buildModes and phase().)
  while (step_count_ > 0 && stepAt(0).touch_down <= t + kSameTime) {
    const PlannedStep& done = stepAt(0);
    stand_[done.leg] = done.target;
    if (static_cast<int>(landed_.size()) == kLandedHistory) landed_.erase(landed_.begin());
    landed_.push_back(done);
    step_head_ = (step_head_ + 1) % static_cast<int>(steps_.size());
    --step_count_;
  }
  // Legs in the air now (the queue holds each leg's swings in order).
  LegSet swinging;
  for (int i = 0; i < step_count_; ++i) {
    PlannedStep& s = stepAt(i);
    if (s.lift_off <= t + kSameTime) {
      s.started = true;
      swinging.insert(s.leg);
    }
  }
  for (int leg = 0; leg < legs_; ++leg)
    if (!swinging.contains(leg)) stand_[leg] = measured_feet[leg];

  // Open-ended walks: stop after a whole cycle at a zero command, start again on a command.
  const bool zero = frame_.filter().target().isZero(kZeroCommand) && frame_.velocity().isZero(kZeroCommand);
  if (!zero) zero_command_since_ = std::numeric_limits<double>::infinity();
  else if (!std::isfinite(zero_command_since_)) zero_command_since_ = t;
  if (settings_.cycles == 0) {
    if (walking_ && zero) {
      // At a cycle's start with a zero command held since the previous one's: cancel what has
      // not lifted off.
      double cycle_start = -std::numeric_limits<double>::infinity();
      for (int i = 0; i < step_count_; ++i)
        if (!stepAt(i).started) {
          cycle_start = stepAt(i).cycle_start;
          break;
        }
      if (std::isfinite(cycle_start) && cycle_start <= t + kSameTime &&
          zero_command_since_ <= cycle_start - settings_.pattern.period + kSameTime) {
        int kept = 0;
        for (int i = 0; i < step_count_; ++i)
          if (stepAt(i).started) stepAt(kept++) = stepAt(i);
        step_count_ = kept;
        walking_ = false;
      }
    } else if (!walking_ && !zero) {
      walking_ = true;
      const double lead = balance_.dynamic() ? kLeadIn / balance_.omega() : 0.0;
      // After the swings still under way, and a lead-in for the dynamic plan.
      double after = t;
      for (int i = 0; i < step_count_; ++i) after = std::max(after, stepAt(i).touch_down);
      next_cycle_start_ = after + lead;
    }
  }
  generateSteps(t + horizon_);

  // Pending steps from the command and the state, in lift-off order: each starts where its leg
  // stands before it (measured, or the previous step's target) and lands on its foothold.
  Eigen::Vector2d feedback = Eigen::Vector2d::Zero();
  if (settings_.footsteps.velocity_feedback > 0.0 && cog_velocity.allFinite()) {
    feedback = settings_.footsteps.velocity_feedback * (cog_velocity - balance_.cog(t).velocity);
    const double n = feedback.norm();
    if (n > settings_.footsteps.max_feedback) feedback *= settings_.footsteps.max_feedback / n;
  }
  FootPositions planned = stand_;
  for (int i = 0; i < step_count_; ++i) {
    PlannedStep& s = stepAt(i);
    if (!s.started) planStep(s, planned[s.leg], feedback, planned);
    planned[s.leg] = s.target;
  }
  if (on_terrain_) {
    for (int i = 0; i < step_count_; ++i) {
      PlannedStep& s = stepAt(i);
      if (s.started || (s.start == s.apex_start && s.target == s.apex_target)) continue;
      SwingClearance swing = terrain_.swing;
      // A foot changing height by more than 5 cm (the barrier, the mesa) rises over 0.45 of its
      // swing, so that it drops in 0.34 s rather than 0.23 s: measured on the mesa with method 1,
      // a 10.7 cm drop in 0.23 s unloaded the diagonal hind foot and the body fell 4 cm onto it.
      // The horizontal motion starts halfway up either way.
      const double rise = std::abs(s.target.z() - s.start.z()) > 0.05 ? std::max(swing.timing.rise, 0.45) : swing.timing.rise;
      swing.timing = {rise, 0.5 * rise};
      const StepOverPlan plan = planStepOver(terrain_.map, s.start, s.target, s.touch_down - s.lift_off, swing);
      s.apex = plan.apex;
      s.timing = plan.timing;
      s.apex_start = s.start;
      s.apex_target = s.target;
    }
  }

  buildModes(t);
  const double margin = balance_.plan(t, std::span<const SupportMode>(modes_.data(), mode_count_));
  if (margin < settings_.stability_margin) {
    ++degradation_.reduced_margins;
    degradation_.smallest_margin = std::min(degradation_.smallest_margin, margin);
  }
  const BalancePlan::Tightest& tight = balance_.tightest();
  if (checking_ && failure_.empty() && tight.room < settings_.stability_margin) {
    std::ostringstream os;
    os << "impossible gait: the support region of legs";
    const char* sep = " ";
    for (int leg = 0; leg < legs_; ++leg)
      if (tight.stance.contains(leg)) {
        os << sep << leg;
        sep = ", ";
      }
    os << " at t = " << tight.start << " s has inradius " << tight.room << " < margin " << settings_.stability_margin;
    failure_ = os.str();
  }
  if (on_terrain_) planPosture(t);

  // The next re-plan: the next lift-off, touch-down or cycle start after t.
  next_event_ = std::numeric_limits<double>::infinity();
  for (int i = 0; i < step_count_; ++i) {
    const PlannedStep& s = stepAt(i);
    if (s.lift_off > t + kSameTime) next_event_ = std::min(next_event_, s.lift_off);
    else if (s.touch_down > t + kSameTime) next_event_ = std::min(next_event_, s.touch_down);
  }
  if (walking_ && next_cycle_start_ > t + kSameTime) next_event_ = std::min(next_event_, next_cycle_start_);
  // The first cycle after a stand starts a move of the COG (a mode boundary).
  for (int i = 0; i < step_count_; ++i)
    if (stepAt(i).cycle_start > t + kSameTime) next_event_ = std::min(next_event_, stepAt(i).cycle_start);
  last_replan_ = t;
}

void Gait::buildModes(double now) {
  // The contact events ahead, in time order: lift-offs and touch-downs of the queued steps, and
  // the start of the first cycle after a stand (the COG's move begins there, not before).
  struct Event {
    double time;
    int step;      // −1: a cycle start
    bool lift_off;
  };
  FixedVector<Event, 2 * 8 * kMaxLegs + 2> events;  // a bound checked below
  const auto add = [&](const Event& e) {
    if (events.size() == events.capacity()) return;
    int i = events.size();
    events.push_back(e);
    while (i > 0 && events[i - 1].time > e.time) {
      events[i] = events[i - 1];
      --i;
    }
    events[i] = e;
  };
  LegSet stance = LegSet::all(legs_);
  FootPositions feet = stand_;
  double walk_start = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < step_count_; ++i) {
    const PlannedStep& s = stepAt(i);
    if (s.lift_off <= now + kSameTime && s.touch_down > now + kSameTime) {
      stance.erase(s.leg);
      feet[s.leg] = s.target;
    }
    if (s.lift_off > now + kSameTime) add({s.lift_off, i, true});
    if (s.touch_down > now + kSameTime) add({s.touch_down, i, false});
    if (i == 0 || stepAt(i - 1).cycle_start != s.cycle_start) {
      // A cycle that starts after a stand: no step of the previous cycle lands after its start.
      bool after_stand = true;
      for (int j = 0; j < i; ++j)
        if (stepAt(j).touch_down > s.cycle_start + kSameTime) after_stand = false;
      if (after_stand && !landed_.empty() && landed_.back().cycle == s.cycle - 1 &&
          landed_.back().touch_down >= s.cycle_start - kSameTime)
        after_stand = false;  // the previous cycle ended exactly at this one's start: walking on
      if (after_stand && s.cycle_start > now + kSameTime && std::isnan(walk_start)) walk_start = s.cycle_start;
    }
  }
  if (!std::isnan(walk_start)) add({walk_start, -1, false});

  mode_count_ = 0;
  const int capacity = static_cast<int>(modes_.size());
  SupportMode current;
  current.start = now;
  current.stance = stance;
  current.feet = feet;
  current.yaw = frame_.pose().yaw;
  for (int e = 0; e < events.size() && mode_count_ + 1 < capacity;) {
    const double time = events[e].time;
    current.end = time;
    modes_[mode_count_++] = current;
    current.start = time;
    current.yaw = frame_.predict(time).yaw;
    for (; e < events.size() && events[e].time <= time + kSameTime; ++e) {
      if (events[e].step < 0) continue;
      const PlannedStep& s = stepAt(events[e].step);
      if (events[e].lift_off) {
        current.stance.erase(s.leg);
        current.feet[s.leg] = s.target;  // where it will stand
      } else {
        current.stance.insert(s.leg);
      }
    }
  }
  current.end = std::numeric_limits<double>::infinity();
  current.final_stand = !walking_ && current.allDown(legs_);
  modes_[mode_count_++] = current;
}

void Gait::planPosture(double now) {
  // Terrain: per mode in which a leg swings, the COG height above the start's and the base pitch
  // from the feet the mode stands on once its swings have landed (a SupportMode holds the
  // swinging legs at their targets), held while it lasts and moved by σ in the all-feet-down
  // mode before it, over at least 0.3 s centred on a shorter one: at 1.2 s cycles the shift is
  // 0.09 s, and a 1.5 cm drop of the COG height by σ over it asks (10/√3) · 0.015 / 0.09² =
  // 10.7 m/s², a free fall (measured: method 1 on the barrier, all three stance feet unloaded for
  // 80 ms while the body dropped 6.6 cm); over 0.3 s: 0.96 m/s².
  constexpr double kMinPostureMove = 0.3;  // s
  const double heading = frame_.pose().yaw;
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& r : footprint_) centre += r / legs_;
  // The posture of hold mode m (its feet after landing), the pitch raised while a front foot
  // steps down in it.
  const auto holdValue = [&](int m, int which) {
    const SupportMode& mode = modes_[m];
    if (which == 0) return meanHeight(mode.feet) - z0_;
    double pitch = std::clamp(-std::atan(foreAftSlope(mode.feet, heading)) + std::atan(slope0_), -terrain_.max_pitch,
                              terrain_.max_pitch);
    if (terrain_.step_down.enabled)
      for (int leg = 0; leg < legs_; ++leg) {
        if (mode.stance.contains(leg) || !(footprint_[leg].x() > centre.x())) continue;
        const double before = m > 0 ? modes_[m - 1].feet[leg].z() : stand_[leg].z();
        if (before - mode.feet[leg].z() > kStepDown) pitch = std::max(pitch, terrain_.step_down.front_pitch);
      }
    return pitch;
  };
  // The shortest move: the spacing of holds (a slot of the crawl, half a cycle of a trot).
  FixedVector<double, kMaxLegs> phases;
  for (int leg = 0; leg < legs_; ++leg) {
    bool seen = false;
    for (double q : phases) seen = seen || std::abs(q - settings_.pattern.lift_off[leg]) < 1e-12;
    if (!seen && settings_.pattern.swing[leg] > 0.0) phases.push_back(settings_.pattern.lift_off[leg]);
  }
  const double spacing = settings_.pattern.period / std::max(1, phases.size());

  // A move under way (begun before now, e.g. centred on the shift that starts now) is kept.
  int carried = -1;
  for (int k = 0; k < posture_count_; ++k)
    if (posture_[k].moves && posture_[k].t0 < now && now < posture_[k].t1) carried = k;
  double at[2] = {posture(now, 0), posture(now, 1)};
  int count = 0;
  if (carried >= 0) {
    posture_[count++] = posture_[carried];
    at[0] = posture_[0].to[0];
    at[1] = posture_[0].to[1];
  }
  const double carried_end = carried >= 0 ? posture_[0].t1 : -std::numeric_limits<double>::infinity();
  for (int m = 0; m < mode_count_; ++m) {
    const SupportMode& mode = modes_[m];
    const double t0 = std::max(mode.start, now);
    const bool move = mode.allDown(legs_) && (mode.final_stand || (m + 1 < mode_count_ && !modes_[m + 1].allDown(legs_)));
    if (!mode.allDown(legs_)) {
      if (m > 0 || carried < 0) {
        if (m > 0) {
          at[0] = holdValue(m, 0);
          at[1] = holdValue(m, 1);
        }
      }
      posture_[count++] = {t0, mode.end, {at[0], at[1]}, {at[0], at[1]}, false};
    } else if (move) {
      const double target[2] = {mode.final_stand ? holdValue(m, 0) : holdValue(m + 1, 0),
                                mode.final_stand ? holdValue(m, 1) : holdValue(m + 1, 1)};
      const double t1 = mode.final_stand ? t0 + final_move_ : mode.end;
      const double length = std::max(t1 - t0, std::min(spacing, kMinPostureMove));
      // Centred on the mode, but never begun before now (the walk's first move).
      const double begin = std::max(0.5 * (t0 + t1) - 0.5 * length, now);
      if (carried_end <= t0 && count < static_cast<int>(posture_.size()))
        posture_[count++] = {begin, begin + length, {at[0], at[1]}, {target[0], target[1]}, true};
      at[0] = target[0];
      at[1] = target[1];
      if (mode.final_stand) posture_[count++] = {t1, mode.end, {at[0], at[1]}, {at[0], at[1]}, false};
    } else {
      posture_[count++] = {t0, mode.end, {at[0], at[1]}, {at[0], at[1]}, false};
    }
    if (count + 2 > static_cast<int>(posture_.size())) break;
  }
  posture_count_ = count;
}

double Gait::posture(double t, int which) const {
  if (!on_terrain_) return 0.0;
  if (posture_count_ == 0) return 0.0;
  // A move covering t decides (moves are centred on their shift and may reach into the holds
  // around it); else the last rest begun by t.
  const PosturePiece* rest = &posture_[0];
  for (int k = 0; k < posture_count_; ++k) {
    const PosturePiece& p = posture_[k];
    if (p.moves && p.t0 <= t && t <= p.t1)
      return p.from[which] + minimumJerk((t - p.t0) / (p.t1 - p.t0)).value * (p.to[which] - p.from[which]);
    if (!p.moves && p.t0 <= t) rest = &p;
  }
  if (t < rest->t0) {
    // Before every rest: after the last move that ended by t, or the first piece's start value.
    const PosturePiece* moved = nullptr;
    for (int k = 0; k < posture_count_; ++k)
      if (posture_[k].moves && posture_[k].t1 < t) moved = &posture_[k];
    return moved ? moved->to[which] : posture_[0].from[which];
  }
  // A rest that began before a move which has ended since: the move's end value.
  double value = rest->from[which];
  for (int k = 0; k < posture_count_; ++k)
    if (posture_[k].moves && posture_[k].t1 < t && posture_[k].t1 > rest->t0) value = posture_[k].to[which];
  return value;
}

GaitPhase Gait::phase(double t) const {
  GaitPhase ph;
  ph.stance = LegSet::all(legs_);
  ph.swing_start.resize(legs_, 0.0);
  ph.swing_end.resize(legs_, 0.0);
  ph.progress.resize(legs_, 0.0);
  long events = 2 * static_cast<long>(landed_.size());
  for (int i = 0; i < step_count_; ++i) {
    const PlannedStep& s = steps_[(step_head_ + i) % steps_.size()];
    events += (s.lift_off <= t) + (s.touch_down <= t);
    if (s.lift_off <= t && t < s.touch_down) {
      ph.stance.erase(s.leg);
      ph.swinging.insert(s.leg);
      ph.swing_start[s.leg] = s.lift_off;
      ph.swing_end[s.leg] = s.touch_down;
      double progress = (t - s.lift_off) / (s.touch_down - s.lift_off);
      if (progress >= 1.0) progress = std::nextafter(1.0, 0.0);
      ph.progress[s.leg] = std::max(progress, 0.0);
    }
  }
  ph.mode = events;
  ph.walking = step_count_ > 0;
  return ph;
}

SwingTrajectory Gait::swing(const PlannedStep& s) const {
  const double duration = s.touch_down - s.lift_off;
  if (on_terrain_) return SwingTrajectory::stepOver(s.start, s.target, s.apex, s.lift_off, duration, s.timing);
  return SwingTrajectory(s.start, s.target, settings_.lift_height, s.lift_off, duration);
}

SplinePoint3d Gait::foot(int leg, double t) const {
  SplinePoint3d out;
  out.position = stand_[leg];
  for (int i = 0; i < step_count_; ++i) {
    const PlannedStep& s = steps_[(step_head_ + i) % steps_.size()];
    if (s.leg != leg || s.lift_off > t) continue;
    if (t < s.touch_down) return swing(s).evaluate(t);
    out.position = s.target;  // landed since the last re-plan
  }
  return out;
}

Gait::Heading Gait::heading() const {
  return {frame_.pose().yaw, frame_.velocity().wz, frame_.acceleration().wz};
}

double Gait::endTime() const {
  if (settings_.cycles == 0) return std::numeric_limits<double>::infinity();
  const GaitPattern& p = settings_.pattern;
  double last = 0.0;
  for (int leg = 0; leg < legs_; ++leg) last = std::max(last, p.lift_off[leg] + p.swing[leg]);
  return (settings_.cycles - 1 + last) * p.period + final_move_;
}

void Gait::checkPlan() {
  // The walk ahead with ideal tracking (the feet where planned), re-planned at every event as
  // the walk will: every region must keep the margin and (terrain) every step find a foothold.
  Gait dry = *this;
  dry.checking_ = true;
  const int cycles = settings_.cycles > 0 ? settings_.cycles : 2;
  const double until = (cycles + 1) * settings_.pattern.period;
  FootPositions feet = stand_;
  double t = start_time_;
  dry.replan(t, feet);
  for (int guard = 0; guard < 1000000 && dry.next_event_ <= until; ++guard) {
    if (!dry.failure_.empty()) break;
    t = dry.next_event_;
    for (int leg = 0; leg < legs_; ++leg) feet[leg] = dry.foot(leg, t).position;
    dry.replan(t, feet);
  }
  if (!dry.failure_.empty()) throw InvalidArgument(dry.failure_);
}

}  // namespace legik
