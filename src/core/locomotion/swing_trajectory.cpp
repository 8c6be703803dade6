#include "legik/locomotion/swing_trajectory.hpp"

namespace legik {

ScalarProfile liftBump(double s) {
  if (!(s > 0.0) || s >= 1.0) return {0.0, 0.0, 0.0};
  // With u = s(1 − s): b = 64u³, b' = 192u²(1 − 2s), b'' = 384u((1 − 2s)² − u).
  const double u = s * (1.0 - s);
  const double w = 1.0 - 2.0 * s;
  return {64.0 * u * u * u, 192.0 * u * u * w, 384.0 * u * (w * w - u)};
}

SplinePoint3d SwingTrajectory::evaluate(double t) const {
  SplinePoint3d p = line_.evaluate(t);
  const double T = line_.duration();
  const ScalarProfile b = liftBump((t - line_.startTime()) / T);
  p.position.z() += lift_ * b.value;
  p.velocity.z() += lift_ * b.first / T;
  p.acceleration.z() += lift_ * b.second / (T * T);
  return p;
}

}  // namespace legik
