#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace legik::cli {

// The default robot: LittleDog's description in the source tree (or the installed copy).
std::string defaultRobotPath();

void addKinematicsCommand(CLI::App& app);
void addMjcfCommand(CLI::App& app);

}  // namespace legik::cli
