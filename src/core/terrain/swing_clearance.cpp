#include "legik/terrain/swing_clearance.hpp"

#include <algorithm>

#include "legik/locomotion/quintic_spline.hpp"

namespace legik {

double footClearance(const HeightMap& map, const Eigen::Vector3d& p, double radius) {
  return p.z() - radius - map.maxHeightWithin(p.head<2>(), radius);
}

double stepOverApex(const HeightMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                    const SwingClearance& o) {
  constexpr int kSamples = 200;
  constexpr double kSafety = 0.001;  // m, on the radius and on the clearance (see the header)
  double apex = std::max(start.z(), target.z()) + o.min_lift;
  if (map.empty()) return apex;
  const double h0 = 0.5 * o.rise, move = 1.0 - o.rise;
  for (int k = 1; k < kSamples; ++k) {
    const double s = static_cast<double>(k) / kSamples;
    const Eigen::Vector2d xy = start.head<2>() + minimumJerk((s - h0) / move).value * (target - start).head<2>();
    if ((xy - start.head<2>()).norm() < o.endpoint_radius || (xy - target.head<2>()).norm() < o.endpoint_radius)
      continue;
    // z(s) = from + (apex − from) v(s), with v the rise (or, reversed, the descent) profile.
    const bool down = s > 0.5;
    const double from = down ? target.z() : start.z();
    const double v = minimumJerk(down ? (1.0 - s) / o.rise : s / o.rise).value;
    const double needed = map.maxHeightWithin(xy, o.foot_radius + kSafety) + o.foot_radius + o.clearance + kSafety;
    if (needed <= from) continue;
    if (v > 1e-9) apex = std::max(apex, from + (needed - from) / v);
  }
  return apex;
}

}  // namespace legik
