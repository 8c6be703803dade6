// The bipedbot walks on its flat soles (issue 21): two legs in turn with double support between
// (a custom gait: lift-offs at 0 and 1/2, each foot in the air 0.4 of the cycle), the cart-table
// ZMP plan over the soles' polygons, torque mode, methods 1 and 3. 20 steps of 0.125 m at 0.8 s
// each, docs/testbots.md's walk (the target is 0.15 m steps).
#include <gtest/gtest.h>

#include <string>

#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

TEST(BipedWalk, TheBipedbotWalksTwentyStepsOnItsFlatSoles) {
  const std::string path = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/bipedbot.robot.json";
  const RobotDescription robot = RobotDescription::load(path);
  for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method3}) {
    SCOPED_TRACE(toString(method));
    WalkOptions o;
    o.robot = path;
    o.gait = "custom";
    o.gait_phases = {0.0, 0.5};
    o.gait_swing = {0.4};
    o.cog_plan = "zmp";
    o.control = "torque";
    o.period = 1.6;
    o.stride = 0.25;
    o.lift = 0.04;
    o.cycles = 10;
    WalkSimulation walk(robot, makeSettings(robot, o, method));
    const WalkMetrics m = walk.run();
    EXPECT_FALSE(m.fell) << m.end;
    EXPECT_GT(m.distance, 0.95 * m.planned_distance);
    EXPECT_LT(m.cog_rms, 0.005);
  }
}

}  // namespace
}  // namespace legik::sim
