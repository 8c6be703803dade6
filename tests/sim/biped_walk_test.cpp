// The bipedbot walks on its flat soles (issue 21) from its defaults: the walk gait (two legs in
// turn, each foot 0.4 of the cycle in the air, double support between), the cart-table ZMP plan
// over the soles' polygons, its description's 1.6 s cycle and 0.3 m stride, torque mode,
// methods 1 and 3: the 20 steps of 0.15 m at 0.8 s each.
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
    o.control = "torque";
    o.cycles = 10;
    const WalkSettings s = makeSettings(robot, o, method);
    EXPECT_EQ(s.pattern.name, "walk");
    EXPECT_EQ(s.cog_plan, CogPlan::Zmp);
    WalkSimulation walk(robot, s);
    const WalkMetrics m = walk.run();
    EXPECT_FALSE(m.fell) << m.end;
    EXPECT_GT(m.distance, 0.95 * m.planned_distance);
    EXPECT_LT(m.cog_rms, 0.005);
  }
}

}  // namespace
}  // namespace legik::sim
