// The mutable workspace of the kinematics and dynamics, sized once for a Model (as MuJoCo's mjData or
// Pinocchio's Data). Every stage function writes here; none allocates. One Data per thread;
// any number of threads may share one Model.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <vector>

#include "legik/model/model.hpp"

namespace legik {

using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;
using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct Data {
  explicit Data(const Model& model);

  // forwardKinematics(): world placement of every body frame (= its joint frame) ...
  std::vector<Eigen::Matrix3d> body_rotation;
  std::vector<Eigen::Vector3d> body_position;
  // ... the world axis of each body's joint (unused for the base) ...
  std::vector<Eigen::Vector3d> joint_axis;
  // ... and of every frame.
  std::vector<Eigen::Matrix3d> frame_rotation;
  std::vector<Eigen::Vector3d> frame_position;

  // centerOfGravity(): world COM of each body, mass-weighted COM sum of each subtree, and the
  // COG p_cog = Σ m_k c_k / M (6).
  std::vector<Eigen::Vector3d> body_com;
  std::vector<Eigen::Vector3d> subtree_com;
  Eigen::Vector3d cog = Eigen::Vector3d::Zero();

  // Dynamics (dynamics.hpp). Every body is referenced at its origin (the joint), world axes.
  // bodyVelocities() and inverseDynamics() / nonlinearEffects(): angular velocity ω_k of each
  // body and linear velocity of its origin.
  std::vector<Eigen::Vector3d> body_angular_velocity;
  std::vector<Eigen::Vector3d> body_linear_velocity;
  // bodyVelocities(): the bodies' accelerations at a = 0 (angular, and of the origin), without
  // gravity: the velocity-product terms J̇v of the bodies.
  std::vector<Eigen::Vector3d> body_angular_drift;
  std::vector<Eigen::Vector3d> body_linear_drift;
  // inverseDynamics() / nonlinearEffects(): the bodies' accelerations (the origin's minus g₀,
  // gravity entering as an upward acceleration of the base) and, after the backward pass, the
  // force and moment (about the body origin) that the joint transmits to the body's subtree.
  std::vector<Eigen::Vector3d> body_angular_acceleration;
  std::vector<Eigen::Vector3d> body_linear_acceleration;
  std::vector<Eigen::Vector3d> body_force;
  std::vector<Eigen::Vector3d> body_moment;
  // massMatrix(): rotational inertia of each body's subtree about the body origin, world axes.
  std::vector<Eigen::Matrix3d> subtree_inertia;
};

}  // namespace legik
