// `legik mjcf`: the MuJoCo scene generated for a robot description.
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::cli {

void addMjcfCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("mjcf", "Write the MuJoCo scene (MJCF) generated from a robot description");
  struct Options {
    std::string robot = defaultRobotPath();
    std::string output = "-";
  };
  auto o = std::make_shared<Options>();
  cmd->add_option("--robot", o->robot, "Robot description (JSON)")->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "Output file ('-': standard output)");
  cmd->callback([o] {
    const RobotDescription robot = loadRobot(o->robot);
    const std::string xml = sim::generateMjcf(robot.buildModel(), robot);
    if (o->output == "-") {
      std::cout << xml;
      return;
    }
    std::ofstream out(o->output);
    if (!(out << xml)) throw InvalidArgument("cannot write " + o->output);
  });
}

}  // namespace legik::cli
