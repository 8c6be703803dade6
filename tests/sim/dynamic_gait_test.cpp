// The dynamic gaits' defaults (issue 19: "legik walk --gait trot with no other option must
// walk"): their period, scaled from LittleDog's by an equal Froude number, and the walks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "legik/sim/leg_reach.hpp"
#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

const std::string kLittleDog = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json";
const std::string kTestbots = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/";

TEST(DynamicGaits, PeriodIsLittleDogsScaledByEqualFroudeNumber) {
  const RobotDescription dog = RobotDescription::load(kLittleDog);
  const Model dog_model = dog.buildModel();
  EXPECT_NEAR(dynamicGaitPeriod(dog, dog_model), 0.6, 5e-4);
  for (const char* name : {"trotbot", "longdog"}) {
    const RobotDescription robot = RobotDescription::load(kTestbots + name + ".robot.json");
    const Model model = robot.buildModel();
    // T / √L is the same for every robot (the Froude number v² / (g L) with v ∝ L / T).
    EXPECT_NEAR(dynamicGaitPeriod(robot, model) / std::sqrt(meanLegReach(robot, model)),
                dynamicGaitPeriod(dog, dog_model) / std::sqrt(meanLegReach(dog, dog_model)), 1e-12)
        << name;
  }
}

// `legik walk --gait trot` with nothing else: the trot's period, the ZMP plan, and it walks
// (3 cycles here; 10 in the long tests), in both control modes. A --period given is kept.
TEST(DynamicGaits, TheTrotWalksFromItsDefaults) {
  const RobotDescription dog = RobotDescription::load(kLittleDog);
  for (const char* control : {"servo", "torque"}) {
    SCOPED_TRACE(control);
    WalkOptions o;
    o.robot = kLittleDog;
    o.gait = "trot";
    o.control = control;
    o.cycles = 3;
    const WalkSettings s = makeSettings(dog, o, BalanceMethod::Method3);
    EXPECT_NEAR(s.pattern.period, dynamicGaitPeriod(dog, dog.buildModel()), 1e-12);
    EXPECT_EQ(s.cog_plan, CogPlan::Zmp);
    WalkSimulation walk(dog, s);
    const WalkMetrics m = walk.run();
    EXPECT_FALSE(m.fell) << m.end;
    EXPECT_GT(m.distance, 0.9 * m.planned_distance);
  }
  WalkOptions o;
  o.robot = kLittleDog;
  o.gait = "trot";
  o.period = 0.4;
  EXPECT_EQ(makeSettings(dog, o, BalanceMethod::Method3).pattern.period, 0.4);
}

}  // namespace
}  // namespace legik::sim
