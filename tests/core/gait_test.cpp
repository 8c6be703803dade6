// The gait: patterns as data, footsteps planned online from the command, swing feet, COG
// smoothness and stability margin, re-planning from measured feet, stopping and starting,
// parameter validation, and allocation-free ticks. Most tests drive the gait as a 500 Hz
// controller would, with ideal tracking (the measured feet are the planned ones) unless a slip
// or a shove is the point.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "legik/error.hpp"
#include "legik/locomotion/gait.hpp"
#include "legik/locomotion/support_polygon.hpp"
#include "support/allocation_counter.hpp"

namespace legik {
namespace {

constexpr double kDt = 0.002;  // s, 500 Hz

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
// A hexapod: three legs a side (front, middle, hind), legs 0–2 left, 3–5 right.
FootPositions hexapodFeet() {
  return {Eigen::Vector3d(0.2, 0.15, 0.0),  Eigen::Vector3d(0.0, 0.18, 0.0),  Eigen::Vector3d(-0.2, 0.15, 0.0),
          Eigen::Vector3d(0.2, -0.15, 0.0), Eigen::Vector3d(0.0, -0.18, 0.0), Eigen::Vector3d(-0.2, -0.15, 0.0)};
}

std::vector<Eigen::Vector2d> footprintOf(const FootPositions& feet) {
  std::vector<Eigen::Vector2d> r;
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& f : feet) c += f.head<2>() / feet.size();
  for (const Eigen::Vector3d& f : feet) r.push_back(f.head<2>() - c);
  return r;
}

Eigen::Vector2d centroidOf(const FootPositions& feet) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& f : feet) c += f.head<2>() / feet.size();
  return c;
}

// The paper's crawl on LittleDog: hr, fr, hl, fl, swing fraction 0.5, period 6 s.
GaitSettings crawl(int cycles = 3) {
  GaitSettings s;
  const int order[4] = {3, 1, 2, 0};
  s.pattern = oneLegAtATime("crawl", 6.0, order, 0.5);
  s.cycles = cycles;
  return s;
}

PlanarPose startPose(const FootPositions& feet) { return {centroidOf(feet), 0.0}; }

// What a 500 Hz loop sees of the gait with ideal tracking: per tick the phase, the COG
// reference (sampled after the tick's update), each foot's reference.
struct Tick {
  double t;
  GaitPhase phase;
  SplinePoint2d cog;
  FootPositions feet;
  bool replanned;
};

// Drives a gait at 500 Hz from its start time on; each run() continues where the last ended.
// `measure` may alter the measured feet per tick.
struct Driver {
  Gait& gait;
  long k = 0;
  template <class Measure>
  std::vector<Tick> run(double until, Measure measure) {
    std::vector<Tick> ticks;
    FootPositions feet;
    for (int leg = 0; leg < gait.legCount(); ++leg) feet.push_back(Eigen::Vector3d::Zero());
    for (;; ++k) {
      const double t = gait.startTime() + k * kDt;
      if (t > until) break;
      for (int leg = 0; leg < gait.legCount(); ++leg) feet[leg] = gait.foot(leg, t).position;
      measure(t, feet);
      const bool replanned = gait.update(t, feet);
      Tick tick{t, gait.phase(t), gait.cog(t), FootPositions(), replanned};
      for (int leg = 0; leg < gait.legCount(); ++leg) tick.feet.push_back(gait.foot(leg, t).position);
      ticks.push_back(tick);
    }
    return ticks;
  }
  std::vector<Tick> run(double until) {
    return run(until, [](double, FootPositions&) {});
  }
};

// One run of a fresh gait to `until`.
template <class Measure>
std::vector<Tick> run(Gait& gait, double until, Measure measure) {
  return Driver{gait}.run(until, measure);
}
std::vector<Tick> run(Gait& gait, double until) { return Driver{gait}.run(until); }

// Smallest margin of the COG reference in the stance region of every swing tick.
double minSwingMargin(const std::vector<Tick>& ticks) {
  double worst = std::numeric_limits<double>::infinity();
  for (const Tick& k : ticks) {
    if (k.phase.swinging.empty()) continue;
    worst = std::min(worst, SupportPolygon::ofFeet(k.feet, k.phase.stance).margin(k.cog.position));
  }
  return worst;
}

TEST(GaitPattern, TheCrawlIsThePapersSchedule) {
  // Quarter k: a shift of (1 − f)/4 of the cycle, then leg order[k] swings for f/4 (SPEC §8).
  const int order[4] = {3, 1, 2, 0};
  const GaitPattern g = oneLegAtATime("crawl", 6.0, order, 0.5);
  for (int k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(g.lift_off[order[k]], (k + 0.5) / 4.0);
    EXPECT_DOUBLE_EQ(g.swing[order[k]], 0.5 / 4.0);
    EXPECT_DOUBLE_EQ(g.duty(order[k]), 0.875);
  }
  EXPECT_EQ(g.minimumStanceLegs(), 3);
  validate(g);
}

// Legs in stance at phase p of the cycle, by the definition: leg i swings on [φ_i, φ_i + s_i) mod 1.
int stanceAt(const GaitPattern& g, double p) {
  int n = 0;
  for (int i = 0; i < g.legCount(); ++i) {
    const double u = p - g.lift_off[i] - std::floor(p - g.lift_off[i]);
    n += u < g.swing[i] ? 0 : 1;
  }
  return n;
}

TEST(GaitPattern, PresetsPairTheLegsTheirNamesSay) {
  const std::vector<Eigen::Vector2d> fp = footprintOf(littleDogFeet());  // FL, FR, HL, HR
  const int order[4] = {3, 1, 2, 0};
  const GaitPattern trot = gaitPreset("trot", 0.4, fp, order, 0.5);
  EXPECT_EQ(trot.lift_off[0], trot.lift_off[3]);  // FL with HR
  EXPECT_EQ(trot.lift_off[1], trot.lift_off[2]);  // FR with HL
  EXPECT_DOUBLE_EQ(std::abs(trot.lift_off[0] - trot.lift_off[1]), 0.5);
  EXPECT_DOUBLE_EQ(trot.duty(0), 0.5);
  EXPECT_EQ(trot.minimumStanceLegs(), 2);
  EXPECT_EQ(trot.lift_off[3], 0.0);  // the hind-right's pair first, as the paper's crawl
  const GaitPattern pace = gaitPreset("pace", 0.4, fp, order, 0.5);
  EXPECT_EQ(pace.lift_off[0], pace.lift_off[2]);  // the left pair
  EXPECT_EQ(pace.lift_off[1], pace.lift_off[3]);
  const GaitPattern bound = gaitPreset("bound", 0.4, fp, order, 0.5);
  EXPECT_EQ(bound.lift_off[0], bound.lift_off[1]);  // the front pair
  EXPECT_EQ(bound.lift_off[2], bound.lift_off[3]);
  const GaitPattern walking = gaitPreset("walking_trot", 1.0, fp, order, 0.5);
  EXPECT_DOUBLE_EQ(walking.duty(0), 0.6);
  EXPECT_EQ(walking.lift_off[0], walking.lift_off[3]);
  // Sampled densely: a trot has two feet down at every instant, the walking trot two or four.
  for (double p = 0.0005; p < 1.0; p += 0.001) {
    EXPECT_EQ(stanceAt(trot, p), 2) << p;
    const int w = stanceAt(walking, p);
    EXPECT_TRUE(w == 2 || w == 4) << p;
  }
  const std::vector<Eigen::Vector2d> hex = footprintOf(hexapodFeet());
  const int hex_order[6] = {5, 4, 3, 2, 1, 0};
  const GaitPattern tripod = gaitPreset("tripod", 1.0, hex, hex_order, 0.5);
  // Left front and hind with the right middle; the other three in antiphase.
  EXPECT_EQ(tripod.lift_off[0], tripod.lift_off[2]);
  EXPECT_EQ(tripod.lift_off[0], tripod.lift_off[4]);
  EXPECT_EQ(tripod.lift_off[3], tripod.lift_off[5]);
  EXPECT_EQ(tripod.lift_off[3], tripod.lift_off[1]);
  EXPECT_DOUBLE_EQ(std::abs(tripod.lift_off[0] - tripod.lift_off[1]), 0.5);
  EXPECT_EQ(tripod.minimumStanceLegs(), 3);
  // Duty 0.6: a triangle swings for 0.4 of the cycle, and between the swings every foot is down
  // for 0.1 of it (the static COG plan moves the COG only then).
  int all_down = 0, samples = 0;
  for (double p = 0.0005; p < 1.0; p += 0.001, ++samples) {
    const int s = stanceAt(tripod, p);
    EXPECT_TRUE(s == 3 || s == 6) << p;
    if (s == 6) ++all_down;
  }
  EXPECT_NEAR(static_cast<double>(all_down) / samples, 0.2, 0.002);
  const GaitPattern wave = gaitPreset("wave", 3.0, hex, hex_order, 0.5);
  EXPECT_EQ(wave.minimumStanceLegs(), 5);
  for (double p = 0.0005; p < 1.0; p += 0.001) EXPECT_GE(stanceAt(wave, p), 5) << p;
  // A biped's walk (left foot at y > 0, right at y < 0): the right foot lifts at the cycle's
  // start, the left at half, each 0.4 of the cycle in the air, so both feet stand for 0.1 of the
  // cycle before each lift-off.
  const std::vector<Eigen::Vector2d> biped = {Eigen::Vector2d(0.0, 0.1), Eigen::Vector2d(0.0, -0.1)};
  const int biped_order[2] = {1, 0};
  const GaitPattern walk = gaitPreset("walk", 1.6, biped, biped_order, 0.5);
  EXPECT_EQ(walk.lift_off[1], 0.0);
  EXPECT_EQ(walk.lift_off[0], 0.5);
  EXPECT_EQ(walk.swing[0], 0.4);
  EXPECT_EQ(walk.swing[1], 0.4);
  EXPECT_EQ(walk.minimumStanceLegs(), 1);
  int both = 0, steps = 0;
  for (double p = 0.0005; p < 1.0; p += 0.001, ++steps) {
    const int s = stanceAt(walk, p);
    EXPECT_TRUE(s == 1 || s == 2) << p;
    if (s == 2) ++both;
    if (p > 0.4 && p < 0.5) {
      EXPECT_EQ(s, 2) << p;
    }
  }
  EXPECT_NEAR(static_cast<double>(both) / steps, 0.2, 0.002);
}

TEST(GaitPattern, BadPatternsAreRefusedByName) {
  const std::vector<Eigen::Vector2d> fp = footprintOf(littleDogFeet());
  const int order[4] = {3, 1, 2, 0};
  const auto expectThrow = [](auto make, const std::string& fragment) {
    try {
      make();
      ADD_FAILURE() << "no exception; expected '" << fragment << "'";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expectThrow([&] { gaitPreset("gallop", 1.0, fp, order, 0.5); }, "unknown gait 'gallop' (choose crawl, wave");
  expectThrow([&] { gaitPreset("tripod", 1.0, fp, order, 0.5); }, "gait 'tripod': needs six legs, three on each side");
  const std::vector<Eigen::Vector2d> hex = footprintOf(hexapodFeet());
  const int hex_order[6] = {5, 4, 3, 2, 1, 0};
  expectThrow([&] { gaitPreset("trot", 1.0, hex, hex_order, 0.5); }, "gait 'trot': needs four legs, two on each side");
  expectThrow([&] { gaitPreset("walk", 1.0, fp, order, 0.5); }, "gait 'walk': needs two legs, one on each side");
  const int bad_order[4] = {0, 0, 1, 2};
  expectThrow([&] { oneLegAtATime("crawl", 6.0, bad_order, 0.5); }, "a permutation of the 4 legs, got {0, 0, 1, 2}");
  const double phases[2] = {0.1, 1.2}, shares[2] = {0.5, 0.5};
  expectThrow([&] { validate(customGait(1.0, phases, shares)); }, "gait 'custom': leg 1's lift-off phase must be in [0, 1), got 1.2");
  const double ok_phases[2] = {0.1, 0.6}, bad_shares[2] = {0.5, 1.0};
  expectThrow([&] { validate(customGait(1.0, ok_phases, bad_shares)); }, "leg 1's swing share must be in (0, 1), got 1");
  expectThrow([&] { validate(customGait(-1.0, ok_phases, shares)); }, "period must be finite and > 0, got -1");
}

TEST(Gait, EachLegSwingsOncePerCycleInTheCrawlsOrder) {
  Gait gait(crawl(3), littleDogFeet(), startPose(littleDogFeet()));
  const std::vector<Tick> ticks = run(gait, 20.0);
  std::vector<int> swings;
  LegSet previous;
  long last_mode = -1;
  for (const Tick& k : ticks) {
    EXPECT_LE(k.phase.swinging.count(), 1) << k.t;
    EXPECT_EQ(k.phase.stance.count() + k.phase.swinging.count(), 4);
    for (int leg = 0; leg < 4; ++leg)
      if (k.phase.swinging.contains(leg) && !previous.contains(leg)) swings.push_back(leg);
    EXPECT_GE(k.phase.mode, last_mode);
    last_mode = k.phase.mode;
    previous = k.phase.swinging;
  }
  const int order[4] = {3, 1, 2, 0};
  ASSERT_EQ(swings.size(), 12u);
  for (std::size_t k = 0; k < swings.size(); ++k) EXPECT_EQ(swings[k], order[k % 4]);
  EXPECT_EQ(last_mode, 24);  // 12 lift-offs and 12 touch-downs
  // The walk ends with the COG at the feet's centroid, standing.
  EXPECT_NEAR(gait.endTime(), 3 * 6.0 + 0.75, 1e-12);
  const Tick& end = ticks.back();
  EXPECT_LT((end.cog.position - centroidOf(end.feet)).norm(), 1e-12);
}

TEST(Gait, TheDefaultCommandPlansThePapersPredefinedFootholds) {
  // Initial stance + one stride per cycle, the k-th swing of each leg landing k strides ahead.
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(3), feet, startPose(feet));
  run(gait, 20.0);
  ASSERT_EQ(gait.landed().size(), 12u);
  for (const PlannedStep& s : gait.landed()) {
    const Eigen::Vector3d expected = feet[s.leg] + (s.cycle + 1) * 0.08 * Eigen::Vector3d::UnitX();
    EXPECT_LT((s.target - expected).norm(), 1e-12) << "leg " << s.leg << " cycle " << s.cycle;
  }
  EXPECT_NEAR(gait.plannedForwardDistance(), 0.24, 1e-15);
}

TEST(Gait, SwingFootGoesFromFootholdToTargetWithLiftAndRestsAtBothEnds) {
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(2), feet, startPose(feet));
  run(gait, 14.0, [&](double t, FootPositions&) {
    for (int i = 0; i < gait.stepCount(); ++i) {
      const PlannedStep& s = gait.step(i);
      if (!(std::abs(t - s.lift_off) < kDt / 2)) continue;
      const SwingTrajectory sw = gait.swing(s);
      const SplinePoint3d a = sw.evaluate(s.lift_off), b = sw.evaluate(s.touch_down - 1e-12);
      EXPECT_LT((a.position - s.start).norm(), 1e-12);
      EXPECT_LT((b.position - s.target).norm(), 1e-9);
      EXPECT_LT(a.velocity.norm() + a.acceleration.norm(), 1e-9);
      EXPECT_LT(b.velocity.norm() + b.acceleration.norm(), 1e-9);
      double peak = -1.0;
      for (double u = s.lift_off; u < s.touch_down; u += 1e-3) peak = std::max(peak, sw.evaluate(u).position.z() - s.start.z());
      EXPECT_NEAR(peak, 0.025, 1e-6);
    }
  });
}

// Dense sampling of the COG reference over a run: position, velocity and acceleration jumps
// between ticks are bounded by the step times the next derivative's bound (C², across the
// re-plans), and the derivatives are those of the position (finite differences within a tick).
void expectCogIsC2(const std::vector<Tick>& ticks, double jerk_bound) {
  double vmax = 0.0, amax = 0.0, dp = 0.0, dv = 0.0, da = 0.0;
  for (std::size_t i = 1; i < ticks.size(); ++i) {
    const SplinePoint2d& c = ticks[i].cog;
    const SplinePoint2d& p = ticks[i - 1].cog;
    vmax = std::max(vmax, c.velocity.norm());
    amax = std::max(amax, c.acceleration.norm());
    dp = std::max(dp, (c.position - p.position).norm());
    dv = std::max(dv, (c.velocity - p.velocity).norm());
    da = std::max(da, (c.acceleration - p.acceleration).norm());
  }
  EXPECT_GT(vmax, 0.0);  // it does move
  EXPECT_LE(dp, 1.01 * vmax * kDt + 1e-12);
  EXPECT_LE(dv, 1.01 * amax * kDt + 1e-12);
  EXPECT_LE(da, 1.01 * jerk_bound * kDt + 1e-12);
}

TEST(Gait, CogIsTwiceContinuouslyDifferentiableAcrossReplans) {
  // Jerk bound of a minimum-jerk shift: |σ'''| ≤ 60, so |j| ≤ 60·|ΔH| / Ts³ with |ΔH| ≤ the
  // stride plus the triangles' size.
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(2), feet, startPose(feet));
  const double ts = 0.75;
  expectCogIsC2(run(gait, 14.0), 60.0 * 0.2 / (ts * ts * ts));
  GaitSettings big = crawl(3);
  big.stride = 0.25;
  big.stability_margin = 0.05;
  Gait big_gait(big, bigFeet(), startPose(bigFeet()));
  expectCogIsC2(run(big_gait, 20.0), 60.0 * 0.6 / (ts * ts * ts));
  // Re-planning at a boundary never moves the reference: before and after, at the same t.
  Gait checked(crawl(2), feet, startPose(feet));
  FootPositions f = feet;
  int replans = 0;
  for (long k = 0; k * kDt < 14.0; ++k) {
    const double t = k * kDt;
    for (int leg = 0; leg < 4; ++leg) f[leg] = checked.foot(leg, t).position;
    const SplinePoint2d before = checked.cog(t);
    if (!checked.update(t, f)) continue;
    ++replans;
    const SplinePoint2d after = checked.cog(t);
    EXPECT_LT((after.position - before.position).norm(), 1e-12) << t;
    EXPECT_LT((after.velocity - before.velocity).norm(), 1e-12) << t;
    EXPECT_LT((after.acceleration - before.acceleration).norm(), 1e-9) << t;
  }
  EXPECT_EQ(replans, 2 * 8);  // at every lift-off and touch-down
}

TEST(Gait, CogKeepsTheMarginDuringEverySwing) {
  for (double centering : {0.0, 0.5, 1.0}) {
    GaitSettings s = crawl(3);
    s.cog_centering = centering;
    Gait gait(s, littleDogFeet(), startPose(littleDogFeet()));
    EXPECT_GE(minSwingMargin(run(gait, 20.0)), s.stability_margin - 1e-9) << centering;
    GaitSettings big = crawl(3);
    big.cog_centering = centering;
    big.stride = 0.25;
    big.stability_margin = 0.05;
    Gait big_gait(big, bigFeet(), startPose(bigFeet()));
    EXPECT_GE(minSwingMargin(run(big_gait, 20.0)), big.stability_margin - 1e-9) << centering;
  }
  // The margin is active: with none and centering 0 the COG sits closer to an edge.
  GaitSettings loose = crawl(3);
  loose.stability_margin = 0.0;
  loose.cog_centering = 0.0;
  Gait gait(loose, littleDogFeet(), startPose(littleDogFeet()));
  EXPECT_LT(minSwingMargin(run(gait, 20.0)), GaitSettings{}.stability_margin);
}

TEST(Gait, ReplanningFromASlippedFootMovesTheCogAndKeepsTheMargin) {
  const FootPositions feet = littleDogFeet();
  Gait nominal(crawl(3), feet, startPose(feet));
  const std::vector<Tick> plain = run(nominal, 20.0);
  Gait gait(crawl(3), feet, startPose(feet));
  // At the start of the third slot's shift (t = 3 s) the front-left foot, standing through that
  // slot's swing (hl), is found 2 cm behind and 1.5 cm outward: it slipped, and stays there.
  const Eigen::Vector3d slip(-0.02, 0.015, 0.0);
  // Measured once, at the re-plan of t = 3 s; afterwards the plan's foothold is the slipped one.
  const std::vector<Tick> ticks = run(gait, 20.0, [&](double t, FootPositions& f) {
    if (std::abs(t - 3.0) < kDt / 2) f[0] += slip;
  });
  // The hold of hl's swing (t in [3.75, 4.5)) changed and keeps the margin in the measured region.
  const std::size_t i = static_cast<std::size_t>((4.0 - gait.startTime()) / kDt);
  ASSERT_TRUE(ticks[i].phase.swinging.contains(2));
  EXPECT_GT((ticks[i].cog.position - plain[i].cog.position).norm(), 1e-4);
  EXPECT_GE(minSwingMargin(ticks), 0.015 - 1e-9);
  EXPECT_EQ(gait.degradation().reduced_margins, 0);
  // fl's next swing (t in [5.25, 6)) starts where the foot really is and lands on its nominal
  // foothold: the error does not carry on.
  for (const PlannedStep& s : gait.landed())
    if (s.leg == 0 && s.cycle == 0) {
      EXPECT_LT((s.start - (feet[0] + slip)).norm(), 1e-15);
      EXPECT_LT((s.target - (feet[0] + 0.08 * Eigen::Vector3d::UnitX())).norm(), 1e-12);
    }
}

TEST(Gait, FootholdsDoNotAccumulateSlip) {
  // Every stance foot slips 2 mm outward at each lift-off; the footholds stay the nominal ones.
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(6), feet, startPose(feet));
  FootPositions slipped = feet;
  LegSet previous;
  run(gait, 40.0, [&](double t, FootPositions& f) {
    const GaitPhase ph = gait.phase(t);
    for (int leg = 0; leg < 4; ++leg) {
      if (ph.swinging.contains(leg)) slipped[leg] = f[leg];
      else if (ph.swinging != previous && !ph.swinging.empty()) slipped[leg].y() += slipped[leg].y() > 0 ? 0.002 : -0.002;
      f[leg] = slipped[leg];
    }
    previous = ph.swinging;
  });
  int checked = 0;
  for (const PlannedStep& s : gait.landed())
    if (s.cycle == 5) {
      EXPECT_LT((s.target - (feet[s.leg] + 6 * 0.08 * Eigen::Vector3d::UnitX())).norm(), 1e-12) << s.leg;
      ++checked;
    }
  EXPECT_EQ(checked, 4);
  EXPECT_GT(std::abs(slipped[3].y() - feet[3].y()), 0.0019);  // the slips were real
}

TEST(Gait, AReplanDuringASwingKeepsTheSwingAndTheHold) {
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(2), feet, startPose(feet));
  run(gait, 3.85);  // hl swings over [3.75, 4.5)
  const double t = 3.86;
  const GaitPhase ph = gait.phase(t);
  ASSERT_TRUE(ph.swinging.contains(2));
  const SplinePoint2d cog = gait.cog(t);
  const SplinePoint3d swing = gait.foot(2, t);
  FootPositions f;
  for (int leg = 0; leg < 4; ++leg) f.push_back(gait.foot(leg, t).position);
  f[2] += Eigen::Vector3d(0.3, 0.3, 0.3);  // airborne: ignored
  f[0] += Eigen::Vector3d(0.01, 0.0, 0.0);
  gait.replan(t, f);
  EXPECT_EQ(gait.cog(t).position, cog.position);
  EXPECT_EQ(gait.foot(2, t).position, swing.position);
}

void expectInvalid(const GaitSettings& s, const FootPositions& feet, const std::string& fragment,
                   const GaitTerrain* terrain = nullptr) {
  try {
    Gait gait(s, feet, startPose(feet), terrain);
    ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Gait, BadSettingsThrow) {
  const FootPositions feet = littleDogFeet();
  GaitSettings s = crawl();
  s.stride = std::nan("");
  expectInvalid(s, feet, "stride must be finite and > 0, got nan");
  s = crawl();
  s.stride = -0.1;
  expectInvalid(s, feet, "gait: stride must be finite and > 0, got -0.1");
  s = crawl();
  s.pattern.period = -6.0;
  expectInvalid(s, feet, "period");
  s = crawl();
  s.lift_height = 0.0;
  expectInvalid(s, feet, "lift_height");
  s = crawl();
  s.stability_margin = -0.01;
  expectInvalid(s, feet, "stability_margin");
  s = crawl();
  s.cog_centering = 1.5;
  expectInvalid(s, feet, "cog_centering");
  s = crawl();
  s.cycles = -1;
  expectInvalid(s, feet, "cycles");
  s = crawl();
  s.stability_margin = 0.1;  // LittleDog's triangles have inradius ≈ 0.045
  expectInvalid(s, feet, "impossible gait: the support region of legs 0, 1, 2 at t = 0.75 s has inradius");
  const std::vector<Eigen::Vector2d> fp = footprintOf(feet);
  const int order[4] = {3, 1, 2, 0};
  s = crawl();
  s.pattern = gaitPreset("trot", 0.4, fp, order, 0.5);
  expectInvalid(s, feet, "the static COG plan needs three feet down in every swing; gait 'trot' has 2");
  s = crawl();
  s.pattern = oneLegAtATime("wave", 6.0, std::vector<int>{5, 4, 3, 2, 1, 0}, 0.5);
  expectInvalid(s, feet, "gait 'wave' is for 6 legs, the robot has 4");
  FootPositions bad = feet;
  bad[2].x() = std::nan("");
  expectInvalid(crawl(), bad, "foot 2 position must be finite");
}

TEST(Gait, ADegenerateReplanDegradesInsteadOfThrowing) {
  // While walking, measured feet can make a region too small for the margin (a shove, a slip):
  // re-planning must not throw out of the control loop; it plans what it can and says so.
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(), feet, startPose(feet));
  run(gait, 1.48);
  FootPositions f = feet;
  f[1] = f[2];  // two stance feet of fr's swing... on top of each other: hl and fr coincide
  f[0] = f[2];
  EXPECT_NO_THROW(gait.replan(1.5, f));
  EXPECT_GT(gait.degradation().reduced_margins, 0);
  EXPECT_EQ(gait.degradation().smallest_margin, 0.0);
  EXPECT_TRUE(gait.cog(1.6).position.allFinite());

  // A narrow but real triangle: the margin shrinks to half its inradius, and the hold keeps it.
  Gait narrow(crawl(), feet, startPose(feet));
  run(narrow, 1.48);
  FootPositions g = feet;
  for (Eigen::Vector3d& foot : g) foot.y() *= 0.15;  // the stance squeezed to 15 % of its width
  narrow.replan(1.5, g);
  LegSet stance = LegSet::all(4);
  stance.erase(1);  // fr swings next
  const SupportPolygon tri = SupportPolygon::ofFeet(g, stance);
  ASSERT_LT(tri.inradius(), 0.015);
  EXPECT_NEAR(narrow.degradation().smallest_margin, 0.5 * tri.inradius(), 1e-12);
  EXPECT_GE(tri.margin(narrow.cog(2.5).position), 0.5 * tri.inradius() - 1e-12);

  // Non-finite measurements keep the plan.
  Gait kept(crawl(), feet, startPose(feet));
  run(kept, 1.48);
  const Eigen::Vector2d hold = kept.cog(2.5).position;
  FootPositions bad = feet;
  bad[3].z() = std::nan("");
  EXPECT_NO_THROW(kept.replan(1.5, bad));
  EXPECT_EQ(kept.cog(2.5).position, hold);
  EXPECT_EQ(kept.degradation().rejected_measurements, 1);
}

TEST(Gait, TicksAndQueriesDoNotAllocate) {
  for (double zmp_height : {0.0, 0.14}) {
    GaitSettings s = crawl(3);
    s.zmp_height = zmp_height;
    if (zmp_height > 0) s.pattern.period = 1.2;
    Gait gait(s, littleDogFeet(), startPose(littleDogFeet()));
    FootPositions f = littleDogFeet();
    double sum = 0.0;
    int replans = 0;
    {
      testing::AllocationScope scope;
      for (int k = 0; k < 500 * 30; ++k) {  // 30 s at 500 Hz: the whole walk and beyond
        const double t = gait.startTime() + k * kDt;
        if (k == 2000) gait.setCommand({0.0, 0.01, 0.05});
        for (int leg = 0; leg < 4; ++leg) f[leg] = gait.foot(leg, t).position;
        replans += gait.update(t, f, Eigen::Vector2d(0.01, 0.0)) ? 1 : 0;
        const GaitPhase ph = gait.phase(t);
        const SplinePoint2d c = gait.cog(t);
        sum += c.position.x() + c.velocity.y() + c.acceleration.x() + gait.heading().yaw + ph.stance.count();
        for (int i = 0; i < gait.stepCount(); ++i) sum += gait.swing(gait.step(i)).evaluate(t).position.x();
      }
      EXPECT_EQ(scope.count(), 0u) << zmp_height;
    }
    EXPECT_GT(replans, 0);
    EXPECT_TRUE(std::isfinite(sum));
  }
}

// --- Commands ---

TEST(CommandFilter, AStepIsTheCriticallyDampedResponse) {
  CommandFilter filter(1.0);
  filter.reset({0.0, 0.0, 0.0});
  filter.setTarget({0.1, -0.2, 0.5});
  const double w = filter.omega();
  for (int k = 1; k <= 150; ++k) {
    filter.advance(0.01);
    const double t = 0.01 * k;
    // y(t) = u (1 − (1 + ωt) e^{−ωt}), ẏ(t) = u ω² t e^{−ωt}
    const double shape = 1.0 - (1.0 + w * t) * std::exp(-w * t);
    const double rate = w * w * t * std::exp(-w * t);
    EXPECT_NEAR(filter.value().vx, 0.1 * shape, 1e-14);
    EXPECT_NEAR(filter.value().wz, 0.5 * shape, 1e-14);
    EXPECT_NEAR(filter.rate().vy, -0.2 * rate, 1e-13);
  }
  // 99 % at the blend time.
  CommandFilter at(0.8);
  at.reset({0.0, 0.0, 0.0});
  at.setTarget({1.0, 0.0, 0.0});
  at.advance(0.8);
  EXPECT_NEAR(at.value().vx, 0.99, 1e-6);
}

TEST(HeadingFrame, TheArcIsTheIntegralOfTheCommand) {
  // Against a fine explicit integration of ẋ = R(ψ) v, ψ̇ = ω.
  const PlanarPose start{{0.3, -0.1}, 0.7};
  for (const VelocityCommand& u : {VelocityCommand{0.05, 0.0, 0.25}, VelocityCommand{0.02, -0.03, -1.3},
                                   VelocityCommand{0.04, 0.01, 0.0}, VelocityCommand{0.0, 0.0, 0.5}}) {
    const PlanarPose arc = integrateCommand(start, u, 3.0);
    PlanarPose p = start;
    const int n = 300000;
    for (int k = 0; k < n; ++k) {
      const double mid = p.yaw + 0.5 * u.wz * 3.0 / n;
      p.position += 3.0 / n * Eigen::Vector2d(std::cos(mid) * u.vx - std::sin(mid) * u.vy, std::sin(mid) * u.vx + std::cos(mid) * u.vy);
      p.yaw += u.wz * 3.0 / n;
    }
    EXPECT_LT((arc.position - p.position).norm(), 1e-9);
    EXPECT_NEAR(arc.yaw, p.yaw, 1e-10);  // the oracle's own sum of 3e5 steps rounds by ~1e-11
  }
  // A circle closes: vx 0.05 at 0.25 rad/s, radius 0.2 m, one lap in 8π s.
  const PlanarPose lap = integrateCommand(start, {0.05, 0.0, 0.25}, 8 * std::numbers::pi);
  EXPECT_LT((lap.position - start.position).norm(), 1e-12);
}

// Runs a commanded crawl with ideal tracking and returns the ticks.
std::vector<Tick> commanded(Gait& gait, double until, const VelocityCommand& u) {
  gait.setCommand(u);
  return run(gait, until);
}

TEST(Gait, FootholdsAreTheFootprintCarriedByTheHeadingFrame) {
  // Each landed step's foothold is the footprint carried by the frame to the end of its cycle:
  // re-derived here from the frame's literal arc (the command is set before the walk, so no blend).
  const FootPositions feet = littleDogFeet();
  for (const VelocityCommand& u : {VelocityCommand{0.0, 0.0, 0.04}, VelocityCommand{0.005, 0.004, -0.03}}) {
    Gait gait(crawl(3), feet, startPose(feet));
    commanded(gait, 20.0, u);
    ASSERT_EQ(gait.landed().size(), 12u);
    for (const PlannedStep& s : gait.landed()) {
      const PlanarPose at = integrateCommand(startPose(feet), u, 6.0 * (s.cycle + 1));
      const Eigen::Vector2d expected = at.toWorld(feet[s.leg].head<2>() - centroidOf(feet));
      EXPECT_LT((s.target.head<2>() - expected).norm(), 1e-12) << s.leg << " " << s.cycle;
    }
    EXPECT_NEAR(gait.heading().yaw, 18.0 * u.wz, 1e-9);
  }
}

TEST(Gait, TurningInPlaceKeepsTheMarginAtEveryHeading) {
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(6), feet, startPose(feet));
  const std::vector<Tick> ticks = commanded(gait, 40.0, {0.0, 0.0, 0.06});  // 0.36 rad per cycle
  EXPECT_GE(minSwingMargin(ticks), 0.015 - 1e-9);
  EXPECT_EQ(gait.degradation().reduced_margins, 0);
  // The COG stays over the start point and the feet end rotated about it by 6 · 0.36 rad.
  const Tick& end = ticks.back();
  EXPECT_LT((end.cog.position - centroidOf(feet)).norm(), 1e-9);
  const double turned = 6 * 6.0 * 0.06;
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector2d r = feet[leg].head<2>() - centroidOf(feet);
    const Eigen::Vector2d expected = centroidOf(feet) + Eigen::Rotation2Dd(turned) * r;
    EXPECT_LT((end.feet[leg].head<2>() - expected).norm(), 1e-9) << leg;
  }
}

TEST(Gait, ACommandBeyondTheStepLimitIsScaledToItAndReported) {
  const FootPositions feet = littleDogFeet();
  GaitSettings s = crawl(3);
  s.max_step = 0.1;
  Gait gait(s, feet, startPose(feet));
  const VelocityCommand fast{0.05, 0.02, 0.1};  // 0.3 m per cycle and a turn
  const double scale = gait.commandScale(fast);
  ASSERT_LT(scale, 1.0);
  // At the scaled command the farthest foothold moves exactly max_step in a cycle (literal).
  const VelocityCommand scaled{scale * fast.vx, scale * fast.vy, scale * fast.wz};
  const PlanarPose moved = integrateCommand(PlanarPose{}, scaled, 6.0);
  double farthest = 0.0;
  for (const Eigen::Vector3d& f : feet) {
    const Eigen::Vector2d r = f.head<2>() - centroidOf(feet);
    farthest = std::max(farthest, (moved.toWorld(r) - r).norm());
  }
  EXPECT_NEAR(farthest, 0.1, 1e-9);
  gait.setCommand(fast);
  EXPECT_EQ(gait.degradation().clamped_commands, 1);
  EXPECT_NEAR(gait.degradation().smallest_command_scale, scale, 1e-15);
  EXPECT_NEAR(gait.commandTarget().vx, scaled.vx, 1e-15);
  gait.setCommand({std::nan(""), 0.0, 0.0});
  EXPECT_EQ(gait.degradation().rejected_commands, 1);
  EXPECT_NEAR(gait.commandTarget().vx, scaled.vx, 1e-15);  // unchanged
}

// The support regions a walk stands on while a leg swings, from the gait's own plan with ideal
// tracking (the oracle for plannedSupportRoom's kinematic forecast): the smallest inradius.
double minSwingRoom(const std::vector<Tick>& ticks) {
  double worst = std::numeric_limits<double>::infinity();
  for (const Tick& k : ticks)
    if (!k.phase.swinging.empty()) worst = std::min(worst, SupportPolygon::ofFeet(k.feet, k.phase.stance).inradius());
  return worst;
}

TEST(Gait, PlannedSupportRoomIsTheRoomTheWalkStandsOn) {
  const FootPositions feet = littleDogFeet();
  for (const VelocityCommand& u : {VelocityCommand{0.0133, 0.0, 0.0}, VelocityCommand{0.0, 0.0, 0.06},
                                   VelocityCommand{0.005, 0.004, -0.03}}) {
    Gait gait(crawl(3), feet, startPose(feet));
    const double forecast = gait.plannedSupportRoom(u);
    const std::vector<Tick> ticks = commanded(gait, 18.0, u);
    EXPECT_NEAR(minSwingRoom(ticks), forecast, 1e-9) << u.vx << " " << u.vy << " " << u.wz;
  }
}

// Turning in place at the 6 s pace at 0.15 rad/s (0.9 rad per cycle) skews the triangles below
// the room the COG plan needs (fell within 5 s in MuJoCo with every foot within reach): scaled
// down to where the room is exactly twice the margin, and the walk then keeps the full margin.
TEST(Gait, ATurnBeyondTheSupportsRoomIsScaledToItAndReported) {
  const FootPositions feet = littleDogFeet();
  Gait gait(crawl(3), feet, startPose(feet));  // no reach limit: balance alone
  const VelocityCommand turn{0.0, 0.0, 0.15};
  ASSERT_LT(gait.plannedSupportRoom(turn), 0.03);
  const double scale = gait.commandScale(turn);
  ASSERT_LT(scale, 1.0);
  EXPECT_NEAR(gait.plannedSupportRoom({0.0, 0.0, scale * 0.15}), 0.03, 1e-6);
  EXPECT_LT(gait.plannedSupportRoom({0.0, 0.0, 1.01 * scale * 0.15}), 0.03);
  gait.setCommand(turn);
  EXPECT_EQ(gait.degradation().clamped_commands, 1);
  EXPECT_NEAR(gait.commandTarget().wz, scale * 0.15, 1e-15);
  const std::vector<Tick> ticks = run(gait, 18.0);
  EXPECT_GE(minSwingMargin(ticks), 0.015 - 1e-9);
  EXPECT_EQ(gait.degradation().reduced_margins, 0);
}

// A change while a cycle is under way that moves the footprint at its end by more than twice the
// margin waits for the cycle's end: the cycle's steps land where the command they started under puts them (the footprint carried by that command's frame to the
// cycle's end, the literal arc), and the change applies at the end. Before the cycle's first
// lift-off a change applies at once.
TEST(Gait, ACommandChangeMidCycleWaitsForTheCyclesEnd) {
  const FootPositions feet = littleDogFeet();
  const VelocityCommand walk{0.0133, 0.0, 0.0}, stop{0.0, 0.0, 0.0};
  Gait gait(crawl(0), feet, startPose(feet));
  gait.setCommand(walk);
  Driver drive{gait};
  drive.run(0.5);  // the first lift-off (hr) is at 0.75 s
  gait.setCommand({0.0, 0.0, 0.02});
  EXPECT_TRUE(std::isnan(gait.commandDeferredUntil()));
  EXPECT_EQ(gait.commandTarget().wz, 0.02);
  gait.setCommand(walk);
  drive.run(1.5);  // hr in the air
  // A small change moves the footprint at the cycle's end by less than twice the margin (0.0013
  // m/s for 4.5 s: 6 mm): at once. A stop moves it by 6 cm: it waits.
  gait.setCommand({0.012, 0.0, 0.0});
  EXPECT_TRUE(std::isnan(gait.commandDeferredUntil()));
  EXPECT_EQ(gait.commandTarget().vx, 0.012);
  gait.setCommand(walk);
  EXPECT_TRUE(std::isnan(gait.commandDeferredUntil()));
  gait.setCommand(stop);
  EXPECT_EQ(gait.commandDeferredUntil(), 6.0);
  EXPECT_EQ(gait.commandTarget().vx, 0.0);  // what was asked
  EXPECT_EQ(gait.degradation().deferred_commands, 1);
  drive.run(5.99);
  EXPECT_NEAR(gait.command().vx, walk.vx, 1e-6);  // still walking the cycle
  const PlanarPose at_end = gait.headingFrame().predict(6.0);
  drive.run(6.01);
  ASSERT_EQ(gait.landed().size(), 4u);
  for (const PlannedStep& s : gait.landed()) {
    const Eigen::Vector2d expected = at_end.toWorld(feet[s.leg].head<2>() - centroidOf(feet));
    EXPECT_LT((s.target.head<2>() - expected).norm(), 1e-9) << s.leg;
  }
  drive.run(7.0);
  EXPECT_TRUE(std::isnan(gait.commandDeferredUntil()));
  EXPECT_LT(gait.command().vx, 0.5 * walk.vx);  // blending to the stop since 6 s
}

TEST(Gait, AnOpenEndedWalkStandsOnAZeroCommandAndStartsAgain) {
  const FootPositions feet = littleDogFeet();
  GaitSettings s = crawl(0);
  Gait gait(s, feet, startPose(feet));
  Driver drive{gait};
  drive.run(5.0);
  gait.setCommand({0.0, 0.0, 0.0});
  // A zero command: the rest of this cycle and one more are walked, then no step is planned.
  std::vector<Tick> ticks = drive.run(30.0);
  double last_swing = -1.0;
  for (const Tick& k : ticks)
    if (!k.phase.swinging.empty()) last_swing = k.t;
  EXPECT_GT(last_swing, 6.0);
  EXPECT_LT(last_swing, 18.0);
  EXPECT_FALSE(ticks.back().phase.walking);
  // Standing, the COG rests at the feet's centroid.
  const Tick& stand = ticks.back();
  EXPECT_LT((stand.cog.position - centroidOf(stand.feet)).norm(), 1e-9);
  EXPECT_LT(stand.cog.velocity.norm(), 1e-12);
  // A command walks again.
  gait.setCommand({0.0133, 0.0, 0.0});
  ticks = drive.run(50.0);
  bool swung = false;
  for (const Tick& k : ticks) swung = swung || (k.t > 30.0 && !k.phase.swinging.empty());
  EXPECT_TRUE(swung);
  EXPECT_GE(minSwingMargin(ticks), 0.015 - 1e-9);
}

}  // namespace
}  // namespace legik
