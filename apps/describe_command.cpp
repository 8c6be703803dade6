// `legik describe ROBOT.urdf [--out ROBOT.robot.json]`: a robot description written from a URDF
// (legik/urdf/robot_describer.hpp; the rules in docs/describe.md), printed with what it
// inferred and what it could not, then loaded back as `legik walk --robot` will load it.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/urdf/robot_describer.hpp"

namespace legik::cli {

void addDescribeCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("describe", "Write a robot description for a legged robot's URDF (docs/describe.md)");
  auto urdf_path = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  cmd->add_option("urdf", *urdf_path, "The robot's URDF")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", *out, "Description to write (default: the URDF's name with .robot.json, in the current folder)");
  cmd->add_flag("--force", *force, "Overwrite --out if it exists");
  cmd->callback([urdf_path, out, force] {
    const urdf::DescribedRobot robot = urdf::describeRobot(*urdf_path);
    for (const std::string& w : robot.urdf_warnings) std::cerr << "legik: warning: " << w << "\n";
    std::fputs(urdf::describeReport(robot).c_str(), stdout);
    const std::string path = out->empty() ? urdf::defaultDescriptionPath(*urdf_path) : *out;
    urdf::writeDescription(robot, *urdf_path, path, *force);
    std::printf("wrote %s; walk it with: legik walk --robot %s\n", path.c_str(), path.c_str());
  });
}

}  // namespace legik::cli
