#include "legik/sim/leg_reach.hpp"

#include <algorithm>
#include <cstdio>

#include "legik/error.hpp"
#include "legik/model/configuration.hpp"
#include "legik/model/kinematics.hpp"

namespace legik::sim {

void requireSwingWithinReach(const RobotDescription& robot, const Model& model, const GaitParameters& gait) {
  Configuration q = Configuration::neutral(model);
  q.joints = robot.stanceJoints(model);
  Data data(model);
  forwardKinematics(model, data, q);
  const std::vector<int> feet = robot.footFrames(model);
  const Eigen::Vector3d step = 0.75 * gait.stride * Eigen::Vector3d::UnitX();
  const Eigen::Vector3d lift = gait.lift_height * Eigen::Vector3d::UnitZ();
  for (size_t leg = 0; leg < feet.size(); ++leg) {
    const Frame& foot = model.frame(feet[leg]);
    double reach = foot.translation.norm();
    int hip = foot.body;
    for (; hip > 0 && model.body(hip).parent > 0; hip = model.body(hip).parent) reach += model.body(hip).origin_translation.norm();
    const Eigen::Vector3d apex = data.frame_position[feet[leg]] + lift - data.body_position[hip];
    const double d = std::max((apex + step).stableNorm(), (apex - step).stableNorm());
    if (d > reach) {
      char m[256];
      std::snprintf(m, sizeof m,
                    "impossible gait: a lift of %g m with a stride of %g m takes leg '%s' to %g m from its hip, "
                    "beyond its reach of %.3g m",
                    gait.lift_height, gait.stride, robot.legs[leg].name.c_str(), d, reach);
      throw InvalidArgument(m);
    }
  }
}

}  // namespace legik::sim
