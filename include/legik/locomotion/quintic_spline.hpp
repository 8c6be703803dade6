// Minimum-jerk (5th-order) rest-to-rest splines, used for the swing feet and the COG shifts
// (SPEC §8: "swing feet follow 5th-order (minimum-jerk) splines"). Zero velocity and
// acceleration at both ends, so chaining a spline after a hold (or another spline) is C².
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

namespace legik {

// Value and first two time derivatives of an N-vector trajectory at one instant.
template <int N>
struct SplinePoint {
  Eigen::Matrix<double, N, 1> position = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, 1> velocity = Eigen::Matrix<double, N, 1>::Zero();
  Eigen::Matrix<double, N, 1> acceleration = Eigen::Matrix<double, N, 1>::Zero();
};
using SplinePoint2d = SplinePoint<2>;
using SplinePoint3d = SplinePoint<3>;

// The normalized minimum-jerk profile σ(s) = 10s³ − 15s⁴ + 6s⁵ on s ∈ [0, 1], with
// σ(0) = 0, σ(1) = 1 and σ', σ'' zero at both ends. s is clamped to [0, 1].
struct ScalarProfile {
  double value = 0.0;   // σ(s)
  double first = 0.0;   // dσ/ds
  double second = 0.0;  // d²σ/ds²
};
ScalarProfile minimumJerk(double s);

// p(t) = p0 + (p1 − p0) σ((t − t0) / T) for t in [t0, t0 + T]; p0 before, p1 after (with zero
// velocity and acceleration), so the spline is C² on the whole real line.
template <int N>
class QuinticSpline {
 public:
  using Vector = Eigen::Matrix<double, N, 1>;

  QuinticSpline() = default;
  // Precondition: duration > 0 and finite (checked by the callers that take user input).
  QuinticSpline(const Vector& p0, const Vector& p1, double t0, double duration)
      : p0_(p0), delta_(p1 - p0), t0_(t0), duration_(duration) {}

  SplinePoint<N> evaluate(double t) const {
    const ScalarProfile s = minimumJerk((t - t0_) / duration_);
    SplinePoint<N> out;
    out.position = p0_ + s.value * delta_;
    out.velocity = (s.first / duration_) * delta_;
    out.acceleration = (s.second / (duration_ * duration_)) * delta_;
    return out;
  }

  Vector start() const { return p0_; }
  Vector end() const { return p0_ + delta_; }
  double startTime() const { return t0_; }
  double duration() const { return duration_; }

 private:
  Vector p0_ = Vector::Zero();
  Vector delta_ = Vector::Zero();
  double t0_ = 0.0;
  double duration_ = 1.0;
};
using QuinticSpline2d = QuinticSpline<2>;
using QuinticSpline3d = QuinticSpline<3>;

}  // namespace legik
