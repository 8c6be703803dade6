#include "legik/locomotion/swing_trajectory.hpp"

namespace legik {

ScalarProfile liftBump(double s) {
  if (!(s > 0.0) || s >= 1.0) return {0.0, 0.0, 0.0};
  // With u = s(1 − s): b = 64u³, b' = 192u²(1 − 2s), b'' = 384u((1 − 2s)² − u).
  const double u = s * (1.0 - s);
  const double w = 1.0 - 2.0 * s;
  return {64.0 * u * u * u, 192.0 * u * u * w, 384.0 * u * (w * w - u)};
}

SwingTrajectory SwingTrajectory::stepOver(const Eigen::Vector3d& start, const Eigen::Vector3d& target, double apex,
                                          double t0, double duration, const StepOverTiming& timing) {
  SwingTrajectory s(start, target, 0.0, t0, duration);
  s.rise_ = timing.rise;
  s.lead_ = timing.lead;
  s.apex_ = apex;
  return s;
}

SplinePoint3d SwingTrajectory::evaluate(double t) const {
  const double T = line_.duration();
  if (rise_ > 0.0) {
    // Horizontal: σ over [lead, 1 − lead]; vertical: rise, hold, descend (each σ, at rest
    // where they join, so the path is C²).
    const double s = (t - line_.startTime()) / T;
    const Eigen::Vector3d a = line_.start(), b = line_.end();
    SplinePoint3d p;
    const double h0 = lead_, move = 1.0 - 2.0 * lead_;
    const ScalarProfile m = minimumJerk((s - h0) / move);
    p.position.head<2>() = a.head<2>() + m.value * (b - a).head<2>();
    p.velocity.head<2>() = (m.first / (move * T)) * (b - a).head<2>();
    p.acceleration.head<2>() = (m.second / (move * move * T * T)) * (b - a).head<2>();
    const bool down = s > 0.5;
    const double from = down ? b.z() : a.z();
    // Descent in reversed time: z = target.z + (apex − target.z) σ((1 − s)/rise).
    const ScalarProfile v = minimumJerk(down ? (1.0 - s) / rise_ : s / rise_);
    const double dir = down ? -1.0 : 1.0;
    p.position.z() = from + (apex_ - from) * v.value;
    p.velocity.z() = dir * (apex_ - from) * v.first / (rise_ * T);
    p.acceleration.z() = (apex_ - from) * v.second / (rise_ * rise_ * T * T);
    return p;
  }
  SplinePoint3d p = line_.evaluate(t);
  const ScalarProfile b = liftBump((t - line_.startTime()) / T);
  p.position.z() += lift_ * b.value;
  p.velocity.z() += lift_ * b.first / T;
  p.acceleration.z() += lift_ * b.second / (T * T);
  return p;
}

}  // namespace legik
