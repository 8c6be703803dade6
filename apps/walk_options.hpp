// The walk options on the command line: the shared table (legik/sim/walk_options.hpp) registered
// with CLI11 for `legik walk`, `compare`, `robustness`, `sweep` and `view`, and the figures.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "legik/sim/walk_options.hpp"

namespace legik::cli {

using sim::WalkOptions;
using sim::describeWalk;
using sim::makeSettings;
using sim::parseMethod;
using sim::parsePush;

// Every row of sim::walkOptions() as an option of `cmd` (the per-controller ones only if
// `with_controller`); the robot defaults to LittleDog's description in dataDirectory().
void addWalkOptions(CLI::App& cmd, WalkOptions& o, bool with_controller);
// Runs a walk, measures the physics floor, writes <out>/<name>.csv; returns the metrics.
inline sim::WalkMetrics runAndSave(const RobotDescription& robot, const sim::WalkSettings& settings, const WalkOptions& o,
                                   const std::string& name) {
  return sim::runWalk(robot, settings, o, name);
}
// Runs scripts/<script> on the output folder (if python3 with matplotlib is there).
void plotFigures(const std::string& out, const std::string& script = "plot_walk.py");

}  // namespace legik::cli
