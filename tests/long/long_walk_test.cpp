// Walks that last, and walks that are disturbed: 30-cycle walks per controller family, pushes
// on the base that the walk must survive or end by falling (never by an exception), and the
// robustness study on a tiny grid. (Labelled "long" in CMake: the sanitizer run skips them.)
#include <gtest/gtest.h>

#include <cmath>

#include "legik/sim/robustness.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

const std::string kLittleDog = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json";

WalkMetrics walkFor(BalanceMethod method, int cycles, std::vector<Push> pushes = {}) {
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  WalkSettings settings = WalkSettings::forRobot(robot);
  settings.gait.cycles = cycles;
  settings.controller.method = method;
  settings.distortion_every = 0;
  settings.pushes = std::move(pushes);
  WalkSimulation sim(robot, settings);
  return sim.run();
}

class LongWalk : public ::testing::TestWithParam<BalanceMethod> {};

// Before footholds were nominal and the posture level compensated, every controller fell within
// 8–12 cycles (1.5 m) as the stance widened by ~3 mm per foot and cycle and the base sank.
TEST_P(LongWalk, ThirtyCyclesWithoutFallingOrDrifting) {
  const WalkMetrics m = walkFor(GetParam(), 30);
  EXPECT_FALSE(m.fell) << m.end;
  EXPECT_GE(m.distance, 0.9 * m.planned_distance);
  // The target for the height: within 5 mm of where the walk started.
  EXPECT_LT(m.final_height_error, 0.005);
  // Errors do not accumulate: the stance after 30 cycles is no further from nominal than after
  // 3 (within 2 mm, a third of the ~6 mm the sphere feet roll in one stance, the largest
  // per-cycle effect), where a drifting stance gained ~3 mm per cycle, 90 mm over 30.
  const WalkMetrics short_walk = walkFor(GetParam(), 3);
  EXPECT_LT(m.final_stance_error, short_walk.final_stance_error + 0.002);
  EXPECT_EQ(m.gait_reduced_margins, 0);
}

INSTANTIATE_TEST_SUITE_P(Controllers, LongWalk,
                         ::testing::Values(BalanceMethod::Method1, BalanceMethod::Method3, BalanceMethod::AdaptiveMethod3),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(PushedWalk, AShoveEndsTheWalkByFinishingOrFallingNeverByAnException) {
  // The case: a lateral shove of 12–15 N for 0.1 s in mid-walk made the re-planning throw
  // "impossible gait" out of tick(). Now every push either is survived or ends in a fall, and
  // the gait reports what it gave up. 80 N is far beyond what a 2.7 kg crawl survives.
  const int order[4] = {3, 1, 2, 0};  // LittleDog's crawl: hr, fr, hl, fl
  const double mid_swing = pushTime(oneLegAtATime("crawl", 6.0, order, 0.5), PushPhase::MidSwing, 5);
  for (double force : {12.0, 15.0, 80.0}) {
    for (double direction : {0.0, 90.0, 270.0}) {
      const double a = direction * M_PI / 180.0;
      WalkMetrics m;
      EXPECT_NO_THROW(m = walkFor(BalanceMethod::Method3, 3, {{mid_swing, force * Eigen::Vector3d(std::cos(a), std::sin(a), 0), 0.1}}))
          << force << " N at " << direction << " deg";
      EXPECT_TRUE(m.end == "finished" || m.fell) << m.end;
      if (force == 80.0) {
        EXPECT_TRUE(m.fell) << "80 N for 0.1 s (2.9 m/s on 2.7 kg) is survived?";
      }
    }
  }
}

TEST(PushedWalk, ThePhysicsFloorReplaysThePushToo) {
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  WalkSettings settings = WalkSettings::forRobot(robot);
  settings.gait.cycles = 1;
  settings.pushes = {{2.0, Eigen::Vector3d(5.0, -3.0, 0.0), 0.1}};
  WalkSimulation sim(robot, settings);
  sim.run();
  sim.replayTorques();
  EXPECT_TRUE(sim.replayMatchedTheWalk());
}

TEST(Robustness, BisectsTheLargestSurvivablePushOnATinyGrid) {
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  WalkSettings settings = WalkSettings::forRobot(robot);
  settings.controller.method = BalanceMethod::Method1;
  RobustnessSettings study;
  study.directions_deg = {90.0};
  study.phases = {PushPhase::FourLegStance};
  study.iterations = 3;
  study.friction_iterations = 2;
  study.cycles = 2;
  const RobustnessReport r = measureRobustness(robot, settings, study);
  ASSERT_EQ(r.pushes.size(), 1u);
  const PushResult& p = r.pushes[0];
  // The bracket is consistent: the survived Δv walks, the failed one falls, and they are one
  // bisection step (max / 2^3) apart. The push that gives Δv: the force m Δv / d on the base, m
  // the sum of the URDF's link masses (read here from MuJoCo's own body masses).
  EXPECT_LT(p.largest_dv, p.smallest_failed_dv);
  EXPECT_NEAR(p.smallest_failed_dv - p.largest_dv, study.max_dv / 8.0, 1e-12);
  WalkSimulation probe(robot, settings);
  double mass = 0.0;
  for (int b = 0; b < probe.mujoco().mjModelPtr()->nbody; ++b) mass += probe.mujoco().mjModelPtr()->body_mass[b];
  EXPECT_NEAR(r.mass, mass, 1e-9 * mass);
  EXPECT_NEAR(p.largest_force, mass * p.largest_dv / study.push_duration, 1e-9 * (1.0 + p.largest_force));
  EXPECT_NEAR(p.largest_impulse, mass * p.largest_dv, 1e-9 * (1.0 + p.largest_impulse));
  WalkSettings s = settings;
  s.gait.cycles = study.cycles;
  s.pushes = {{p.push_time, mass * p.largest_dv / study.push_duration * Eigen::Vector3d::UnitY(), study.push_duration}};
  EXPECT_TRUE(walksWithoutFalling(robot, s));
  s.pushes[0].force = mass * p.smallest_failed_dv / study.push_duration * Eigen::Vector3d::UnitY();
  EXPECT_FALSE(walksWithoutFalling(robot, s));
  EXPECT_GT(r.lowest_friction, study.min_friction - 1e-12);
  EXPECT_LE(r.lowest_friction, study.max_friction);
  EXPECT_EQ(r.walks, 1 + 3 + 2 + 2);
}

}  // namespace
}  // namespace legik::sim
