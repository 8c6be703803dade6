#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "legik/sim/walk_simulation.hpp"

namespace legik::cli {

// The default robot: LittleDog's description in the source tree (or the installed copy).
std::string defaultRobotPath();

void addKinematicsCommand(CLI::App& app);
void addMjcfCommand(CLI::App& app);
void addWalkCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);

// Renders a walk with `settings` offscreen into an MP4 (and a still PNG beside it).
void renderVideo(const RobotDescription& robot, const sim::WalkSettings& settings, const std::string& path);

}  // namespace legik::cli
