#include "legik/sim/robustness.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <utility>
#include <nlohmann/json.hpp>
#include <vector>

#include "legik/error.hpp"
#include "legik/sim/parallel_for.hpp"

namespace legik::sim {

const char* toString(PushPhase phase) { return phase == PushPhase::MidSwing ? "mid_swing" : "four_leg_stance"; }

void RobustnessSettings::validate() const {
  auto positive = [](double x, const char* what) {
    if (!std::isfinite(x) || x <= 0) throw InvalidArgument(std::string("robustness: ") + what + " must be finite and > 0");
  };
  positive(push_duration, "push duration");
  positive(max_dv, "max velocity change");
  positive(min_friction, "min friction");
  positive(max_friction, "max friction");
  if (min_friction >= max_friction) throw InvalidArgument("robustness: min friction must be below max friction");
  if (iterations < 1 || iterations > 20 || friction_iterations < 0 || friction_iterations > 20)
    throw InvalidArgument("robustness: iterations must be in 1..20 (friction 0..20)");
  if (directions_deg.empty() || phases.empty()) throw InvalidArgument("robustness: no direction or phase to try");
  for (double d : directions_deg)
    if (!std::isfinite(d)) throw InvalidArgument("robustness: directions must be finite");
  if (push_step < 0 || cycles < 1) throw InvalidArgument("robustness: the pushed step must lie inside the walk");
  if (threads < 0) throw InvalidArgument("robustness: threads must be >= 0");
}

double pushTime(const GaitPattern& pattern, PushPhase phase, int step) {
  // The walk's lift-offs in time order: cycle c's at (c + φ_i) T, each leg once per cycle.
  const int n = pattern.legCount();
  std::vector<std::pair<double, int>> lifts;  // (phase, leg)
  for (int leg = 0; leg < n; ++leg)
    if (pattern.swing[leg] > 0.0) lifts.emplace_back(pattern.lift_off[leg], leg);
  if (lifts.empty()) return 0.0;
  std::sort(lifts.begin(), lifts.end());
  const int per_cycle = static_cast<int>(lifts.size());
  const double T = pattern.period;
  const double lift = (step / per_cycle + lifts[step % per_cycle].first) * T;
  const int leg = lifts[step % per_cycle].second;
  if (phase == PushPhase::MidSwing) return lift + 0.5 * pattern.swingDuration(leg);
  // The last touch-down at or before this lift-off (this cycle's or the previous one's swings).
  double last_down = -std::numeric_limits<double>::infinity();
  for (int other = 0; other < n; ++other)
    for (int c : {step / per_cycle - 1, step / per_cycle}) {
      const double down = (c + pattern.lift_off[other] + pattern.swing[other]) * T;
      if (pattern.swing[other] > 0.0 && down <= lift + 1e-12) last_down = std::max(last_down, down);
    }
  const double gap = std::isfinite(last_down) ? lift - std::max(last_down, 0.0) : lift;
  return lift - 0.5 * std::max(gap, 0.0);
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
  const GaitPattern pattern = gaitPatternFor(robot, probe.model(), settings);

  RobustnessReport report;
  report.controller = toString(settings.controller.method);
  report.control = toString(settings.control);
  for (PushPhase phase : study.phases)
    for (double direction : study.directions_deg) {
      PushResult r;
      r.direction_deg = direction;
      r.phase = phase;
      r.push_time = pushTime(pattern, phase, study.push_step);
      report.pushes.push_back(r);
    }
  std::atomic<int> walks{0};
  report.mass = probe.model().totalMass();
  report.push_duration = study.push_duration;
  // Bisection on Δv: survived at `lo` (0 always: the unpushed walk is checked below), fell at
  // `hi` (or hi = max_dv never failed). The force on the base that gives the whole robot Δv over
  // the push: m Δv / d (the ground's reaction during the push is the walk's answer to it).
  const double force_per_dv = report.mass / study.push_duration;
  parallelFor(static_cast<int>(report.pushes.size()), study.threads, [&](int i) {
    PushResult& r = report.pushes[i];
    const double angle = r.direction_deg * std::numbers::pi / 180.0;
    auto survives = [&](double dv) {
      WalkSettings s = settings;
      s.pushes.push_back({r.push_time, force_per_dv * dv * Eigen::Vector3d(std::cos(angle), std::sin(angle), 0.0), study.push_duration});
      ++walks;
      return walksWithoutFalling(robot, s);
    };
    double lo = 0.0, hi = study.max_dv;
    if (survives(hi)) {
      lo = hi;
      hi = std::numeric_limits<double>::infinity();
    } else {
      for (int k = 0; k < study.iterations; ++k) {
        const double mid = 0.5 * (lo + hi);
        (survives(mid) ? lo : hi) = mid;
      }
    }
    r.largest_dv = lo;
    r.smallest_failed_dv = hi;
    r.largest_force = force_per_dv * lo;
    r.largest_impulse = report.mass * lo;
  });
  report.min_dv = std::numeric_limits<double>::infinity();
  for (const PushResult& r : report.pushes) report.min_dv = std::min(report.min_dv, r.largest_dv);
  report.min_force = force_per_dv * report.min_dv;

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

RobustnessReport measureRobustness(const RobotDescription& robot, const WalkOptions& o, BalanceMethod method,
                                   const RobustnessSettings& study) {
  WalkOptions options = o;
  options.cycles = study.cycles;
  return measureRobustness(robot, makeSettings(robot, options, method), study);
}

std::string robustnessJson(const std::vector<RobustnessReport>& reports) {
  nlohmann::json all = nlohmann::json::array();
  for (const RobustnessReport& r : reports) {
    nlohmann::json pushes = nlohmann::json::array();
    for (const PushResult& p : r.pushes)
      pushes.push_back({{"direction_deg", p.direction_deg},
                        {"phase", toString(p.phase)},
                        {"push_time_s", p.push_time},
                        {"largest_dv_m_s", p.largest_dv},
                        {"smallest_failed_dv_m_s", std::isfinite(p.smallest_failed_dv) ? nlohmann::json(p.smallest_failed_dv) : nlohmann::json(nullptr)},
                        {"largest_impulse_N_s", p.largest_impulse},
                        {"largest_survived_N", p.largest_force}});
    all.push_back({{"controller", r.controller},
                   {"control", r.control},
                   {"mass_kg", r.mass},
                   {"push_duration_s", r.push_duration},
                   {"pushes", pushes},
                   {"min_dv_m_s", r.min_dv},
                   {"min_survived_N", r.min_force},
                   {"lowest_friction", std::isfinite(r.lowest_friction) ? nlohmann::json(r.lowest_friction) : nlohmann::json(nullptr)},
                   {"walks", r.walks}});
  }
  return all.dump(2);
}

}  // namespace legik::sim
