// The static crawl: schedule, swing feet, COG smoothness and stability margin, re-planning from
// measured feet, parameter validation, and allocation-free queries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "legik/locomotion/cog_trajectory.hpp"
#include "legik/locomotion/crawl_gait.hpp"
#include "legik/error.hpp"
#include "legik/locomotion/support_polygon.hpp"
#include "support/allocation_counter.hpp"

namespace legik {
namespace {

// LittleDog-like standing feet: FL, FR, HL, HR.
FootPositions littleDogFeet() {
  return {Eigen::Vector3d(0.075, 0.073, 0.0), Eigen::Vector3d(0.075, -0.073, 0.0),
          Eigen::Vector3d(-0.075, 0.073, 0.0), Eigen::Vector3d(-0.075, -0.073, 0.0)};
}
// A bigger robot (feet ±0.3 × ±0.2), with a longer stride.
FootPositions bigFeet() {
  return {Eigen::Vector3d(0.3, 0.2, 0.0), Eigen::Vector3d(0.3, -0.2, 0.0), Eigen::Vector3d(-0.3, 0.2, 0.0),
          Eigen::Vector3d(-0.3, -0.2, 0.0)};
}

// The xy triangle of the desired stance feet at time t (swing leg excluded).
Triangle2d stanceTriangle(const CrawlGait& gait, double t, int swing_leg) {
  FootPositions feet;
  for (int leg = 0; leg < 4; ++leg) feet[leg] = gait.foot(leg, t).position;
  return supportTriangle(feet, swing_leg);
}

// Minimum over all swing samples of (stability margin of the desired COG).
double minSwingMargin(const CrawlGait& gait, double dt) {
  double worst = std::numeric_limits<double>::infinity();
  const double end = gait.schedule().endTime() + 1.0;
  for (double t = -0.5; t < end; t += dt) {
    const GaitPhase ph = gait.phase(t);
    if (ph.kind != PhaseKind::Swing) continue;
    worst = std::min(worst, stabilityMargin(stanceTriangle(gait, t, ph.swing_leg), gait.cog(t).position));
  }
  return worst;
}

TEST(GaitSchedule, EachLegSwingsOncePerCycleInOrder) {
  GaitParameters p;
  p.cycles = 3;
  const GaitSchedule s(p);
  const double dt = 1e-3;
  std::vector<int> swings;  // leg of each swing phase, in time order
  int last_index = -2;
  for (double t = -0.5; t < s.endTime() + 0.5; t += dt) {
    const GaitPhase ph = s.phaseAt(t);
    const int stance = static_cast<int>(std::count(ph.stance.begin(), ph.stance.end(), true));
    if (ph.kind == PhaseKind::Swing) {
      EXPECT_EQ(stance, 3) << t;
      EXPECT_FALSE(ph.stance[ph.swing_leg]);
      EXPECT_GE(ph.progress, 0.0);
      EXPECT_LT(ph.progress, 1.0);
    } else {
      EXPECT_EQ(stance, 4) << t;
      EXPECT_EQ(ph.swing_leg, -1);
    }
    EXPECT_TRUE(ph.index == last_index || ph.index == last_index + 1) << t;  // no phase skipped
    if (ph.index != last_index && ph.kind == PhaseKind::Swing) swings.push_back(ph.swing_leg);
    last_index = ph.index;
  }
  ASSERT_EQ(swings.size(), 12u);
  for (std::size_t k = 0; k < swings.size(); ++k) EXPECT_EQ(swings[k], p.swing_order[k % 4]);
}

TEST(GaitSchedule, ContactSwitchesMatchPhases) {
  const GaitSchedule s(GaitParameters{});
  const auto switches = s.contactSwitches(2);
  ASSERT_EQ(switches.size(), 16u);
  const double eps = 1e-9;
  for (std::size_t k = 0; k < switches.size(); ++k) {
    const ContactSwitch& c = switches[k];
    if (k > 0) {
      EXPECT_GT(c.time, switches[k - 1].time);
    }
    EXPECT_EQ(c.lift_off, k % 2 == 0);
    // Lift-off: in stance just before, in the air just after; touch-down: the reverse.
    EXPECT_EQ(s.phaseAt(c.time - eps).stance[c.leg], c.lift_off);
    EXPECT_EQ(s.phaseAt(c.time + eps).stance[c.leg], !c.lift_off);
  }
  // Each cycle lasts the period; the swing share is the swing fraction.
  EXPECT_NEAR(switches[8].time - switches[0].time, s.parameters().period, 1e-12);
  EXPECT_NEAR(switches[1].time - switches[0].time, s.swingDuration(), 1e-12);
  EXPECT_NEAR(s.swingDuration(), s.parameters().swing_fraction * s.quarterDuration(), 1e-15);
}

TEST(CrawlGait, SwingFootGoesFromFootholdToStrideAheadWithLift) {
  const GaitParameters p;
  const CrawlGait gait(p, littleDogFeet());
  const GaitSchedule& s = gait.schedule();
  for (int n = 0; n < s.quarterCount(); ++n) {
    const int leg = s.swingLeg(n);
    const Eigen::Vector3d from = gait.footholds(n)[leg];
    const Eigen::Vector3d to = from + p.stride * Eigen::Vector3d::UnitX();
    EXPECT_LT((gait.target(n) - to).norm(), 1e-15);
    const SplinePoint3d a = gait.foot(leg, s.liftOffTime(n));
    const SplinePoint3d b = gait.foot(leg, s.touchDownTime(n) - 1e-12);
    EXPECT_LT((a.position - from).norm(), 1e-12);
    EXPECT_LT((b.position - to).norm(), 1e-9);
    EXPECT_LT(a.velocity.norm() + a.acceleration.norm(), 1e-9);
    EXPECT_LT(b.velocity.norm() + b.acceleration.norm(), 1e-9);
    // After touch-down the leg rests exactly at its target.
    EXPECT_LT((gait.foot(leg, s.touchDownTime(n) + 1e-9).position - to).norm(), 1e-15);
    double peak = -1.0;
    for (double t = s.liftOffTime(n); t < s.touchDownTime(n); t += 1e-3) {
      peak = std::max(peak, gait.foot(leg, t).position.z() - from.z());
    }
    EXPECT_NEAR(peak, p.lift_height, 1e-6);
  }
}

TEST(CrawlGait, FeetAndBodyAdvanceByTheStridePerCycle) {
  GaitParameters p;
  p.cycles = 3;
  const FootPositions feet = littleDogFeet();
  const CrawlGait gait(p, feet);
  const int q = gait.schedule().quarterCount();
  for (int leg = 0; leg < 4; ++leg) {
    EXPECT_NEAR(gait.footholds(q)[leg].x() - feet[leg].x(), gait.plannedForwardDistance(3), 1e-12);
  }
  EXPECT_NEAR(gait.plannedForwardDistance(3), 3 * p.stride, 1e-15);
  const Eigen::Vector2d start = gait.cog(-1.0).position;
  const Eigen::Vector2d end = gait.cog(gait.schedule().endTime() + 1.0).position;
  EXPECT_NEAR(end.x() - start.x(), 3 * p.stride, 1e-12);
  EXPECT_NEAR(end.y() - start.y(), 0.0, 1e-12);
  // The COG advances in every cycle.
  for (int c = 0; c < 3; ++c) EXPECT_GT(gait.cogHold(4 * c + 3).x(), gait.cogHold(4 * c - 1).x());
}

// Dense sampling: position, velocity, acceleration jumps between samples are bounded by the
// step times the next derivative's bound (⇒ C²), and the returned derivatives are the
// derivatives of the returned position.
void expectCogIsC2(const CrawlGait& gait) {
  const GaitSchedule& s = gait.schedule();
  // Jerk bound of a minimum-jerk shift: |σ'''| ≤ 60, so |j| ≤ 60·|ΔH| / Ts³.
  double max_step = 0.0;
  for (int n = 0; n <= s.quarterCount(); ++n) {
    max_step = std::max(max_step, (gait.cogHold(n) - gait.cogHold(n - 1)).norm());
  }
  const double ts = s.shiftDuration();
  const double jerk_bound = 60.0 * max_step / (ts * ts * ts);
  const double dt = 1e-4, h = 1e-6;
  double vmax = 0.0, amax = 0.0, dp = 0.0, dv = 0.0, da = 0.0, fd_v = 0.0, fd_a = 0.0;
  SplinePoint2d prev = gait.cog(-1.0);
  for (double t = -1.0 + dt; t < s.endTime() + 1.0; t += dt) {
    const SplinePoint2d c = gait.cog(t);
    vmax = std::max(vmax, c.velocity.norm());
    amax = std::max(amax, c.acceleration.norm());
    dp = std::max(dp, (c.position - prev.position).norm());
    dv = std::max(dv, (c.velocity - prev.velocity).norm());
    da = std::max(da, (c.acceleration - prev.acceleration).norm());
    const SplinePoint2d m = gait.cog(t - h), p = gait.cog(t + h);
    fd_v = std::max(fd_v, (c.velocity - (p.position - m.position) / (2 * h)).norm());
    fd_a = std::max(fd_a, (c.acceleration - (p.velocity - m.velocity) / (2 * h)).norm());
    prev = c;
  }
  EXPECT_GT(vmax, 0.0);  // it does move
  EXPECT_LE(dp, 1.01 * vmax * dt + 1e-15);
  EXPECT_LE(dv, 1.01 * amax * dt + 1e-15);
  EXPECT_LE(da, 1.01 * jerk_bound * dt + 1e-15);
  EXPECT_LT(fd_v, 1e-8);
  EXPECT_LT(fd_a, 1e-5 * std::max(1.0, jerk_bound));
  // Across every phase boundary in particular (the dense grid may straddle them unevenly).
  for (int k = 0; k <= 2 * s.quarterCount(); ++k) {
    const double tb = (k % 2 == 0) ? s.shiftStart(k / 2) : s.liftOffTime(k / 2);
    const SplinePoint2d a = gait.cog(tb - 1e-9), b = gait.cog(tb + 1e-9);
    EXPECT_LT((a.position - b.position).norm(), 1e-12) << k;
    EXPECT_LT((a.velocity - b.velocity).norm(), 1e-9) << k;
    EXPECT_LT((a.acceleration - b.acceleration).norm(), 1e-6) << k;
  }
}

TEST(CrawlGait, CogIsTwiceContinuouslyDifferentiable) {
  GaitParameters p;
  p.cycles = 2;
  expectCogIsC2(CrawlGait(p, littleDogFeet()));
  GaitParameters big;
  big.cycles = 3;
  big.stride = 0.25;
  big.stability_margin = 0.05;
  expectCogIsC2(CrawlGait(big, bigFeet()));
}

TEST(CrawlGait, CogKeepsTheMarginDuringEverySwing) {
  for (double centering : {0.0, 0.5, 1.0}) {
    GaitParameters p;
    p.cog_centering = centering;
    const CrawlGait gait(p, littleDogFeet());
    EXPECT_GE(minSwingMargin(gait, 1e-3), p.stability_margin - 1e-9) << centering;

    GaitParameters big;
    big.cog_centering = centering;
    big.stride = 0.25;
    big.stability_margin = 0.05;
    const CrawlGait big_gait(big, bigFeet());
    EXPECT_GE(minSwingMargin(big_gait, 1e-3), big.stability_margin - 1e-9) << centering;
  }
  // The margin is active: with no margin requirement and centering 0 the COG sits closer to an
  // edge than with the default margin (the test above could not pass by accident).
  GaitParameters loose;
  loose.stability_margin = 0.0;
  loose.cog_centering = 0.0;
  EXPECT_LT(minSwingMargin(CrawlGait(loose, littleDogFeet()), 1e-3), GaitParameters{}.stability_margin);
}

TEST(CrawlGait, ReplanningFromASlippedFootMovesTheCogAndKeepsTheMargin) {
  const GaitParameters p;
  const FootPositions feet = littleDogFeet();
  const CrawlGait nominal(p, feet);
  CrawlGait gait(p, feet);
  const GaitSchedule& s = gait.schedule();
  // A 500 Hz loop that measures the desired feet (perfect tracking), except that at the start
  // of quarter 2's shift the front-left foot, a stance leg of quarter 2's swing, is found
  // 2 cm behind and 1.5 cm outward of where it was placed: it slipped.
  const int n = 2;
  const int leg = 0;
  ASSERT_NE(s.swingLeg(n), leg);
  const Eigen::Vector3d slip(-0.02, 0.015, 0.0);
  const double tb = s.shiftStart(n);
  const double dt = 0.002;
  int replans = 0;
  for (int k = 0; k * dt < s.endTime() + 0.1; ++k) {
    const double t = k * dt;
    const bool at_boundary = std::abs(t - tb) < dt / 2;
    FootPositions f;
    for (int i = 0; i < 4; ++i) f[i] = gait.foot(i, t).position;
    if (at_boundary) f[leg] += slip;  // afterwards the plan's foothold is the slipped one
    const SplinePoint2d before = gait.cog(t);
    if (gait.update(t, f)) ++replans;
    if (at_boundary) {
      // Re-planning at the boundary does not move the COG set-point (C² is kept).
      const SplinePoint2d after = gait.cog(t);
      EXPECT_LT((after.position - before.position).norm(), 1e-12);
      EXPECT_LT((after.velocity - before.velocity).norm(), 1e-12);
      EXPECT_LT((after.acceleration - before.acceleration).norm(), 1e-9);
    }
  }
  EXPECT_EQ(replans, 2 * s.quarterCount() + 2);  // every boundary, incl. final shift and stand
  // The plan used the measured (slipped) foot ...
  EXPECT_LT((gait.footholds(n)[leg] - (feet[leg] + slip)).norm(), 1e-15);
  // ... the COG hold of that swing changed ...
  EXPECT_GT((gait.cogHold(n) - nominal.cogHold(n)).norm(), 1e-4);
  // ... and it keeps the margin in the measured triangle, as every later swing does.
  const Triangle2d measured_tri = supportTriangle(gait.footholds(n), s.swingLeg(n));
  EXPECT_GE(stabilityMargin(measured_tri, gait.cogHold(n)), p.stability_margin - 1e-9);
  EXPECT_GE(minSwingMargin(gait, 1e-3), p.stability_margin - 1e-9);
  expectCogIsC2(gait);
  // The slipped leg's next swing starts where the foot really is and lands on its nominal
  // foothold, where it would have landed without the slip: the error does not carry on.
  const int next = n + 1;
  ASSERT_EQ(s.swingLeg(next), leg);
  EXPECT_LT((gait.swing(next).evaluate(s.liftOffTime(next)).position - (feet[leg] + slip)).norm(), 1e-15);
  EXPECT_LT((gait.target(next) - nominal.target(next)).norm(), 1e-15);
  EXPECT_LT((gait.target(next) - (feet[leg] + p.stride * Eigen::Vector3d::UnitX())).norm(), 1e-15);
  EXPECT_EQ(gait.degradation().reduced_margins, 0);
}

TEST(CrawlGait, FootholdsDoNotAccumulateSlip) {
  // A 500 Hz loop in which every stance foot slips 2 mm outward at the start of each quarter
  // and the swing foot tracks its spline. Touch-downs still land on the nominal footholds: the
  // last step of each leg ends at its initial position + cycles × stride, slips or not (before,
  // targets were lift-off + stride, and the slips added up).
  GaitParameters p;
  p.cycles = 6;
  const FootPositions feet = littleDogFeet();
  CrawlGait gait(p, feet);
  const GaitSchedule& s = gait.schedule();
  FootPositions measured = feet;
  std::vector<Eigen::Vector3d> targets(s.quarterCount());  // each swing's target at its lift-off
  int last_phase = -2;
  for (int k = 0; k * 0.002 < s.endTime() + 0.1; ++k) {
    const double t = k * 0.002;
    const GaitPhase ph = gait.phase(t);
    const bool new_quarter = ph.kind == PhaseKind::Shift && ph.index != last_phase;
    last_phase = ph.index;
    for (int leg = 0; leg < 4; ++leg) {
      if (ph.kind == PhaseKind::Swing && ph.swing_leg == leg)
        measured[leg] = gait.foot(leg, t).position;
      else if (new_quarter)
        measured[leg].y() += (measured[leg].y() > 0 ? 0.002 : -0.002);
    }
    gait.update(t, measured);
    if (ph.kind == PhaseKind::Swing) targets[ph.quarter] = gait.target(ph.quarter);
  }
  int checked = 0;
  for (int n = s.quarterCount() - 4; n < s.quarterCount(); ++n) {
    const int leg = s.swingLeg(n);
    const Eigen::Vector3d expected = feet[leg] + p.cycles * p.stride * Eigen::Vector3d::UnitX();
    EXPECT_LT((targets[n] - expected).norm(), 1e-12) << "leg " << leg;
    ++checked;
  }
  EXPECT_EQ(checked, 4);
  // The slips were real: the last stance feet measured are off their footholds by ≥ 2 mm.
  EXPECT_GT(std::abs(measured[s.swingLeg(0)].y() - feet[s.swingLeg(0)].y()), 0.0019);
}

TEST(CrawlGait, ReplanDuringASwingKeepsTheCurrentSwingAndHold) {
  const GaitParameters p;
  CrawlGait gait(p, littleDogFeet());
  const GaitSchedule& s = gait.schedule();
  const int n = 1;
  const double t = s.liftOffTime(n) + 0.1;
  const SplinePoint2d cog_before = gait.cog(t);
  const SplinePoint3d foot_before = gait.foot(s.swingLeg(n), t);
  FootPositions f;
  for (int i = 0; i < 4; ++i) f[i] = gait.foot(i, t).position;
  f[s.swingLeg(n)] += Eigen::Vector3d(0.3, 0.3, 0.3);  // airborne: must be ignored
  f[(s.swingLeg(n) + 1) % 4] += Eigen::Vector3d(0.01, 0.0, 0.0);
  gait.replan(t, f);
  EXPECT_EQ(gait.cog(t).position, cog_before.position);
  EXPECT_EQ(gait.foot(s.swingLeg(n), t).position, foot_before.position);
  EXPECT_LT((gait.footholds(n + 1)[s.swingLeg(n)] - gait.target(n)).norm(), 1e-15);
}

void expectInvalid(const GaitParameters& p, const FootPositions& feet, const std::string& fragment) {
  try {
    CrawlGait gait(p, feet);
    ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CrawlGait, BadParametersThrow) {
  const FootPositions feet = littleDogFeet();
  GaitParameters p;
  p.stride = std::nan("");
  expectInvalid(p, feet, "stride must be finite and > 0, got nan");
  p = {};
  p.stride = -0.1;
  expectInvalid(p, feet, "gait: stride must be finite and > 0, got -0.1");
  p = {};
  p.period = -6.0;
  expectInvalid(p, feet, "period");
  p = {};
  p.period = std::numeric_limits<double>::infinity();
  expectInvalid(p, feet, "period");
  p = {};
  p.swing_order = {0, 0, 1, 2};
  expectInvalid(p, feet, "swing_order must be a permutation of 0..3, got {0, 0, 1, 2}");
  p = {};
  p.swing_order = {0, 1, 2, 4};
  expectInvalid(p, feet, "permutation");
  p = {};
  p.lift_height = 0.0;
  expectInvalid(p, feet, "lift_height");
  p = {};
  p.swing_fraction = 1.0;
  expectInvalid(p, feet, "swing_fraction");
  p = {};
  p.stability_margin = -0.01;
  expectInvalid(p, feet, "stability_margin");
  p = {};
  p.cog_centering = 1.5;
  expectInvalid(p, feet, "cog_centering");
  p = {};
  p.cycles = 0;
  expectInvalid(p, feet, "cycles");
  p = {};
  p.stability_margin = 0.1;  // LittleDog's triangles have inradius ≈ 0.045
  expectInvalid(p, feet, "impossible gait: support triangle of legs 0, 1, 2 in quarter 0 has inradius");
  FootPositions bad = feet;
  bad[2].x() = std::nan("");
  expectInvalid(GaitParameters{}, bad, "foot 2 position must be finite");
}

TEST(CrawlGait, ADegenerateReplanDegradesInsteadOfThrowing) {
  // While walking, measured feet can make a triangle too small for the margin (a shove, a
  // slip): re-planning must not throw out of the control loop; it plans what it can and says so.
  CrawlGait gait(GaitParameters{}, littleDogFeet());
  const double t = gait.schedule().shiftStart(1);
  const Eigen::Vector2d hold_before = gait.cogHold(0);
  FootPositions f = gait.footholds(1);
  f[0] = f[2];  // two stance feet on top of each other: a degenerate triangle
  EXPECT_NO_THROW(gait.replan(t, f));
  EXPECT_EQ(gait.cogHold(1), hold_before);  // nothing better to do than stay where it is
  EXPECT_EQ(gait.degradation().reduced_margins, 1);
  EXPECT_EQ(gait.degradation().smallest_margin, 0.0);
  EXPECT_TRUE(gait.cogHold(2).allFinite());

  // A narrow but real triangle: the margin shrinks to half its inradius, and the hold keeps it.
  CrawlGait narrow(GaitParameters{}, littleDogFeet());
  FootPositions g = narrow.footholds(1);
  const int swing = narrow.schedule().swingLeg(1);
  for (Eigen::Vector3d& foot : g) foot.y() *= 0.15;  // stance squeezed to 15 % of its width
  narrow.replan(t, g);
  const Triangle2d tri = supportTriangle(g, swing);
  ASSERT_LT(inradius(tri), GaitParameters{}.stability_margin);
  EXPECT_NEAR(narrow.degradation().smallest_margin, 0.5 * inradius(tri), 1e-12);
  EXPECT_GE(stabilityMargin(tri, narrow.cogHold(1)), 0.5 * inradius(tri) - 1e-12);

  // Non-finite measurements keep the plan.
  CrawlGait kept(GaitParameters{}, littleDogFeet());
  const Eigen::Vector2d hold = kept.cogHold(1);
  FootPositions bad = kept.footholds(1);
  bad[3].z() = std::nan("");
  EXPECT_NO_THROW(kept.replan(t, bad));
  EXPECT_EQ(kept.cogHold(1), hold);
  EXPECT_EQ(kept.degradation().rejected_measurements, 1);
}

TEST(CrawlGait, QueriesAndUpdateDoNotAllocate) {
  CrawlGait gait(GaitParameters{}, littleDogFeet());
  FootPositions f = littleDogFeet();
  double sum = 0.0;
  int replans = 0;
  {
    testing::AllocationScope scope;
    for (int k = 0; k < 500 * 30; ++k) {  // 30 s at 500 Hz: the whole walk and beyond
      const double t = k * 0.002;
      for (int leg = 0; leg < 4; ++leg) f[leg] = gait.foot(leg, t).position;
      replans += gait.update(t, f) ? 1 : 0;
      const GaitPhase ph = gait.phase(t);
      const SplinePoint2d c = gait.cog(t);
      sum += c.position.x() + c.velocity.y() + c.acceleration.x();
      if (ph.kind == PhaseKind::Swing) sum += gait.foot(ph.swing_leg, t).velocity.z();
      sum += gait.swing(k % gait.schedule().quarterCount()).evaluate(t).position.x();
    }
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_GT(replans, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace legik
