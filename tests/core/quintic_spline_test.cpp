// Minimum-jerk splines and the swing-foot trajectory: boundary conditions and derivatives.
#include "legik/locomotion/quintic_spline.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "legik/locomotion/swing_trajectory.hpp"

namespace legik {
namespace {

TEST(QuinticSpline, BoundaryConditionsAreExact) {
  const Eigen::Vector2d p0(0.3, -1.2), p1(-0.5, 2.0);
  const QuinticSpline2d s(p0, p1, 1.5, 0.75);
  const SplinePoint2d a = s.evaluate(1.5), b = s.evaluate(2.25);
  EXPECT_EQ(a.position, p0);
  EXPECT_EQ(b.position, p1);
  EXPECT_EQ(a.velocity.norm(), 0.0);
  EXPECT_EQ(a.acceleration.norm(), 0.0);
  EXPECT_EQ(b.velocity.norm(), 0.0);
  EXPECT_EQ(b.acceleration.norm(), 0.0);
  // Rests outside the interval.
  EXPECT_EQ(s.evaluate(-10.0).position, p0);
  EXPECT_EQ(s.evaluate(10.0).position, p1);
  // σ is symmetric about s = ½, so the midpoint is reached at mid-time.
  EXPECT_LT((s.evaluate(1.875).position - 0.5 * (p0 + p1)).norm(), 1e-15);
}

TEST(QuinticSpline, DerivativesMatchFiniteDifferences) {
  const QuinticSpline3d s(Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(1.0, -0.4, 0.0), 0.2, 0.6);
  const double h = 1e-5;
  for (double t = 0.21; t < 0.8; t += 0.01) {
    const SplinePoint3d m = s.evaluate(t - h), c = s.evaluate(t), p = s.evaluate(t + h);
    EXPECT_LT((c.velocity - (p.position - m.position) / (2 * h)).norm(), 1e-8) << t;
    EXPECT_LT((c.acceleration - (p.velocity - m.velocity) / (2 * h)).norm(), 1e-6) << t;
  }
}

TEST(QuinticSpline, ScalarProfileDerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  // Interior points: at s = 0, 1 the jerk jumps, so central differences lose an order there.
  for (double s = 0.025; s < 1.0; s += 0.05) {
    const ScalarProfile c = minimumJerk(s);
    EXPECT_NEAR(c.first, (minimumJerk(s + h).value - minimumJerk(s - h).value) / (2 * h), 1e-7) << s;
    EXPECT_NEAR(c.second, (minimumJerk(s + h).first - minimumJerk(s - h).first) / (2 * h), 1e-5) << s;
    const ScalarProfile b = liftBump(s);
    EXPECT_NEAR(b.first, (liftBump(s + h).value - liftBump(s - h).value) / (2 * h), 1e-7) << s;
    EXPECT_NEAR(b.second, (liftBump(s + h).first - liftBump(s - h).first) / (2 * h), 1e-5) << s;
  }
  EXPECT_DOUBLE_EQ(liftBump(0.5).value, 1.0);
  for (double s : {0.0, 1.0}) {
    EXPECT_EQ(minimumJerk(s).first, 0.0);
    EXPECT_EQ(minimumJerk(s).second, 0.0);
    EXPECT_EQ(liftBump(s).value, 0.0);
    EXPECT_EQ(liftBump(s).first, 0.0);
    EXPECT_EQ(liftBump(s).second, 0.0);
  }
}

TEST(SwingTrajectory, LiftOffToTargetWithApexAndRestAtBothEnds) {
  const Eigen::Vector3d start(-0.075, -0.073, 0.01), target(0.005, -0.073, 0.01);
  const double lift = 0.025, t0 = 0.75, T = 0.75;
  const SwingTrajectory sw(start, target, lift, t0, T);
  const SplinePoint3d a = sw.evaluate(t0), b = sw.evaluate(t0 + T);
  EXPECT_LT((a.position - start).norm(), 1e-15);
  EXPECT_LT((b.position - target).norm(), 1e-15);
  EXPECT_LT(a.velocity.norm() + a.acceleration.norm() + b.velocity.norm() + b.acceleration.norm(), 1e-15);

  const double dt = 1e-4, h = 1e-6;
  double peak = -1e9;
  SplinePoint3d prev = sw.evaluate(t0 - 0.1);
  for (double t = t0 - 0.1 + dt; t < t0 + T + 0.1; t += dt) {
    const SplinePoint3d c = sw.evaluate(t);
    peak = std::max(peak, c.position.z());
    // Continuity: each sample moves by at most (a bound on the derivative) × dt.
    EXPECT_LT((c.position - prev.position).norm(), 1.0 * dt);
    EXPECT_LT((c.velocity - prev.velocity).norm(), 10.0 * dt);
    const SplinePoint3d m = sw.evaluate(t - h), p = sw.evaluate(t + h);
    EXPECT_LT((c.velocity - (p.position - m.position) / (2 * h)).norm(), 1e-7);
    EXPECT_LT((c.acceleration - (p.velocity - m.velocity) / (2 * h)).norm(), 1e-5);
    prev = c;
  }
  EXPECT_NEAR(peak - start.z(), lift, 1e-8);
}

}  // namespace
}  // namespace legik
