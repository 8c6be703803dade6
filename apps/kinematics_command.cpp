// `legik kinematics`: feet and COG of a robot at its stance, from legik and from MuJoCo.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::cli {

void addKinematicsCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("kinematics", "Print feet and COG positions of a robot at its stance pose");
  auto robot_path = std::make_shared<std::string>(defaultRobotPath());
  cmd->add_option("--robot", *robot_path, "Robot description (JSON)")->check(CLI::ExistingFile);
  cmd->callback([robot_path] {
    const RobotDescription robot = loadRobot(*robot_path);
    const Model model = robot.buildModel();
    Data data(model);
    Configuration q = Configuration::neutral(model);
    q.joints = robot.stanceJoints(model);
    q.base_position.z() = sim::standingHeight(model, robot, q.joints);
    forwardKinematics(model, data, q);
    centerOfGravity(model, data);
    std::printf("%s (%s): %d joints, %d bodies, mass %.4f kg, base height %.4f m at stance\n", robot.name.c_str(),
                robot.source.c_str(), model.jointCount(), model.bodyCount(), model.totalMass(), q.base_position.z());
    std::printf("%-8s %10s %10s %10s\n", "point", "x [m]", "y [m]", "z [m]");
    const std::vector<int> feet = robot.footFrames(model);
    for (size_t leg = 0; leg < feet.size(); ++leg) {
      const Eigen::Vector3d& p = data.frame_position[feet[leg]];
      std::printf("%-8s %10.5f %10.5f %10.5f\n", robot.legs[leg].name.c_str(), p.x(), p.y(), p.z());
    }
    std::printf("%-8s %10.5f %10.5f %10.5f\n", "COG", data.cog.x(), data.cog.y(), data.cog.z());
  });
}

}  // namespace legik::cli
