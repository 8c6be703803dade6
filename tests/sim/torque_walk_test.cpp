// LittleDog under torque control in MuJoCo (`legik walk --control torque`): the paper's tasks at
// the acceleration level, contact-consistent inverse-dynamics torques straight to the motors.
// What these assert is what holds today: the standing phase and the first swing, up to its
// touch-down. The full walk does not yet survive the first touch-down (README, "Torque
// control": the landed foot chatters and slides, the robot falls near t = 2.5 s); no test
// here claims otherwise.
#include <gtest/gtest.h>

#include <map>

#include "legik/error.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {
namespace {

const std::string kLittleDog = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json";

const std::vector<WalkSample>& torqueWalk(BalanceMethod method) {
  static std::map<int, std::vector<WalkSample>> logs;
  auto it = logs.find(static_cast<int>(method));
  if (it != logs.end()) return it->second;
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  WalkSettings settings = WalkSettings::forRobot(robot);
  settings.gait.cycles = 1;
  settings.controller.method = method;
  settings.control = ControlMode::Torque;
  WalkSimulation sim(robot, settings);
  sim.run();
  return logs.emplace(static_cast<int>(method), sim.log()).first->second;
}

// The index of the first lift-off and of the first tick after it without a swing leg.
std::pair<size_t, size_t> firstSwing(const std::vector<WalkSample>& log) {
  size_t lift = 0;
  while (lift < log.size() && !log[lift].lift_off) ++lift;
  size_t down = lift;
  while (down < log.size() && log[down].swing_leg >= 0) ++down;
  return {lift, down};
}

class TorqueMode : public ::testing::TestWithParam<BalanceMethod> {};

// While standing, the inverse dynamics predicts the contact forces MuJoCo's soft contacts
// produce. 0.3 N (4 % of a foot's ~6.7 N): what the model leaves out — the contact's own
// compliance and the torques held over the 2 ms control period — measured at ≤ 0.1 N.
TEST_P(TorqueMode, PlannedContactForcesMatchMujocosWhileStanding) {
  const std::vector<WalkSample>& log = torqueWalk(GetParam());
  const auto [lift, down] = firstSwing(log);
  ASSERT_GT(lift, 100u);
  for (size_t i = 10; i < lift; ++i)
    for (int leg = 0; leg < 4; ++leg)
      EXPECT_NEAR(log[i].planned_force[leg].z(), log[i].contact_force[leg], 0.3) << "t " << log[i].t << " leg " << leg;
}

// Up to the first touch-down: level body, height held, the swing foot on its spline, every
// planned force pushing and inside the friction cone. Bounds: 3 mm and 0.02 rad are a tenth
// of the lift (25 mm) and of the fall test's 0.6 rad / 2; measured ~1 mm and ~0.01 rad.
TEST_P(TorqueMode, StandsAndSwingsTheFirstLegOnItsSpline) {
  const std::vector<WalkSample>& log = torqueWalk(GetParam());
  const auto [lift, down] = firstSwing(log);
  ASSERT_LT(down, log.size());
  ASSERT_GT(down - lift, 100u) << "the swing lasts ~0.75 s = 375 ticks";
  const double z0 = log.front().cog.z();
  for (size_t i = 0; i < down; ++i) {
    const WalkSample& s = log[i];
    EXPECT_NEAR(s.cog.z(), z0, 3e-3) << "t " << s.t;
    EXPECT_LT(std::abs(s.base_rpy.x()), 0.02) << "t " << s.t;
    EXPECT_LT(std::abs(s.base_rpy.y()), 0.02) << "t " << s.t;
    EXPECT_TRUE(s.forces_feasible) << "t " << s.t;
    EXPECT_LT((s.cog.head<2>() - s.cog_desired.head<2>()).norm(), 3e-3) << "t " << s.t;
    if (s.swing_leg >= 0) {
      EXPECT_LT((s.foot[s.swing_leg] - s.foot_desired[s.swing_leg]).norm(), 3e-3) << "t " << s.t;
    }
  }
  // The foot did lift: its highest point within 3 mm of the planned 25 mm.
  double lift_height = 0.0;
  const int leg = log[lift].swing_leg;
  for (size_t i = lift; i < down; ++i) lift_height = std::max(lift_height, log[i].foot[leg].z() - log[lift].foot[leg].z());
  EXPECT_NEAR(lift_height, 0.025, 3e-3);
}

INSTANTIATE_TEST_SUITE_P(LittleDog, TorqueMode, ::testing::Values(BalanceMethod::Method1, BalanceMethod::Method3),
                         [](const auto& info) { return std::string(toString(info.param)); });

TEST(TorqueModeSettings, BadControlModeAndDampingAreRefused) {
  EXPECT_THROW(parseControlMode("bogus"), InvalidArgument);
  EXPECT_EQ(parseControlMode("torque"), ControlMode::Torque);
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  WalkSettings settings = WalkSettings::forRobot(robot);
  settings.torque_joint_damping = -1.0;
  EXPECT_THROW(settings.validate(), InvalidArgument);
  settings.torque_joint_damping = 0.0;
  settings.torque_gains.swing.kd = std::nan("");
  EXPECT_THROW(settings.validate(), InvalidArgument);
}

}  // namespace
}  // namespace legik::sim
