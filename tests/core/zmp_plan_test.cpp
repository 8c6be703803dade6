// The dynamic COG plan: the cart-table solution of ZmpPreview, and the crawl's guarantee that
// the ZMP of its planned COG (computed here independently, from finite differences of the
// planned positions) stays inside the support polygon with the margin at every sample.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "legik/error.hpp"
#include "legik/locomotion/cog_trajectory.hpp"
#include "legik/locomotion/crawl_gait.hpp"
#include "legik/locomotion/support_polygon.hpp"
#include "legik/locomotion/zmp_preview.hpp"
#include "support/allocation_counter.hpp"

namespace legik {
namespace {

constexpr double kHeight = 0.14;  // m, LittleDog's COG above the floor when standing
// Finite-difference step: 1 ms. The central second difference errs by h²/12 · c''''; with
// |c''''| = ω² |c̈ − p̈| ≲ 70 · 30 m/s⁴ for these plans, that is < 2e-4 m/s², i.e. a ZMP error
// (z_c/g) · 2e-4 < 3e-6 m: a tolerance of 1e-5 m covers it.
constexpr double kFdStep = 1e-3;
constexpr double kFdZmpTolerance = 1e-5;

FootPositions littleDogFeet() {
  return {Eigen::Vector3d(0.075, 0.073, 0.0), Eigen::Vector3d(0.075, -0.073, 0.0),
          Eigen::Vector3d(-0.075, 0.073, 0.0), Eigen::Vector3d(-0.075, -0.073, 0.0)};
}

// The cart-table ZMP of a planned COG, from its positions only (the oracle never reads the
// acceleration the planner returns).
template <class Cog>
Eigen::Vector2d zmpByFiniteDifferences(const Cog& cog, double t) {
  const Eigen::Vector2d c0 = cog(t - kFdStep), c1 = cog(t), c2 = cog(t + kFdStep);
  return c1 - (kHeight / kCartTableGravity) * (c2 - 2.0 * c1 + c0) / (kFdStep * kFdStep);
}

// Margin of p in the convex quadrilateral of four feet, FL, FR, HL, HR: its edges FL→HL→HR→FR
// run counter-clockwise (x forward, y left). Written here, not taken from the library.
double quadMargin(const FootPositions& f, const Eigen::Vector2d& p) {
  const int order[4] = {0, 2, 3, 1};
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector2d a = f[order[i]].head<2>(), b = f[order[(i + 1) % 4]].head<2>();
    const Eigen::Vector2d e = (b - a).normalized();
    m = std::min(m, e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()));  // left of a→b is inside
  }
  return m;
}

// Margin of p in the triangle of the three feet other than `swing` (independent of the library).
double triangleMargin(const FootPositions& f, int swing, const Eigen::Vector2d& p) {
  std::vector<Eigen::Vector2d> v;
  for (int leg : {0, 2, 3, 1})  // counter-clockwise, as above
    if (leg != swing) v.push_back(f[leg].head<2>());
  double m = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d a = v[i], b = v[(i + 1) % 3];
    const Eigen::Vector2d e = (b - a).normalized();
    m = std::min(m, e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()));
  }
  return m;
}

TEST(ZmpPreview, ZmpOfTheSolutionIsTheReference) {
  // A reference ramping 5 cm in 0.2 s (minimum jerk), held, then ramping back.
  const double end = 3.0, h = 1e-3;
  ZmpPreview zmp(kHeight, 0.0, end, h);
  std::vector<Eigen::Vector2d> p(zmp.sampleCount());
  auto reference = [](double t) {
    const double up = minimumJerk((t - 0.5) / 0.2).value, down = minimumJerk((t - 1.8) / 0.3).value;
    return Eigen::Vector2d(0.05 * (up - down), -0.02 * up);
  };
  for (int k = 0; k < zmp.sampleCount(); ++k) p[k] = reference(zmp.sampleTime(k));
  zmp.solve(p);
  auto cog = [&](double t) { return zmp.evaluate(t).position; };
  double worst = 0.0, worst_velocity = 0.0;
  for (double t = 0.0105; t < end + 0.5; t += 0.0123) {
    // The sampled reference is linear between samples: within p̈ h²/8 < 30 · 1e-6 / 8 < 4e-6 m
    // of the smooth one.
    worst = std::max(worst, (zmpByFiniteDifferences(cog, t) - reference(t)).norm());
    // ċ against the central first difference (error h²/6 · c''' < 1e-6 · 50 / 6 m/s).
    const Eigen::Vector2d fd = (cog(t + kFdStep) - cog(t - kFdStep)) / (2 * kFdStep);
    worst_velocity = std::max(worst_velocity, (zmp.evaluate(t).velocity - fd).norm());
  }
  EXPECT_LT(worst, kFdZmpTolerance + 4e-6);
  EXPECT_LT(worst_velocity, 1e-5);
  // Bounded: it starts from and returns to the reference's rest points.
  EXPECT_LT((zmp.evaluate(end + 3.0).position - reference(end)).norm(), 1e-6);
  // Anticipation, the cart-table's signature: the COG moves before the ZMP does, toward where
  // the ZMP will go.
  EXPECT_GT(zmp.evaluate(0.45).position.x(), 1e-4);
}

TEST(ZmpPreview, AWindowedReSolveIsTheFullSolveUpToItsHorizon) {
  // A 20 s reference of random steps (minimum-jerk, 0.3 s each, every 0.5 s); a second one
  // equal to it before t = 5 s and redrawn after (a re-plan). Re-solving the second on the
  // window [5 s, 5 s + 32/ω + 1 s] only must match its full solve wherever the horizon left
  // is ≥ 32/ω (bound e^{−32} · max|p − p_b|), and beyond the window be the cart-table
  // solution of the reference held at its last sample (its ZMP, by finite differences).
  const double end = 20.0, h = 1e-3;
  ZmpPreview full(kHeight, 0.0, end, h), windowed(kHeight, 0.0, end, h);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  std::vector<Eigen::Vector2d> levels(42);
  for (Eigen::Vector2d& l : levels) {
    const double x = u(rng);
    l = Eigen::Vector2d(x, u(rng));
  }
  auto stepped = [&](double t) {
    const int i = std::clamp(static_cast<int>(t / 0.5), 0, 40);
    const double s = minimumJerk((t - 0.5 * i) / 0.3).value;
    return Eigen::Vector2d(levels[i] + s * (levels[i + 1] - levels[i]));
  };
  std::vector<Eigen::Vector2d> p(full.sampleCount());
  for (int k = 0; k < full.sampleCount(); ++k) p[k] = stepped(full.sampleTime(k));
  windowed.solve(p);  // the plan before the re-plan
  for (size_t i = 11; i < levels.size(); ++i) {  // the levels after t = 5 s move (a re-plan's future)
    const double x = u(rng);
    levels[i] += Eigen::Vector2d(x, u(rng));
  }
  const int first = windowed.sampleAtOrBefore(5.0);
  for (int k = first; k < full.sampleCount(); ++k) p[k] = stepped(full.sampleTime(k));
  full.solve(p);
  const double horizon = 32.0 / full.omega(), t_b = 5.0 + horizon + 1.0;
  const int last = windowed.sampleAtOrBefore(t_b);
  windowed.solveWindow(p, first, last);
  EXPECT_EQ(windowed.lastSolved(), last);
  double excursion = 0.0;
  for (int k = first; k < full.sampleCount(); ++k) excursion = std::max(excursion, (p[k] - p[last]).norm());
  const double bound = std::exp(-32.0) * excursion + 1e-15;
  double worst = 0.0;
  for (double t = 5.0; t <= windowed.sampleTime(last) - horizon; t += 0.0007) {
    const SplinePoint2d a = full.evaluate(t), b = windowed.evaluate(t);
    worst = std::max(worst, (a.position - b.position).norm());
    EXPECT_LT((a.velocity - b.velocity).norm(), full.omega() * bound * 2) << t;
  }
  EXPECT_LT(worst, bound);
  // Past the window: the held reference's solution, its ZMP that last sample.
  auto cog = [&](double t) { return windowed.evaluate(t).position; };
  for (double t = windowed.sampleTime(last) + 0.01; t < windowed.sampleTime(last) + 2.0; t += 0.1)
    EXPECT_LT((zmpByFiniteDifferences(cog, t) - p[last]).norm(), kFdZmpTolerance) << t;
  // Across the window's end, C¹ (C² by the cart-table: c̈ = ω²(c − p), c and p continuous).
  const double tb = windowed.sampleTime(last);
  // ±ε around it, the changes are the derivative's to first order (ε² c̈ ~ 1e-18 m, rounding
  // of c ~ 1e-17 m).
  const double eps = 1e-9;
  const SplinePoint2d at = windowed.evaluate(tb);
  EXPECT_LT((cog(tb + eps) - cog(tb - eps) - 2 * eps * at.velocity).norm(), 1e-15);
  EXPECT_LT((windowed.evaluate(tb + eps).velocity - windowed.evaluate(tb - eps).velocity - 2 * eps * at.acceleration).norm(),
            1e-13);
}

GaitParameters fastGait() {
  GaitParameters p;
  p.period = 1.2;
  p.stride = 0.09;
  p.swing_fraction = 0.7;
  p.cycles = 3;
  p.zmp_height = kHeight;
  return p;
}

TEST(DynamicCogPlan, PlannedZmpStaysInTheSupportPolygonWithTheMargin) {
  for (double period : {2.5, 1.2, 0.8}) {
    GaitParameters p = fastGait();
    p.period = period;
    const CrawlGait gait(p, littleDogFeet());
    auto cog = [&](double t) { return gait.cog(t).position; };
    double worst_swing = std::numeric_limits<double>::infinity(), worst_shift = worst_swing;
    // From the lead-in (four-leg stand, as the shifts) to the final stand.
    for (double t = gait.startTime() + kFdStep; t < gait.schedule().endTime() + 0.5; t += kFdStep) {
      const GaitPhase ph = gait.phase(t);
      // Skip the samples whose finite difference straddles a phase boundary's feet change.
      if (gait.phase(t - kFdStep).index != ph.index || gait.phase(t + kFdStep).index != ph.index) continue;
      FootPositions feet;
      for (int leg = 0; leg < 4; ++leg) feet[leg] = gait.foot(leg, t).position;
      const Eigen::Vector2d zmp = zmpByFiniteDifferences(cog, t);
      if (ph.kind == PhaseKind::Swing) worst_swing = std::min(worst_swing, triangleMargin(feet, ph.swing_leg, zmp));
      else worst_shift = std::min(worst_shift, quadMargin(feet, zmp));
    }
    // The static plan keeps the COG (here: the ZMP reference) ≥ margin inside every triangle
    // and so inside the four feet (stands and shifts); the lead-in leaves 2 % of the
    // anticipation to the start's correction.
    EXPECT_GE(worst_swing, p.stability_margin - kFdZmpTolerance) << "period " << period;
    EXPECT_GE(worst_shift, p.stability_margin - kFdZmpTolerance) << "period " << period;
  }
}

TEST(DynamicCogPlan, TheCogItselfMovesDuringTheSwings) {
  // The point of the plan: unlike the static crawl, the COG does not stop in the swings.
  const CrawlGait gait(fastGait(), littleDogFeet());
  const GaitSchedule& s = gait.schedule();
  const double mid_swing = s.liftOffTime(4) + 0.5 * s.swingDuration();
  EXPECT_GT(gait.cog(mid_swing).velocity.norm(), 0.01);
}

TEST(DynamicCogPlan, StartsFromRestAndIsTwiceDifferentiable) {
  const CrawlGait gait(fastGait(), littleDogFeet());
  EXPECT_LT(gait.startTime(), -0.3);  // the lead-in, 4/ω = 0.48 s
  const SplinePoint2d start = gait.cog(gait.startTime());
  EXPECT_LT((start.position - Eigen::Vector2d::Zero()).norm(), 1e-12);  // the feet's centroid
  EXPECT_LT(start.velocity.norm(), 1e-9);
  EXPECT_LT(start.acceleration.norm(), 1e-6);
  // Velocity and acceleration against central differences of the level below, everywhere:
  // no jump anywhere (the errors are h²/6 times the next derivative: < 1e-6 · 1e3).
  double worst_v = 0.0, worst_a = 0.0;
  for (double t = gait.startTime() - 0.1; t < gait.schedule().endTime() + 0.5; t += 0.0031) {
    const SplinePoint2d c = gait.cog(t), before = gait.cog(t - kFdStep), after = gait.cog(t + kFdStep);
    worst_v = std::max(worst_v, (c.velocity - (after.position - before.position) / (2 * kFdStep)).norm());
    worst_a = std::max(worst_a, (c.acceleration - (after.velocity - before.velocity) / (2 * kFdStep)).norm());
  }
  EXPECT_LT(worst_v, 1e-4);
  EXPECT_LT(worst_a, 2e-2);
}

TEST(DynamicCogPlan, ZeroHeightIsThePaperStaticPlan) {
  GaitParameters p = fastGait();
  p.zmp_height = 0.0;
  const CrawlGait gait(p, littleDogFeet());
  for (double t = 0.0; t < gait.schedule().endTime(); t += 0.01) {
    const GaitPhase ph = gait.phase(t);
    if (ph.kind == PhaseKind::Swing) {
      EXPECT_EQ(gait.cog(t).velocity.norm(), 0.0);  // holds still
    }
  }
}

TEST(DynamicCogPlan, ReplanAndQueriesAllocateNothing) {
  CrawlGait gait(fastGait(), littleDogFeet());
  FootPositions feet = littleDogFeet();
  feet[0].x() += 0.002;  // a slipped foot: a real re-plan
  testing::AllocationScope scope;
  double sum = 0.0;
  for (double t = 0.0; t < 1.0; t += 0.002) {
    gait.update(t, feet);
    sum += gait.cog(t).position.x();
  }
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(SwingTiming, TheDynamicPlanSwingsLongerAndItsSwingScalesWithThePeriod) {
  EXPECT_EQ(defaultSwingFraction(false), 0.5);  // the paper's static crawl
  EXPECT_GT(defaultSwingFraction(true), defaultSwingFraction(false));
  for (double period : {6.0, 2.5, 1.2}) {
    GaitParameters p;
    p.period = period;
    p.swing_fraction = defaultSwingFraction(true);
    const GaitSchedule s(p);
    // A quarter per leg: swing + four-leg shift = period / 4, the swing 0.7 of it.
    EXPECT_NEAR(s.swingDuration(), 0.7 * period / 4.0, 1e-12);
    EXPECT_NEAR(s.swingDuration() + s.shiftDuration(), period / 4.0, 1e-12);
  }
  // The user guide's crawl, 2.5 s: 0.4375 s swings (the guide: 0.5 s).
  GaitParameters guide;
  guide.period = 2.5;
  guide.swing_fraction = defaultSwingFraction(true);
  EXPECT_NEAR(GaitSchedule(guide).swingDuration(), 0.4375, 1e-12);
}

TEST(DynamicCogPlan, RejectsABadHeight) {
  for (double bad : {-0.1, std::nan(""), std::numeric_limits<double>::infinity(), 2e3}) {
    GaitParameters p = fastGait();
    p.zmp_height = bad;
    EXPECT_THROW(validate(p), InvalidArgument) << bad;
  }
}

}  // namespace
}  // namespace legik
