// The dynamic gaits' defaults (issue 19: "legik walk --gait trot with no other option must
// walk"): their period (kDynamicGaitPeriod, measured) and the walks, on every quadruped in robots/.
#include <gtest/gtest.h>

#include <string>

#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

const std::string kLittleDog = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json";
const std::string kTestbots = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/";

// `legik walk --gait trot` with nothing else: the trot's period, the ZMP plan, and it walks
// (3 cycles here; 10 in the long tests), in both control modes, on LittleDog and on the testbots
// from 2.6 kg to 13 kg (the 13 kg trotbot fell within 0.84 s in torque mode at the 0.93 s the
// Froude rule gave it). A --period given is kept.
TEST(DynamicGaits, TheTrotWalksFromItsDefaults) {
  for (const std::string& path :
       {kLittleDog, kTestbots + "trotbot.robot.json", kTestbots + "longdog.robot.json", kTestbots + "drakedog.robot.json"}) {
    const RobotDescription robot = RobotDescription::load(path);
    for (const char* control : {"servo", "torque"}) {
      SCOPED_TRACE(robot.name + ", " + control);
      WalkOptions o;
      o.robot = path;
      o.gait = "trot";
      o.control = control;
      o.cycles = 3;
      const WalkSettings s = makeSettings(robot, o, BalanceMethod::Method3);
      EXPECT_EQ(s.pattern.period, kDynamicGaitPeriod);
      EXPECT_EQ(s.cog_plan, CogPlan::Zmp);
      WalkSimulation walk(robot, s);
      const WalkMetrics m = walk.run();
      EXPECT_FALSE(m.fell) << m.end;
      EXPECT_GT(m.distance, 0.9 * m.planned_distance);
    }
  }
  const RobotDescription dog = RobotDescription::load(kLittleDog);
  WalkOptions o;
  o.robot = kLittleDog;
  o.gait = "trot";
  o.period = 0.4;
  EXPECT_EQ(makeSettings(dog, o, BalanceMethod::Method3).pattern.period, 0.4);
}

// --force-cone auto: the cones held for the gaits with two feet down (presets and custom ones),
// weighted for the crawl and the wave, whose numbers were measured so; a choice given is kept.
TEST(DynamicGaits, TheConesAreHeldWhereTwoFeetCarryTheRobot) {
  const RobotDescription dog = RobotDescription::load(kLittleDog);
  const auto cone = [&](WalkOptions o) {
    o.robot = kLittleDog;
    return makeSettings(dog, o, BalanceMethod::Method3).torque_force_cone;
  };
  WalkOptions o;
  EXPECT_EQ(cone(o), ForceCone::Weighted);  // the paper's crawl
  for (const char* gait : {"trot", "walking_trot", "pace", "bound"}) {
    o.gait = gait;
    EXPECT_EQ(cone(o), ForceCone::Pyramid) << gait;
  }
  o.gait = "custom";
  o.cog_plan = "zmp";
  o.gait_phases = {0.0, 0.5, 0.5, 0.0};  // a trot written by hand: two feet down
  o.gait_swing = {0.5};
  EXPECT_EQ(cone(o), ForceCone::Pyramid);
  o.gait_phases = {0.0, 0.25, 0.5, 0.75};  // one leg at a time
  o.gait_swing = {0.2};
  EXPECT_EQ(cone(o), ForceCone::Weighted);
  o = WalkOptions();
  o.gait = "trot";
  o.force_cone = "weighted";
  EXPECT_EQ(cone(o), ForceCone::Weighted);
}

// Issue 19's target 1, torque mode with the cones held (the default for a trot), methods 1 and 3,
// 10 cycles: LittleDog trots at >= 0.25 m/s, the 13 kg trotbot at >= 0.8 m/s, both with stance
// slip <= 5 mm and every planned force inside its cone. The setups are docs/gaits.md's.
TEST(DynamicGaits, TheTrotReachesItsSpeedTargets) {
  struct Case {
    std::string robot;
    double period, stride, speed;
  };
  for (const Case& c : {Case{kLittleDog, 0.3, 0.1, 0.25}, Case{kTestbots + "trotbot.robot.json", 0.22, 0.2, 0.8}}) {
    const RobotDescription robot = RobotDescription::load(c.robot);
    for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method3}) {
      SCOPED_TRACE(robot.name + ", " + toString(method));
      WalkOptions o;
      o.robot = c.robot;
      o.gait = "trot";
      o.control = "torque";
      o.period = c.period;
      o.stride = c.stride;
      o.cycles = 10;
      WalkSimulation walk(robot, makeSettings(robot, o, method));
      const WalkMetrics m = walk.run();
      EXPECT_FALSE(m.fell) << m.end;
      EXPECT_GE(m.speed, c.speed);
      EXPECT_LE(m.stance_slip_max, 0.005);
      EXPECT_LE(m.cone_usage_max, 1.0);
    }
  }
}

// Issue 19's targets 2 and 3 in short form, torque mode, methods 1 and 3: the trotbot's default
// 0.6 s trot turns at 0.5 rad/s and side-steps at 0.1 m/s on commands (achieved within 5 % of
// the command, over whole cycles after its blend), and the walking trot walks 10 cycles on
// LittleDog and the trotbot (the pace does not yet: docs/gaits.md).
TEST(DynamicGaits, TheTrotFollowsTurnAndSideStepCommands) {
  const std::string trotbot = kTestbots + "trotbot.robot.json";
  const RobotDescription robot = RobotDescription::load(trotbot);
  for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method3}) {
    for (const Eigen::Vector3d& command : {Eigen::Vector3d(0.0, 0.0, 0.5), Eigen::Vector3d(0.0, 0.1, 0.0)}) {
      SCOPED_TRACE(std::string(toString(method)) + ", command " + std::to_string(command.y()) + ", " +
                   std::to_string(command.z()));
      WalkOptions o;
      o.robot = trotbot;
      o.gait = "trot";
      o.control = "torque";
      o.commands = {"0:" + std::to_string(command.x()) + "," + std::to_string(command.y()) + "," + std::to_string(command.z())};
      o.duration = 6.0;
      WalkSimulation walk(robot, makeSettings(robot, o, method));
      const WalkMetrics m = walk.run();
      EXPECT_FALSE(m.fell) << m.end;
      const CommandSegment* moving = nullptr;
      for (const CommandSegment& seg : m.command_segments)
        if (seg.commanded.norm() > 0.0) moving = &seg;
      ASSERT_NE(moving, nullptr);
      EXPECT_LT((moving->achieved - command).norm(), 0.05 * command.norm()) << moving->achieved.transpose();
    }
  }
}

TEST(DynamicGaits, TheWalkingTrotWalksTenCycles) {
  for (const std::string& path : {kLittleDog, kTestbots + "trotbot.robot.json"}) {
    const RobotDescription robot = RobotDescription::load(path);
    for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method3}) {
      SCOPED_TRACE(robot.name + ", " + toString(method));
      WalkOptions o;
      o.robot = path;
      o.gait = "walking_trot";
      o.control = "torque";
      o.cycles = 10;
      WalkSimulation walk(robot, makeSettings(robot, o, method));
      const WalkMetrics m = walk.run();
      EXPECT_FALSE(m.fell) << m.end;
      EXPECT_GT(m.distance, 0.9 * m.planned_distance);
      EXPECT_LE(m.cone_usage_max, 1.0);
    }
  }
}

}  // namespace
}  // namespace legik::sim
