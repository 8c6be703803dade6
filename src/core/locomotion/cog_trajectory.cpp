#include "legik/locomotion/cog_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "legik/error.hpp"

namespace legik {

Triangle2d supportTriangle(const FootPositions& feet, int swing_leg) {
  Triangle2d tri;
  int k = 0;
  for (int leg = 0; leg < 4; ++leg) {
    if (leg != swing_leg) tri[k++] = feet[leg].head<2>();
  }
  return tri;
}

Eigen::Vector2d cogHoldPoint(const Triangle2d& support, const Eigen::Vector2d& previous, double margin,
                             double centering) {
  const Triangle2d safe = insetTriangle(support, margin);
  const Eigen::Vector2d nearest = closestPointInTriangle(safe, previous);
  return nearest + centering * (incenter(support) - nearest);
}

namespace {

// s of the dynamic plan's ZMP reference samples: 1 ms resolves a minimum-jerk shift of 0.1 s
// with a linear-interpolation error below (0.1/100)² / 8 · p̈ ≈ 1e-6 m for p̈ ≈ 10 m/s².
constexpr double kZmpStep = 0.001;

// A walking re-plan solves the cart-table COG up to kZmpHorizon/ω past the end of the phase it
// starts (where the next re-plan takes over): the rest of the walk changes c there by at most
// e^{−32} ≈ 1e-14 of the reference's excursion (ZmpPreview::solveWindow), and the re-plan
// costs the same at the first cycle as at the hundredth (a whole-walk solve took 3.5 ms at
// 100 cycles of 1.2 s, over a 500 Hz tick's 2 ms: bench/gait_bench.cpp).
constexpr double kZmpHorizon = 32.0;

// Quintic Hermite basis on s ∈ [0, 1]: value, d/ds, d²/ds² of the three functions h_i with
// h_i^{(j)}(0) = δ_ij and every derivative up to the second zero at s = 1.
struct Hermite {
  double v[3], d1[3], d2[3];
};

Hermite fadeBasis(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  return {{1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * (s2 - 3 * s3 + 3 * s4 - s5)},
          {-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4)},
          {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3, 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3)}};
}

}  // namespace

CogTrajectory::CogTrajectory(const GaitSchedule& schedule, const Eigen::Vector2d& start)
    : schedule_(schedule), holds_(schedule.quarterCount() + 2, start) {
  if (dynamic()) {
    const double omega = std::sqrt(kCartTableGravity / schedule_.parameters().zmp_height);
    start_time_ = -4.0 / omega;
    zmp_ = ZmpPreview(schedule_.parameters().zmp_height, start_time_, schedule_.endTime(), kZmpStep);
    reference_.assign(zmp_.sampleCount(), start);
    zmp_.solve(reference_);
  }
}

void CogTrajectory::requireMargin(int from_quarter, std::span<const FootPositions> feet_at_quarter) const {
  const GaitParameters& p = schedule_.parameters();
  for (int n = std::max(from_quarter, 0); n < schedule_.quarterCount(); ++n) {
    const int swing = schedule_.swingLeg(n);
    const double r = inradius(supportTriangle(feet_at_quarter[n], swing));
    if (r >= p.stability_margin) continue;
    std::ostringstream os;
    os << "impossible gait: support triangle of legs";
    const char* sep = " ";
    for (int leg = 0; leg < 4; ++leg) {
      if (leg != swing) {
        os << sep << leg;
        sep = ", ";
      }
    }
    os << " in quarter " << n << " has inradius " << r << " < margin " << p.stability_margin;
    throw InvalidArgument(os.str());
  }
}

double CogTrajectory::plan(int from_quarter, std::span<const FootPositions> feet_at_quarter, double now) {
  // The trajectory being followed, before the holds change (before the walk: rest at the start).
  const bool before_walk = !(now >= start_time_);
  const double t_replan = before_walk ? start_time_ : now;
  SplinePoint2d followed;
  followed.position = holds_.front();
  if (dynamic() && !before_walk) followed = evaluate(t_replan);
  // Below this inradius (m) a triangle is degenerate: no interior point can be trusted.
  constexpr double kDegenerate = 1e-6;
  const GaitParameters& p = schedule_.parameters();
  const int q_count = schedule_.quarterCount();
  double smallest = p.stability_margin;
  for (int n = std::max(from_quarter, 0); n < q_count; ++n) {
    const Triangle2d tri = supportTriangle(feet_at_quarter[n], schedule_.swingLeg(n));
    const double r = inradius(tri);
    if (!(r > kDegenerate)) {  // also NaN
      holds_[n + 1] = holds_[n];
      smallest = 0.0;
      continue;
    }
    const double margin = std::min(p.stability_margin, 0.5 * r);
    smallest = std::min(smallest, margin);
    holds_[n + 1] = cogHoldPoint(tri, holds_[n], margin, p.cog_centering);
  }
  // The final four-leg stand: the centroid of the feet, inside their convex hull.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& f : feet_at_quarter[q_count]) centroid += 0.25 * f.head<2>();
  holds_[q_count + 1] = centroid;
  if (dynamic()) {
    const GaitPhase ph = schedule_.phaseAt(t_replan);
    // Before the walk the whole plan (construction, tests, plots may query any time); walking,
    // the samples from the re-plan's to a horizon past this phase (std::min: the final stand's
    // end is +inf).
    const int first = before_walk ? 0 : std::min(zmp_.sampleAtOrBefore(t_replan), zmp_.lastSolved());
    const double until = std::min(ph.end, schedule_.endTime()) + kZmpHorizon / zmp_.omega();
    const int last = before_walk ? zmp_.sampleCount() - 1 : zmp_.sampleAtOrBefore(until) + 1;
    for (int k = first; k <= std::min(last, zmp_.sampleCount() - 1); ++k)
      reference_[k] = staticPlan(zmp_.sampleTime(k)).position;
    if (before_walk) zmp_.solve(reference_);
    else zmp_.solveWindow(reference_, first, last);
    const SplinePoint2d fresh = zmp_.evaluate(t_replan);
    correction_start_ = t_replan;
    // Over the phase that starts here; before the walk, over the lead-in.
    correction_duration_ = ph.kind == PhaseKind::Stand ? -start_time_ : ph.end - t_replan;
    if (!(correction_duration_ > 0.0)) correction_duration_ = schedule_.shiftDuration();
    correction_[0] = followed.position - fresh.position;
    correction_[1] = followed.velocity - fresh.velocity;
    correction_[2] = followed.acceleration - fresh.acceleration;
  }
  return smallest;
}

SplinePoint2d CogTrajectory::evaluate(double t) const {
  if (!dynamic() || !(t >= start_time_)) return staticPlan(t);
  SplinePoint2d out = zmp_.evaluate(t);
  const double T = correction_duration_;
  const double s = (t - correction_start_) / T;
  if (s >= 0.0 && s < 1.0) {
    // c += Σ h_i(s) T^i Δ_i: position, velocity, acceleration offsets at the re-plan, faded out.
    const Hermite h = fadeBasis(s);
    for (int i = 0; i < 3; ++i) {
      const double scale = i == 0 ? 1.0 : (i == 1 ? T : T * T);
      out.position += h.v[i] * scale * correction_[i];
      out.velocity += h.d1[i] * scale / T * correction_[i];
      out.acceleration += h.d2[i] * scale / (T * T) * correction_[i];
    }
  }
  return out;
}

SplinePoint2d CogTrajectory::staticPlan(double t) const {
  const GaitPhase ph = schedule_.phaseAt(t);
  SplinePoint2d out;
  switch (ph.kind) {
    case PhaseKind::Stand:
      out.position = ph.index < 0 ? holds_.front() : holds_.back();
      return out;
    case PhaseKind::Swing:
      out.position = holds_[ph.quarter + 1];
      return out;
    case PhaseKind::Shift:
      break;
  }
  // Shift of quarter n: H_{n−1} → H_n over the shift phase.
  const QuinticSpline2d shift(holds_[ph.quarter], holds_[ph.quarter + 1], ph.start,
                              schedule_.shiftDuration());
  return shift.evaluate(t);
}

}  // namespace legik
