// The desired path of one swing foot: a minimum-jerk spline from the lift-off foothold to the
// touch-down target, plus a vertical lift bump. Position, velocity and acceleration are zero-
// velocity, zero-acceleration at lift-off and touch-down, so the contact switches are smooth.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

#include "legik/locomotion/quintic_spline.hpp"

namespace legik {

// The lift bump b(s) = 64 s³ (1 − s)³: b(0) = b(1) = 0, b(½) = 1 (the apex), b' and b'' zero at
// both ends. One polynomial, so the vertical motion is C∞ inside the swing (no kink at the apex).
ScalarProfile liftBump(double s);

class SwingTrajectory {
 public:
  SwingTrajectory() = default;
  // p(t) = start + (target − start) σ(s) + lift · b(s) ẑ,  s = (t − t0) / duration.
  // The apex is `lift` above the midpoint of the straight start→target line.
  SwingTrajectory(const Eigen::Vector3d& start, const Eigen::Vector3d& target, double lift, double t0,
                  double duration)
      : line_(start, target, t0, duration), lift_(lift) {}

  // World frame; outside [t0, t0 + duration] the foot rests at start / target.
  SplinePoint3d evaluate(double t) const;

  Eigen::Vector3d start() const { return line_.start(); }
  Eigen::Vector3d target() const { return line_.end(); }
  double startTime() const { return line_.startTime(); }
  double duration() const { return line_.duration(); }

 private:
  QuinticSpline3d line_;
  double lift_ = 0.0;
};

}  // namespace legik
