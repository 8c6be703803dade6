#include "legik/model/configuration.hpp"

#include <algorithm>
#include <cmath>

namespace legik {

Configuration Configuration::neutral(const Model& model) {
  Configuration q;
  q.joints = Eigen::VectorXd::Zero(model.jointCount());
  for (int j = 0; j < model.jointCount(); ++j) {
    const Body& b = model.body(Model::bodyOfJoint(j));
    q.joints[j] = std::clamp(0.0, b.lower_limit, b.upper_limit);
  }
  return q;
}

void integrate(const Model& model, Configuration& q, const Eigen::Ref<const Eigen::VectorXd>& v,
               double dt) {
  const int n = model.jointCount();
  q.joints += dt * v.head(n);
  q.base_position += dt * v.segment<3>(n);
  const Eigen::Vector3d w = dt * v.segment<3>(n + 3);
  const double angle = w.norm();
  if (angle > 0.0) {
    // World-frame angular velocity: the increment multiplies on the left.
    q.base_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle)) * q.base_orientation;
    q.base_orientation.normalize();
  }
}

Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace legik
