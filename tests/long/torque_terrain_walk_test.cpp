// Torque mode over the terrain boards (issue 10's targets in the other control mode): no fall
// and at least 90 % of the board's length, per method family. Before the knees' barrier
// (KneeSingularityGuard) method 1 fell on the slope at 17.4 s (28 % of it) and on the mesa at
// 20.2 s, its stretched hind knees flipped onto their joint limits.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "legik/sim/walk_simulation.hpp"
#include "legik/terrain/boards.hpp"

namespace legik::sim {
namespace {

const std::string kLittleDog = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json";

struct TorqueBoardWalk {
  const char* board;
  BalanceMethod method;
  bool rolling_contact = true;
};

class TorqueTerrainWalk : public ::testing::TestWithParam<TorqueBoardWalk> {};

TEST_P(TorqueTerrainWalk, CrossesTheBoardWithoutFalling) {
  const TorqueBoardWalk& w = GetParam();
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  const Board board = makeBoard(w.board, 1);
  WalkSettings settings = WalkSettings::forRobot(robot);
  settings.controller.method = w.method;
  settings.control = ControlMode::Torque;
  settings.rolling_contact = w.rolling_contact;
  settings.terrain = std::make_shared<const HeightMap>(board.map);
  settings.gait.cycles = static_cast<int>(std::ceil(board.length / settings.gait.stride - 1e-9));
  WalkSimulation sim(robot, settings);
  const WalkMetrics m = sim.run();
  EXPECT_FALSE(m.fell) << m.end;
  EXPECT_GE(m.distance, 0.9 * board.length);
}

INSTANTIATE_TEST_SUITE_P(Boards, TorqueTerrainWalk,
                         ::testing::Values(TorqueBoardWalk{"slope", BalanceMethod::Method1},
                                           // Holding the feet's contact points (rolling), methods 1, 3 and
                                           // adaptive fall off the mesa at 39.5-40.0 s: the first front foot
                                           // stepping down hangs 25-45 mm above the lower ground, out of
                                           // reach, while the body's height reference rises. Holding the
                                           // centres (the paper's reading) it crosses.
                                           TorqueBoardWalk{"mesa", BalanceMethod::Method1, false},
                                           TorqueBoardWalk{"steps", BalanceMethod::Method3}),
                         [](const auto& info) {
                           return std::string(info.param.board) + "_" + toString(info.param.method) +
                                  (info.param.rolling_contact ? "" : "_centre");
                         });

// The knees' branch held as a joint limit in the solve instead of the barrier (issue 20, item
// 4): with neither, method 1 falls off the barrier board (23.4 s, docs/joint-limits.md: its hind
// knee flips); with the branch limit alone it crosses, as with the barrier.
TEST(TorqueTerrainWalk, TheKneeBranchAsAJointLimitReplacesTheBarrier) {
  const RobotDescription robot = RobotDescription::load(kLittleDog);
  const Board board = makeBoard("barrier", 1);
  const auto walk = [&](double branch) {
    WalkSettings settings = WalkSettings::forRobot(robot);
    settings.controller.method = BalanceMethod::Method1;
    settings.control = ControlMode::Torque;
    settings.torque_knee_guard.margin = 0.0;
    settings.knee_branch = branch;
    settings.terrain = std::make_shared<const HeightMap>(board.map);
    settings.gait.cycles = static_cast<int>(std::ceil(board.length / settings.gait.stride - 1e-9));
    return WalkSimulation(robot, settings).run();
  };
  const WalkMetrics without = walk(0.0);
  EXPECT_TRUE(without.fell) << "the control: nothing keeps the knees on their branch";
  const WalkMetrics with = walk(0.1);
  EXPECT_FALSE(with.fell) << with.end;
  EXPECT_GE(with.distance, 0.9 * board.length);
  EXPECT_GT(with.joint_limit_share, 0.0);  // the limit was held
}

}  // namespace
}  // namespace legik::sim
