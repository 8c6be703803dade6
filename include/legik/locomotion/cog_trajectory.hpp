// The desired COG xy trajectory of the crawl (SPEC §8): "a smooth, twice differentiable COG
// trajectory placed automatically inside the support triangle of the stance legs,
// parameterized by the feet (so a slipping foot re-plans it)".
//
// During the swing of quarter n the COG holds still at a point H_n of the stance triangle with
// stability margin ≥ params.stability_margin; during the shift phase before it, a minimum-jerk
// spline moves it from H_{n−1} to H_n. Holds and rest-to-rest splines join with zero velocity
// and acceleration, so the trajectory is C² over the whole walk. The body advances only in the
// four-leg shifts, which is what makes the crawl static.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <span>
#include <vector>

#include "legik/locomotion/gait_parameters.hpp"
#include "legik/locomotion/gait_schedule.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/locomotion/support_polygon.hpp"

namespace legik {

// xy triangle of the three feet other than swing_leg, in increasing leg order.
Triangle2d supportTriangle(const FootPositions& feet, int swing_leg);

// The hold point for one swing: the point of the margin-safe region of `support` (the inset
// triangle) nearest `previous`, then moved toward the incenter by `centering` ∈ [0, 1]. Both
// lie in the convex safe region, so the result keeps the margin.
// Precondition: inradius(support) ≥ margin.
Eigen::Vector2d cogHoldPoint(const Triangle2d& support, const Eigen::Vector2d& previous, double margin,
                             double centering);

class CogTrajectory {
 public:
  // Sized for the schedule's walk; `start` is the COG xy before the walk (world). Call plan()
  // before evaluating. Allocates here only.
  CogTrajectory(const GaitSchedule& schedule, const Eigen::Vector2d& start);

  // Throws InvalidArgument ("impossible gait: support triangle of legs 0, 1, 2 in quarter 3 has
  // inradius 0.01 < margin 0.015") if a triangle of quarters ≥ from_quarter cannot hold the
  // margin. Validation, for construction: plan() itself never throws.
  void requireMargin(int from_quarter, std::span<const FootPositions> feet_at_quarter) const;

  // Re-plans the holds H_n for n ≥ from_quarter and the final stand point from
  // feet_at_quarter[n] = the four feet during quarter n (n = 0..Q; index Q = after the last
  // swing). H_{from_quarter − 1} (where the COG rests when quarter from_quarter begins) is kept,
  // so re-planning at a shift start stays C². Allocation-free and never throws, for use while
  // walking: a triangle too small for params.stability_margin (measured feet after a shove or
  // a slip) gets the margin it can hold, half its inradius; a degenerate one (inradius ≈ 0)
  // keeps the previous hold. Returns the smallest margin planned (m), to be reported.
  // Precondition: feet_at_quarter.size() == Q + 1.
  double plan(int from_quarter, std::span<const FootPositions> feet_at_quarter);

  // Desired COG xy (world) at time t, with its velocity and acceleration. Allocation-free.
  SplinePoint2d evaluate(double t) const;

  // H_n for n in [−1, Q]: −1 is the start point, Q the final stand point (feet centroid).
  const Eigen::Vector2d& holdPoint(int quarter) const { return holds_[quarter + 1]; }

 private:
  GaitSchedule schedule_;
  std::vector<Eigen::Vector2d> holds_;  // holds_[n + 1] = H_n, n = −1..Q
};

}  // namespace legik
