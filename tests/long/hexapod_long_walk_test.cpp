// The hexapod testbot walking on flat ground (issue 20, target 1; docs/hexapod.md): the walks
// that stand today, in torque mode with method 3, a wave and a tripod, 10 cycles. Their 2-cycle
// versions are in tests/sim/hexapod_walk_test.cpp.
#include <gtest/gtest.h>

#include "legik/sim/walk_options.hpp"

namespace legik::sim {
namespace {

const std::string kHexapod = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/hexapod.robot.json";

struct HexapodWalk {
  const char* gait;
  const char* control;
  const char* controller;
};

WalkMetrics walkHexapod(const HexapodWalk& w, int cycles, double* margin, double* stride) {
  const RobotDescription robot = RobotDescription::load(kHexapod);
  WalkOptions o;
  o.gait = w.gait;
  o.control = w.control;
  o.controller = w.controller;
  o.cycles = cycles;
  o.cycles_given = true;
  o.out = "";
  o.figures = false;
  o.physics_floor = false;
  const WalkSettings settings = makeSettings(robot, o, parseMethod(w.controller));
  *margin = settings.gait.stability_margin;
  *stride = settings.gait.stride;
  return runWalk(robot, settings, o, w.controller);
}

class HexapodLongWalk : public ::testing::TestWithParam<HexapodWalk> {};

TEST_P(HexapodLongWalk, TenCyclesWithoutFallingAndTheCogInsideTheMargin) {
  double margin = 0.0, stride_ = 0.0;
  double* stride = &stride_;
  const WalkMetrics m = walkHexapod(GetParam(), 10, &margin, stride);
  EXPECT_FALSE(m.fell) << m.end;
  // It walks: the base starts and stops over the stance's footprint, so it may trail the
  // planned distance by up to one stride (the start-up and the final stand), not more.
  EXPECT_GE(m.distance, m.planned_distance - *stride);
  // The plan keeps the COG at least `margin` inside the support region; a tracking error below
  // the margin keeps the real COG inside it.
  EXPECT_LT(m.cog_max, margin);
}

INSTANTIATE_TEST_SUITE_P(Walks, HexapodLongWalk,
                         ::testing::Values(HexapodWalk{"wave", "torque", "method3"}, HexapodWalk{"tripod", "torque", "method3"}),
                         [](const auto& info) { return std::string(info.param.gait) + "_" + info.param.control + "_" + info.param.controller; });

}  // namespace
}  // namespace legik::sim
