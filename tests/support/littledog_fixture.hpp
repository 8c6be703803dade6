// LittleDog for controller tests: its description, model and foot frames, and crawl-like
// configurations (stance posture perturbed, body level-ish at standing height).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "legik/model/configuration.hpp"
#include "legik/urdf/robot_description.hpp"

namespace legik::testing {

struct LittleDogFixture {
  RobotDescription robot = RobotDescription::load(std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/littledog.robot.json");
  Model model = robot.buildModel();
  std::array<int, 4> feet{};
  LittleDogFixture() {
    const std::vector<int> f = robot.footFrames(model);
    for (int leg = 0; leg < 4; ++leg) feet[leg] = f[leg];
  }
  Configuration configuration(std::mt19937& rng) const {
    std::uniform_real_distribution<double> u(-1, 1);
    Configuration q = Configuration::neutral(model);
    q.joints = robot.stanceJoints(model);
    for (int j = 0; j < model.jointCount(); ++j) q.joints[j] += 0.15 * u(rng);
    q.base_position = Eigen::Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.14);
    q.base_orientation = Eigen::AngleAxisd(0.1 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
    return q;
  }
};

}  // namespace legik::testing
