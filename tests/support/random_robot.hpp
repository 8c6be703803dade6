// A random tree robot built in code: random parents, revolute/continuous/prismatic/fixed
// joints, oblique axes, rotated origins, random (physical) inertias, a few massless links.
#pragma once

#include <Eigen/Geometry>
#include <random>
#include <string>

#include "legik/model/model_builder.hpp"

namespace legik::testing {

inline Model randomRobot(std::mt19937& rng, int links = 14) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto rotation = [&] { return Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix(); };
  ModelBuilder b("random");
  for (int i = 0; i < links; ++i) {
    LinkSpec l;
    l.name = "link" + std::to_string(i);
    if (i % 5 != 4) {  // every fifth link is massless
      l.mass = 0.1 + 0.5 * (u(rng) + 1.0);
      l.com = 0.05 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      const Eigen::Matrix3d R = rotation();
      const Eigen::Vector3d d = Eigen::Vector3d(1.0 + 0.3 * u(rng), 1.0 + 0.3 * u(rng), 1.0 + 0.3 * u(rng)) * 1e-3;
      l.inertia = R * d.asDiagonal() * R.transpose();
    }
    b.addLink(l);
  }
  for (int i = 1; i < links; ++i) {
    JointSpec j;
    j.name = "joint" + std::to_string(i);
    j.parent = "link" + std::to_string(std::uniform_int_distribution<int>(0, i - 1)(rng));
    j.child = "link" + std::to_string(i);
    const int kind = i % 4;
    j.type = kind == 0 ? JointSpecType::Prismatic : kind == 1 ? JointSpecType::Fixed
           : kind == 2 ? JointSpecType::Continuous : JointSpecType::Revolute;
    j.origin_rotation = rotation();
    j.origin_translation = 0.1 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    j.axis = i % 3 == 0 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d(u(rng), u(rng), u(rng));
    j.lower_limit = -2.0;
    j.upper_limit = 2.0;
    b.addJoint(j);
  }
  b.addFrame({"probe", "link" + std::to_string(links - 1), Eigen::Vector3d(0.03, -0.02, 0.05), rotation()});
  return b.build();
}

}  // namespace legik::testing
