// Walks driven by velocity commands and goals (issue 17), short versions of its targets
// (tests/long/command_walk_long_test.cpp holds the full ones): LittleDog on flat ground at the
// 1.2 s ZMP crawl. Oracles: the command itself (its integral: the angle turned, the distance
// walked), the goal pose, and finiteness of every joint command.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "support/command_walk.hpp"

namespace legik::sim {
namespace {

using testing::CommandWalk;
using testing::runCommandWalk;
constexpr double kDeg = std::numbers::pi / 180.0;

// A quarter turn in place at 0.25 rad/s: the yaw changes by the command's integral (π/2) within
// 5°, the base stays within 3 cm of where it stood (issue 17, target 1). The stop at 6.28 s comes
// inside a cycle but moves the footprint at its end by less than twice the margin (a turn of
// 0.23 rad at 0.1 m), so it applies at once.
TEST(CommandWalk, TurnsInPlaceByTheCommandsIntegral) {
  const double rate = 0.25, angle = std::numbers::pi / 2;
  for (ControlMode control : {ControlMode::Servo, ControlMode::Torque}) {
    SCOPED_TRACE(toString(control));
    CommandWalk w;
    w.control = control;
    w.commands = {{0.0, {0.0, 0.0, rate}}, {angle / rate, {}}};
    w.duration = angle / rate + 3 * w.period;
    const WalkMetrics m = runCommandWalk(w);
    EXPECT_FALSE(m.fell) << m.end;
    EXPECT_NEAR(m.turned, angle, 5 * kDeg);
    EXPECT_LT(m.base_drift, 0.03);
    EXPECT_EQ(m.clamped_commands, 0);
    EXPECT_EQ(m.deferred_commands, 0);
  }
}

// A quarter of the circle of target 2 (vx 0.05 m/s, 0.25 rad/s: radius 0.2 m): the mean
// velocities of the segment within 10 % of the command.
TEST(CommandWalk, FollowsACircleAtTheCommandedVelocities) {
  CommandWalk w;
  w.commands = {{0.0, {0.05, 0.0, 0.25}}};
  w.duration = (std::numbers::pi / 2) / 0.25;
  const WalkMetrics m = runCommandWalk(w);
  EXPECT_FALSE(m.fell) << m.end;
  ASSERT_FALSE(m.command_segments.empty());
  EXPECT_LT(testing::worstVelocityError(m), 0.10);
  EXPECT_NEAR(m.turned, std::numbers::pi / 2, 10 * kDeg);
}

// Changes right after the hind foot's step at the paper's 6 s pace (the hind-right foot lands a
// stride ahead at 1.6 s): a stop at 1.5 s and a side step at 2 s both fell within 6.5 s when the
// rest of the cycle was re-planned for them; waiting for the cycle's end, both stand, and the
// stop leaves the robot standing still by the end.
TEST(CommandWalk, ChangesRightAfterTheHindStepAtTheStaticPaceDoNotFall) {
  for (const auto& [at, change] : {std::pair{1.5, VelocityCommand{}}, std::pair{2.0, VelocityCommand{0.0, 0.01, 0.0}}}) {
    SCOPED_TRACE(at);
    CommandWalk w;
    w.period = 6.0;
    w.commands = {{0.0, {0.08 / 6.0, 0.0, 0.0}}, {at, change}};
    w.duration = 14.0;
    const WalkMetrics m = runCommandWalk(w);
    EXPECT_FALSE(m.fell) << m.end;
    EXPECT_EQ(m.deferred_commands, 1);
  }
}

// Sideways 3 cycles and back (target 3, shortened): each segment's vy within 10 %.
TEST(CommandWalk, WalksSidewaysAndBack) {
  CommandWalk w;
  w.commands = {{0.0, {0.0, 0.03, 0.0}}, {3.6, {0.0, -0.03, 0.0}}, {7.2, {}}};
  w.duration = 9.6;
  const WalkMetrics m = runCommandWalk(w);
  EXPECT_FALSE(m.fell) << m.end;
  ASSERT_GE(m.command_segments.size(), 2u);
  EXPECT_LT(testing::worstVelocityError(m), 0.10);
  EXPECT_LT(std::abs(m.turned), 5 * kDeg);
}

// A near goal (target 4, shortened): reached within 3 cm and 5°, and the walk then ends.
TEST(CommandWalk, ReachesANearGoal) {
  CommandWalk w;
  w.goal = {{Eigen::Vector2d(0.3, 0.1), 0.5}};
  const WalkMetrics m = runCommandWalk(w);
  EXPECT_FALSE(m.fell) << m.end;
  EXPECT_LT(m.goal_distance, 0.03);
  EXPECT_LT(std::abs(m.goal_heading_error), 5 * kDeg);
  EXPECT_TRUE(std::isfinite(m.goal_reached_time));
}

// Abrupt changes, one far beyond the gait (1 m/s forward, 3 rad/s): the walk goes through them,
// clamps the large one (and says so), and every joint command it sends stays finite (target 5,
// and "a command change never produces a non-finite joint command").
TEST(CommandWalk, AbruptAndExcessiveCommandsAreClampedNeverNonFinite) {
  CommandWalk w;
  w.commands = {{0.0, {0.05, 0.0, 0.0}}, {2.0, {1.0, 0.0, 3.0}}, {3.0, {-0.04, 0.03, 0.0}}, {5.0, {0.0, 0.0, -0.25}},
                {7.0, {}}};
  w.duration = 9.0;
  const RobotDescription robot = RobotDescription::load(testing::kCommandLittleDog);
  WalkSimulation sim(robot, testing::commandWalkSettings(robot, w));
  const WalkMetrics m = sim.run();
  EXPECT_FALSE(m.fell) << m.end;
  EXPECT_GT(m.clamped_commands, 0);
  EXPECT_LT(m.smallest_command_scale, 1.0);
  for (const WalkSample& s : sim.log()) ASSERT_TRUE(s.joint_qdot.allFinite()) << "t = " << s.t;
}

}  // namespace
}  // namespace legik::sim
