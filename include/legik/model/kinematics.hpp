// Floating-base kinematics, one stage per function (SPEC §2, the paper's (2)–(8)).
// Jacobians are 3×(n+6) or 6×(n+6) with columns [q̇_r ; ṗ_b ; ω_b], base velocities in world
// coordinates; a 6-row Jacobian has linear rows first, then angular (x = [ṗ ; ω]).
// Each stage states what it needs computed first. No function here allocates.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

#include "legik/model/configuration.hpp"
#include "legik/model/data.hpp"
#include "legik/model/model.hpp"

namespace legik {

// Stage 1. Placements of all bodies and frames at q. Fills data.body_*, joint_axis, frame_*.
void forwardKinematics(const Model& model, Data& data, const Configuration& q);

// Stage 2 (after forwardKinematics). Fills data.body_com, subtree_com and the COG data.cog (6).
void centerOfGravity(const Model& model, Data& data);

// World position of a point given in a body's frame (after forwardKinematics).
Eigen::Vector3d pointPosition(const Data& data, int body, const Eigen::Vector3d& offset);

// Jacobian (3×(n+6)) of a world point p rigidly attached to `body` (after forwardKinematics):
// joint columns z_j × (p − o_j) (revolute) or z_j (prismatic) on the path base→body, zero
// elsewhere; base columns [I₃, −[p − p_b]×] (4). Writes every entry of J.
void pointJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p,
                   Eigen::Ref<Matrix3X> J);

// Jacobian (3×(n+6)) of a frame's origin (after forwardKinematics): pointJacobian at the
// frame's world position, on the frame's body. The feet's Jacobians.
void framePositionJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix3X> J);

// Jacobian (6×(n+6)) of a frame: rows [linear velocity of its origin ; angular velocity], world.
void frameJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix6X> J);

// Base Jacobian (5): J_B = [0_{6×n} I₆] (rows [ṗ_b ; ω_b]).
void baseJacobian(const Model& model, Eigen::Ref<Matrix6X> J);

// COG Jacobian (7)–(8) (3×(n+6), after centerOfGravity): J_cog = Σ m_k J_{c_k} / M, computed
// per joint from its subtree's mass and COM in O(n) rather than as n Jacobians summed.
void cogJacobian(const Model& model, const Data& data, Eigen::Ref<Matrix3X> J);

}  // namespace legik
