#include <iostream>

#include "commands.hpp"

namespace legik::cli {

RobotDescription loadRobot(const std::string& path) {
  RobotDescription robot = RobotDescription::load(path);
  for (const std::string& w : robot.urdfWarnings()) std::cerr << "legik: warning: " << w << "\n";
  return robot;
}

}  // namespace legik::cli
