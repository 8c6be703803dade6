#include "legik/terrain/swing_clearance.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "legik/locomotion/quintic_spline.hpp"

namespace legik {

double footClearance(const HeightMap& map, const Eigen::Vector3d& p, double radius) {
  return p.z() - radius - map.maxHeightWithin(p.head<2>(), radius);
}

namespace {

constexpr int kSamples = 200;
constexpr double kSafety = 0.001;  // m, on the radius and on the clearance (see the header)

// The height the foot centre needs at each sample s = k / kSamples of a step-over with this
// lead (−inf where the ground does not count: near the footholds or an empty map). The
// horizontal path depends on the lead only, not on the rise: planStepOver's grid reads the
// map once per lead instead of once per timing (the map dominates the cost: ~80 bilinear
// heights per sample).
using GroundProfile = std::array<double, kSamples>;

void groundUnderPath(const HeightMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                     const SwingClearance& o, double lead, GroundProfile& needed) {
  const double h0 = lead, move = 1.0 - 2.0 * lead;
  needed.fill(-std::numeric_limits<double>::infinity());
  if (map.empty()) return;
  for (int k = 1; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / kSamples;
    const Eigen::Vector2d xy = start.head<2>() + minimumJerk((s - h0) / move).value * (target - start).head<2>();
    if ((xy - start.head<2>()).norm() < o.endpoint_radius || (xy - target.head<2>()).norm() < o.endpoint_radius)
      continue;
    needed[k] = map.maxHeightWithin(xy, o.foot_radius + kSafety) + o.foot_radius + o.clearance + kSafety;
  }
}

// The lowest apex over `needed` for this rise (and at least min_lift above the higher foothold).
double apexOver(const GroundProfile& needed, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                const SwingClearance& o, double rise) {
  double apex = std::max(start.z(), target.z()) + o.min_lift;
  for (int k = 1; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / kSamples;
    // z(s) = from + (apex − from) v(s), with v the rise (or, reversed, the descent) profile.
    const bool down = s > 0.5;
    const double from = down ? target.z() : start.z();
    const double v = minimumJerk(down ? (1.0 - s) / rise : s / rise).value;
    if (needed[k] <= from) continue;
    if (v > 1e-9) apex = std::max(apex, from + (needed[k] - from) / v);
  }
  return apex;
}

}  // namespace

double stepOverApex(const HeightMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                    const SwingClearance& o) {
  GroundProfile needed;
  groundUnderPath(map, start, target, o, o.timing.lead, needed);
  return apexOver(needed, start, target, o, o.timing.rise);
}

double stepOverPeakAcceleration(const Eigen::Vector3d& start, const Eigen::Vector3d& target, double apex,
                                double duration, const StepOverTiming& timing) {
  const double peak = 10.0 / std::sqrt(3.0);  // max |σ''| of the minimum-jerk σ on [0, 1]
  const double up = timing.rise * duration, across = (1.0 - 2.0 * timing.lead) * duration;
  const double vertical = peak * std::max(apex - start.z(), apex - target.z()) / (up * up);
  const double horizontal = peak * (target - start).head<2>().norm() / (across * across);
  return std::max(vertical, horizontal);
}

StepOverPlan planStepOver(const HeightMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                          double duration, const SwingClearance& options) {
  StepOverPlan best{options.timing, stepOverApex(map, start, target, options)};
  double least = stepOverPeakAcceleration(start, target, best.apex, duration, best.timing);
  if (least <= options.max_acceleration) return best;
  SwingClearance o = options;
  std::array<GroundProfile, 5> needed;  // one map pass per lead (groundUnderPath); 8 kB of stack
  for (int j = 1; j <= 5; ++j) groundUnderPath(map, start, target, o, 0.05 * j, needed[j - 1]);
  for (int i = 0; i <= 4; ++i) {
    for (int j = 1; j <= 5; ++j) {
      o.timing = {0.3 + 0.05 * i, 0.05 * j};
      const double apex = apexOver(needed[j - 1], start, target, o, o.timing.rise);
      const double a = stepOverPeakAcceleration(start, target, apex, duration, o.timing);
      if (a < least) {
        least = a;
        best = {o.timing, apex};
      }
    }
  }
  return best;
}

}  // namespace legik
