// The desired COG xy trajectory of the crawl (SPEC §8): "a smooth, twice differentiable COG
// trajectory placed automatically inside the support triangle of the stance legs,
// parameterized by the feet (so a slipping foot re-plans it)".
//
// During the swing of quarter n the COG holds still at a point H_n of the stance triangle with
// stability margin ≥ params.stability_margin; during the shift phase before it, a minimum-jerk
// spline moves it from H_{n−1} to H_n. Holds and rest-to-rest splines join with zero velocity
// and acceleration, so the trajectory is C² over the whole walk. The body advances only in the
// four-leg shifts, which is what makes the crawl static.
//
// With params.zmp_height = z_c > 0 that static plan is the reference of the zero-moment point
// instead, and the COG is the cart-table trajectory whose ZMP follows it (ZmpPreview): the ZMP
// then has the guarantees the static COG had (inside the stance triangle with the margin in
// every swing, inside the four feet in every shift), and the COG's inertia is accounted for.
// That trajectory is non-causal: it starts moving ~1/ω before its ZMP does. So the dynamic plan
// starts a lead-in of 4/ω (e^{−4}: 2 % of the anticipation left) before t = 0, in the four-leg
// stand, and at its start and at every re-plan the new trajectory and the one being followed
// differ by a little: a quintic correction, matching position, velocity and acceleration at
// that time and fading to zero over the phase that starts there, keeps the COG reference C²
// (its ZMP departs from the reference by that correction's cart-table ZMP, tested).
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <span>
#include <vector>

#include "legik/locomotion/gait_parameters.hpp"
#include "legik/locomotion/gait_schedule.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/locomotion/support_polygon.hpp"
#include "legik/locomotion/zmp_preview.hpp"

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
  // `now`: the gait time of the re-plan (before startTime(): before the walk), from which a
  // dynamic plan's correction fades. Precondition: feet_at_quarter.size() == Q + 1.
  double plan(int from_quarter, std::span<const FootPositions> feet_at_quarter, double now = -1.0);

  // Desired COG xy (world) at time t, with its velocity and acceleration. Allocation-free.
  SplinePoint2d evaluate(double t) const;
  // The static plan at t: the COG of the static plan, the ZMP reference of the dynamic one.
  SplinePoint2d staticPlan(double t) const;
  bool dynamic() const { return schedule_.parameters().zmp_height > 0.0; }
  // When the COG starts to move: 0 for the static plan, −(the lead-in) for the dynamic one. A
  // controller follows evaluate() from then on (the gait's phase is the stand until t = 0).
  double startTime() const { return start_time_; }

  // H_n for n in [−1, Q]: −1 is the start point, Q the final stand point (feet centroid).
  const Eigen::Vector2d& holdPoint(int quarter) const { return holds_[quarter + 1]; }

 private:
  GaitSchedule schedule_;
  std::vector<Eigen::Vector2d> holds_;  // holds_[n + 1] = H_n, n = −1..Q
  // Dynamic plan only: the ZMP reference sampled every kZmpStep, the cart-table solution, and
  // the correction fading from the last re-plan (time, duration, offsets of c, ċ, c̈).
  std::vector<Eigen::Vector2d> reference_;
  ZmpPreview zmp_;
  double start_time_ = 0.0;
  double correction_start_ = 0.0, correction_duration_ = 1.0;
  Eigen::Vector2d correction_[3] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

}  // namespace legik
