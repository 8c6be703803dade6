// Issue 18's target 2 in short form: a constant side force of 10 % of LittleDog's weight for 5 s
// is walked through (no fall, >= 90 % of the planned distance) at the 1.2 s ZMP pace, in servo
// and torque mode, methods 1 and 3 (docs/robustness.md has all 8 directions and the 6 s pace).
#include <gtest/gtest.h>

#include <string>

#include "legik/model/dynamics.hpp"
#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

const std::string kLittleDog = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json";

TEST(SustainedLoad, TenPercentOfTheWeightSidewaysForFiveSecondsIsWalkedThrough) {
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  const double weight = robot.buildModel().totalMass() * -kGravity.z();
  for (const char* control : {"servo", "torque"}) {
    for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method3}) {
      SCOPED_TRACE(std::string(control) + ", " + toString(method));
      WalkOptions o;
      o.robot = kLittleDog;
      o.period = 1.2;
      o.cycles = 10;
      o.control = control;
      WalkSettings s = makeSettings(robot, o, method);
      s.pushes.push_back({1.0, Eigen::Vector3d(0.0, 0.1 * weight, 0.0), 5.0});
      WalkSimulation walk(robot, s);
      const WalkMetrics m = walk.run();
      EXPECT_FALSE(m.fell) << m.end;
      EXPECT_GE(m.distance, 0.9 * m.planned_distance);
      EXPECT_GT(m.cog_max, 0.003);  // the load was felt (1 mm without it)
    }
  }
}

}  // namespace
}  // namespace legik::sim
