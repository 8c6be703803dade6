// The base rows of J_cᵀ for point contacts at p_i (base origin at 0), written out: the force and
// moment sums A f = [Σ f_i; Σ p_i × f_i], for the tests of the contact-force distribution.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace legik::testing {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& p) {
  Eigen::Matrix3d S;
  S << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return S;
}

inline Eigen::MatrixXd wrenchMap(const std::vector<Eigen::Vector3d>& points) {
  Eigen::MatrixXd A(6, 3 * points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    A.block<3, 3>(0, 3 * i).setIdentity();
    A.block<3, 3>(3, 3 * i) = skew(points[i]);
  }
  return A;
}

}  // namespace legik::testing
