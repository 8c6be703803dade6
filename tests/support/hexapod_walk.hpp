// The hexapod testbot's walks on flat ground (issue 20, target 1; docs/hexapod.md), shared by
// the short (tests/sim/hexapod_walk_test.cpp) and the long (tests/long/hexapod_long_walk_test.cpp)
// tests: one walk, run as `legik walk` runs it, and the checks both apply.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "legik/sim/walk_options.hpp"

namespace legik::testing {

struct HexapodWalk {
  const char* gait;
  const char* control;
  const char* controller;
};

inline std::string hexapodWalkName(const ::testing::TestParamInfo<HexapodWalk>& info) {
  return std::string(info.param.gait) + "_" + info.param.control + "_" + info.param.controller;
}

// Walks `cycles` cycles and checks: no fall; the base trails the planned distance by at most one
// stride (it starts and stops over the stance's footprint: the start-up and the final stand);
// the COG's tracking error below the plan's margin (the plan keeps the COG that far inside the
// support region, so the real COG stays inside it).
inline void expectHexapodWalks(const HexapodWalk& w, int cycles) {
  const RobotDescription robot =
      RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/hexapod.robot.json");
  sim::WalkOptions o;
  o.gait = w.gait;
  o.control = w.control;
  o.controller = w.controller;
  o.cycles = cycles;
  o.cycles_given = true;
  o.out = "";
  o.figures = false;
  o.physics_floor = false;
  const sim::WalkSettings settings = sim::makeSettings(robot, o, sim::parseMethod(w.controller));
  const sim::WalkMetrics m = sim::runWalk(robot, settings, o, w.controller);
  EXPECT_FALSE(m.fell) << m.end;
  EXPECT_GE(m.distance, m.planned_distance - settings.gait.stride);
  EXPECT_LT(m.cog_max, settings.gait.stability_margin);
}

}  // namespace legik::testing
