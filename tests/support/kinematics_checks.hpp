// Shared by the kinematics tests: random configurations and central finite-difference
// Jacobians, with the base orientation perturbed on SO(3) (R ← exp([ε e_k]×) R, world frame,
// matching the ω_b columns of legik's Jacobians).
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <random>

#include "legik/model/kinematics.hpp"

namespace legik::testing {

// Joints uniform within their limits (or ±π where unlimited); base anywhere, any orientation.
inline Configuration randomConfiguration(const Model& model, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Configuration q = Configuration::neutral(model);
  for (int j = 0; j < model.jointCount(); ++j) {
    const Body& b = model.body(Model::bodyOfJoint(j));
    const double lo = std::isfinite(b.lower_limit) ? b.lower_limit : -M_PI;
    const double hi = std::isfinite(b.upper_limit) ? b.upper_limit : M_PI;
    q.joints[j] = lo + (hi - lo) * 0.5 * (u(rng) + 1.0);
  }
  q.base_position = Eigen::Vector3d(u(rng), u(rng), u(rng));
  q.base_orientation = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();  // large rotations
  return q;
}

// q perturbed by ε along velocity coordinate i.
inline Configuration perturbed(const Model& model, const Configuration& q, int i, double eps) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.velocityCount());
  v[i] = 1.0;
  Configuration out = q;
  integrate(model, out, v, eps);
  return out;
}

// Central differences of a world-point function x(q): a 3×(n+6) Jacobian.
inline Matrix3X numericJacobian(const Model& model, const Configuration& q,
                                const std::function<Eigen::Vector3d(const Configuration&)>& x,
                                double eps = 1e-6) {
  Matrix3X J(3, model.velocityCount());
  for (int i = 0; i < model.velocityCount(); ++i)
    J.col(i) = (x(perturbed(model, q, i, eps)) - x(perturbed(model, q, i, -eps))) / (2 * eps);
  return J;
}

// Central differences of a frame's orientation: ω columns from log(R(+ε) R(−ε)ᵀ) / 2ε.
inline Matrix3X numericAngularJacobian(const Model& model, const Configuration& q,
                                       const std::function<Eigen::Matrix3d(const Configuration&)>& R,
                                       double eps = 1e-6) {
  Matrix3X J(3, model.velocityCount());
  for (int i = 0; i < model.velocityCount(); ++i)
    J.col(i) = rotationLog(R(perturbed(model, q, i, eps)) * R(perturbed(model, q, i, -eps)).transpose()) / (2 * eps);
  return J;
}

inline Eigen::Vector3d framePosition(const Model& model, const Configuration& q, int frame) {
  Data data(model);
  forwardKinematics(model, data, q);
  return data.frame_position[frame];
}

inline Eigen::Vector3d cogPosition(const Model& model, const Configuration& q) {
  Data data(model);
  forwardKinematics(model, data, q);
  centerOfGravity(model, data);
  return data.cog;
}

}  // namespace legik::testing
