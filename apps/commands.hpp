#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "legik/sim/walk_simulation.hpp"

namespace legik::cli {

// The folder holding robots/ and scripts/: P/share/legik for an installed P/bin/legik, else
// the source tree (data_directory.cpp).
const std::filesystem::path& dataDirectory();
// The default robot: LittleDog's description in dataDirectory().
std::string defaultRobotPath();
// The figure script, scripts/plot_walk.py in dataDirectory().
std::string plotScriptPath(const std::string& name = "plot_walk.py");

// RobotDescription::load(path), and what the URDF loader overlooked printed on stderr.
RobotDescription loadRobot(const std::string& path);

void addKinematicsCommand(CLI::App& app);
void addMjcfCommand(CLI::App& app);
void addWalkCommand(CLI::App& app);
void addCompareCommand(CLI::App& app);
void addRobustnessCommand(CLI::App& app);
void addSweepCommand(CLI::App& app);
void addTerrainCommand(CLI::App& app);
void addDescribeCommand(CLI::App& app);
void addViewCommand(CLI::App& app);

}  // namespace legik::cli
