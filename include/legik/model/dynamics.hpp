// Rigid-body dynamics of the floating-base tree (SPEC §10), in legik's coordinates:
//   v = [q̇_r (n) ; ṗ_b (3) ; ω_b (3)]  (base origin velocity and angular velocity, world),
//   a = dv/dt, generalized forces τ dual to v (τᵀv is power), gravity g₀ = (0, 0, −9.81):
//   M(q) a + h(q, v) = τ,   h = C(q, v) v + g(q).
// The base entries of τ are the force on the base and the moment about the base origin p_b
// (world), i.e. what J_pᵀ f gives for a force f at any point p.
//
// Formulation: every body is referenced at its origin (= its joint) with world-aligned axes, the
// classical-acceleration recursion of Luh, Walker & Paul (1980) — not 6-D spatial algebra at the
// world origin. Why: forwardKinematics already gives world joint axes and origins, which is all
// the recursion needs (no per-body frame transforms); lever arms stay link-sized (spatial vectors
// at the world origin carry moments growing with the distance to it, which costs digits when
// inertias of 1e-6 kg·m² sit a metre away); and the same point accelerations are the task drifts
// J̇v. Inertias enter in the body frame (ω rotated in, the product rotated out: two 3×3 products
// instead of forming R I Rᵀ).
//
// Stages, as in kinematics.hpp; each says what it needs first. Nothing here allocates.
#pragma once

#include <Eigen/Core>

#include "legik/model/configuration.hpp"
#include "legik/model/data.hpp"
#include "legik/model/model.hpp"

namespace legik {

using Vector6d = Eigen::Matrix<double, 6, 1>;

// Standard gravity, world (z up).
inline const Eigen::Vector3d kGravity{0.0, 0.0, -9.81};

// τ = M(q) a + h(q, v) by the recursive Newton–Euler algorithm (Featherstone, RBDA §5.3, in the
// form above). q, v, a: n + 6 velocity coordinates; tau: n + 6. Runs forwardKinematics; fills
// data.body_* placements, body_angular/linear_velocity, _acceleration, body_force, body_moment.
void inverseDynamics(const Model& model, Data& data, const Configuration& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a,
                     Eigen::Ref<Eigen::VectorXd> tau);

// h(q, v) = C(q, v) v + g(q): inverseDynamics with a = 0. Same fills.
void nonlinearEffects(const Model& model, Data& data, const Configuration& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> h);

// g(q), the generalized gravity force (n + 6), in closed form from each subtree's mass and COM:
// joint i: z_i · ((Σ_subtree m_k (c_k − o_i)) × (−g₀)) (revolute) or z_i · (−m_subtree g₀)
// (prismatic); base: [−M g₀ ; (p_cog − p_b) × (−M g₀)]. Runs forwardKinematics and
// centerOfGravity.
void gravityForces(const Model& model, Data& data, const Configuration& q, Eigen::Ref<Eigen::VectorXd> g);

// M(q) ((n+6) × (n+6), symmetric positive definite) by the composite-rigid-body algorithm
// (Walker & Orin 1982; RBDA §6.2): the subtree inertias about each joint, and for each joint the
// momentum its unit motion gives its subtree, projected on every joint up to the base. Writes
// every entry of M. Runs forwardKinematics and centerOfGravity; fills data.subtree_inertia.
void massMatrix(const Model& model, Data& data, const Configuration& q, Eigen::Ref<Eigen::MatrixXd> M);

// Stage (after forwardKinematics): the bodies' velocities for v (n + 6), and their drifts, the
// accelerations they would have at a = 0 without gravity. Fills data.body_angular/linear_velocity
// and body_angular/linear_drift. One pass serves every drift below (feet, COG) and the momentum.
void bodyVelocities(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v);

// J̇v of the world point p rigidly attached to `body` (after bodyVelocities): its acceleration at
// a = 0, ä = ä_o + α × r + ω × (ω × r), r = p − o. With pointJacobian: p̈ = J a + J̇v.
Eigen::Vector3d pointDrift(const Data& data, int body, const Eigen::Vector3d& p);

// J̇v of a frame's origin (after bodyVelocities): the rows of framePositionJacobian. The angular
// rows of frameJacobian have J̇v = data.body_angular_drift[frame's body].
Eigen::Vector3d frameDrift(const Model& model, const Data& data, int frame);

// J̇v of the COG (after centerOfGravity and bodyVelocities): Σ m_k (J̇v)_{c_k} / M, the rows of
// cogJacobian.
Eigen::Vector3d cogDrift(const Model& model, const Data& data);

// Centroidal momentum [linear ; angular about the COG] (world; after centerOfGravity and
// bodyVelocities): [Σ m_k ċ_k ; Σ ((c_k − p_cog) × m_k ċ_k + I_k ω_k)] (Orin & Goswami 2008),
// each body's own term taken about its origin and shifted to the COG.
Vector6d centroidalMomentum(const Model& model, const Data& data);

}  // namespace legik
