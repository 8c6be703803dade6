// The bipedbot (34 kg, two flat soles) stands on its 6-D contacts in the walk (issue 21): the
// stand gait for 6 s in both control modes, its soles held still, the COG held over
// them (torque mode tightly; servo mode's PD joints sag under the weight, and it still stands).
#include <gtest/gtest.h>

#include <string>

#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

TEST(BipedStand, TheBipedbotStandsOnItsFlatSolesInBothModes) {
  const std::string path = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/bipedbot.robot.json";
  const RobotDescription robot = RobotDescription::load(path);
  for (const char* control : {"servo", "torque"}) {
    SCOPED_TRACE(control);
    WalkOptions o;
    o.robot = path;
    o.gait = "stand";
    o.control = control;
    o.period = 6.0;  // one 6 s stand (its gait's cycle is the walk's 1.6 s)
    o.cycles = 1;
    WalkSimulation walk(robot, makeSettings(robot, o, BalanceMethod::Method3));
    const WalkMetrics m = walk.run();
    EXPECT_FALSE(m.fell) << m.end;
    EXPECT_LT(m.stance_slip_max, 0.002);
    EXPECT_LT(m.final_height_error, 0.02);
    if (std::string(control) == "torque") {
      EXPECT_LT(m.cog_rms, 0.002);
      EXPECT_LT(m.final_height_error, 0.002);
    }
  }
}

}  // namespace
}  // namespace legik::sim
