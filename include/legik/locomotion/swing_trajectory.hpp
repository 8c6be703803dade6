// The desired path of one swing foot, zero-velocity and zero-acceleration at lift-off and
// touch-down, so the contact switches are smooth. Two shapes:
//  - the bump (flat ground): a minimum-jerk spline from the lift-off foothold to the touch-down
//    target, plus a vertical lift bump;
//  - the step-over (terrain): up to an apex height, across, and down, each a minimum-jerk
//    piece joined at rest (C²), the horizontal motion starting once the foot is partway up and
//    ending once it is partway down (StepOverTiming), so an edge next to either foothold is
//    cleared by far less lift than the bump would need.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

#include "legik/locomotion/quintic_spline.hpp"

namespace legik {

// The lift bump b(s) = 64 s³ (1 − s)³: b(0) = b(1) = 0, b(½) = 1 (the apex), b' and b'' zero at
// both ends. One polynomial, so the vertical motion is C∞ inside the swing (no kink at the apex).
ScalarProfile liftBump(double s);

// When the step-over's pieces happen, as fractions of the swing: z rises over [0, rise] and
// descends over [1 − rise, 1]; xy moves over [lead, 1 − lead]. The default starts the
// horizontal motion halfway up (lead = rise / 2). 0 < rise ≤ 0.5, 0 ≤ lead < 0.5.
struct StepOverTiming {
  double rise = 0.3;
  double lead = 0.15;
};

class SwingTrajectory {
 public:
  SwingTrajectory() = default;
  // p(t) = start + (target − start) σ(s) + lift · b(s) ẑ,  s = (t − t0) / duration.
  // The apex is `lift` above the midpoint of the straight start→target line.
  SwingTrajectory(const Eigen::Vector3d& start, const Eigen::Vector3d& target, double lift, double t0,
                  double duration)
      : line_(start, target, t0, duration), lift_(lift) {}
  // The step-over: z rises from start.z to `apex` over the first `timing.rise` of the swing
  // (σ), holds, and descends to target.z over the last `timing.rise`; xy moves start → target
  // by σ over [lead, 1 − lead]. Precondition: apex ≥ max(start.z, target.z).
  static SwingTrajectory stepOver(const Eigen::Vector3d& start, const Eigen::Vector3d& target, double apex,
                                  double t0, double duration, const StepOverTiming& timing = {});

  // World frame; outside [t0, t0 + duration] the foot rests at start / target.
  SplinePoint3d evaluate(double t) const;

  Eigen::Vector3d start() const { return line_.start(); }
  Eigen::Vector3d target() const { return line_.end(); }
  double startTime() const { return line_.startTime(); }
  double duration() const { return line_.duration(); }
  // The bump's lift, or the step-over's apex height (world z).
  bool isStepOver() const { return rise_ > 0.0; }
  double apex() const { return apex_; }

 private:
  QuinticSpline3d line_;
  double lift_ = 0.0;
  double rise_ = 0.0;  // > 0: the step-over
  double lead_ = 0.0;
  double apex_ = 0.0;
};

}  // namespace legik
