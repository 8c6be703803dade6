#include "legik/sim/robustness.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>

#include "legik/error.hpp"
#include "legik/sim/parallel_for.hpp"
#include "legik/locomotion/gait_schedule.hpp"

namespace legik::sim {

const char* toString(PushPhase phase) { return phase == PushPhase::MidSwing ? "mid_swing" : "four_leg_stance"; }

void RobustnessSettings::validate() const {
  auto positive = [](double x, const char* what) {
    if (!std::isfinite(x) || x <= 0) throw InvalidArgument(std::string("robustness: ") + what + " must be finite and > 0");
  };
  positive(push_duration, "push duration");
  positive(max_force, "max force");
  positive(min_friction, "min friction");
  positive(max_friction, "max friction");
  if (min_friction >= max_friction) throw InvalidArgument("robustness: min friction must be below max friction");
  if (force_iterations < 1 || force_iterations > 20 || friction_iterations < 0 || friction_iterations > 20)
    throw InvalidArgument("robustness: iterations must be in 1..20 (friction 0..20)");
  if (directions_deg.empty() || phases.empty()) throw InvalidArgument("robustness: no direction or phase to try");
  for (double d : directions_deg)
    if (!std::isfinite(d)) throw InvalidArgument("robustness: directions must be finite");
  if (push_quarter < 0 || cycles < 1 || push_quarter >= 4 * cycles)
    throw InvalidArgument("robustness: the pushed quarter must lie inside the walk");
  if (threads < 0) throw InvalidArgument("robustness: threads must be >= 0");
}

double pushTime(const GaitParameters& gait, PushPhase phase, int quarter) {
  const GaitSchedule schedule(gait);
  return phase == PushPhase::MidSwing ? schedule.liftOffTime(quarter) + 0.5 * schedule.swingDuration()
                                      : schedule.shiftStart(quarter) + 0.5 * schedule.shiftDuration();
}

bool walksWithoutFalling(const RobotDescription& robot, const WalkSettings& settings) {
  WalkSimulation walk(robot, settings);
  return !walk.run().fell;
}


RobustnessReport measureRobustness(const RobotDescription& robot, const WalkSettings& base,
                                   const RobustnessSettings& study) {
  study.validate();
  WalkSettings settings = base;
  settings.gait.cycles = study.cycles;
  settings.distortion_every = 0;  // a diagnostic: not needed to know whether it falls
  settings.pushes.clear();
  settings.validate();
  WalkSimulation probe(robot, settings);  // validates the robot and gait once, before any thread

  RobustnessReport report;
  report.controller = toString(settings.controller.method);
  for (PushPhase phase : study.phases)
    for (double direction : study.directions_deg) {
      PushResult r;
      r.direction_deg = direction;
      r.phase = phase;
      r.push_time = pushTime(settings.gait, phase, study.push_quarter);
      report.pushes.push_back(r);
    }
  std::atomic<int> walks{0};
  // Bisection on the force magnitude: survived at `lo` (0 always: the unpushed walk is checked
  // below), fell at `hi` (or hi = max_force never failed).
  parallelFor(static_cast<int>(report.pushes.size()), study.threads, [&](int i) {
    PushResult& r = report.pushes[i];
    const double angle = r.direction_deg * std::numbers::pi / 180.0;
    auto survives = [&](double force) {
      WalkSettings s = settings;
      s.pushes.push_back({r.push_time, force * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0), study.push_duration});
      ++walks;
      return walksWithoutFalling(robot, s);
    };
    double lo = 0.0, hi = study.max_force;
    if (survives(hi)) {
      r.largest_survived = hi;
      r.smallest_failed = std::numeric_limits<double>::infinity();
      return;
    }
    for (int k = 0; k < study.force_iterations; ++k) {
      const double mid = 0.5 * (lo + hi);
      (survives(mid) ? lo : hi) = mid;
    }
    r.largest_survived = lo;
    r.smallest_failed = hi;
  });
  report.min_survived = std::numeric_limits<double>::infinity();
  for (const PushResult& r : report.pushes) report.min_survived = std::min(report.min_survived, r.largest_survived);

  // Friction: bisection between a floor that walks (max) and one that does not (min).
  auto walks_on = [&](double mu) {
    WalkSettings s = settings;
    s.floor_friction = mu;
    ++walks;
    return walksWithoutFalling(robot, s);
  };
  double lo = study.min_friction, hi = study.max_friction;
  if (!walks_on(hi)) {
    report.lowest_friction = std::numeric_limits<double>::infinity();  // not even the highest
  } else if (walks_on(lo)) {
    report.lowest_friction = lo;
  } else {
    for (int k = 0; k < study.friction_iterations; ++k) {
      const double mid = 0.5 * (lo + hi);
      (walks_on(mid) ? hi : lo) = mid;
    }
    report.lowest_friction = hi;
  }
  report.walks = walks;
  return report;
}

}  // namespace legik::sim
