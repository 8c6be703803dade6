// A floating-base configuration and its integration by a generalized velocity.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "legik/model/model.hpp"

namespace legik {

struct Configuration {
  Eigen::VectorXd joints;                                       // q_r, size n
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();      // p_b, world
  Eigen::Quaterniond base_orientation = Eigen::Quaterniond::Identity();  // R_b, unit

  // Joints at zero (clamped into their limits), base at the origin, unrotated.
  static Configuration neutral(const Model& model);
};

// q ← q ⊕ v·dt for v = [q̇_r; ṗ_b; ω_b] (world-frame base velocities): joints and position
// Euler-integrated, orientation by the exponential map R ← exp([ω dt]×) R. Does not allocate.
void integrate(const Model& model, Configuration& q, const Eigen::Ref<const Eigen::VectorXd>& v,
               double dt);

// The rotation vector θ·u of R (the SO(3) logarithm), for orientation errors: ω_d ∝ log(R_d R_bᵀ).
Eigen::Vector3d rotationLog(const Eigen::Matrix3d& R);

}  // namespace legik
