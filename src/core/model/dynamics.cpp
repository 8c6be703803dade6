#include "legik/model/dynamics.hpp"

#include "legik/model/kinematics.hpp"

namespace legik {

namespace {

using detail::KinematicBody;

// Velocity and classical acceleration of body b from its parent's (Luh–Walker–Paul forward
// recursion), all world-aligned, linear terms at the body origins o. With r = o_b − o_p and the
// joint's world axis z (fixed in both bodies, so ż = ω_p × z):
//   revolute:  ω_b = ω_p + z q̇          v_b = v_p + ω_p × r
//              α_b = α_p + z q̈ + ω_p × z q̇
//              a_b = a_p + α_p × r + ω_p × (ω_p × r)           (o_b is fixed on the parent)
//   prismatic: ω_b = ω_p,  α_b = α_p,    v_b = v_p + ω_p × r + z q̇    (ṙ = ω_p × r + z q̇)
//              a_b = a_p + α_p × r + ω_p × (ω_p × r) + 2 ω_p × z q̇ + z q̈   (Coriolis term)
// kAcceleration = false drops q̈ (the drifts, h).
template <bool kAcceleration>
inline void propagate(const KinematicBody& body, const Eigen::Vector3d& z, const Eigen::Vector3d& r, double qd,
                      double qdd, const Eigen::Vector3d& w_p, const Eigen::Vector3d& v_p, const Eigen::Vector3d& al_p,
                      const Eigen::Vector3d& a_p, Eigen::Vector3d& w, Eigen::Vector3d& v, Eigen::Vector3d& al,
                      Eigen::Vector3d& a) {
  const Eigen::Vector3d wr = w_p.cross(r);
  v = v_p + wr;
  a = a_p + al_p.cross(r) + w_p.cross(wr);
  if (body.revolute) {
    w = w_p + qd * z;
    al = al_p + qd * w_p.cross(z);
    if constexpr (kAcceleration) al += qdd * z;
  } else {
    w = w_p;
    al = al_p;
    v += qd * z;
    a += (2.0 * qd) * w_p.cross(z);
    if constexpr (kAcceleration) a += qdd * z;
  }
}

// Newton–Euler for one body about its origin o (a body-fixed point accelerating at a_o), with
// d = c − o, J_o the inertia about o (body frame, rotated in and out by R):
//   f = m (a_o + α × d + ω × (ω × d)),   n_o = R (J_o α_l + ω_l × J_o ω_l) + m d × a_o.
inline void bodyWrench(const KinematicBody& body, const Eigen::Matrix3d& R, const Eigen::Vector3d& w,
                       const Eigen::Vector3d& al, const Eigen::Vector3d& a, Eigen::Vector3d& f, Eigen::Vector3d& n) {
  const Eigen::Vector3d wl = R.transpose() * w, all = R.transpose() * al;
  const Eigen::Vector3d Jw = body.inertia_origin * wl;
  const Eigen::Vector3d md = body.mass * (R * body.com);
  f = body.mass * a + al.cross(md) + w.cross(w.cross(md));
  n = R * (body.inertia_origin * all + wl.cross(Jw)) + md.cross(a);
}

// RNEA: forward pass for velocities, accelerations and each body's own wrench; backward pass
// accumulating subtrees and projecting on the joint axes. v and a point at n + 6 coordinates;
// kAcceleration = false treats a as 0.
template <bool kAcceleration>
void newtonEuler(const Model& model, Data& data, const double* v, const double* a, Eigen::Ref<Eigen::VectorXd> tau) {
  const KinematicBody* bodies = model.kinematicBodies();
  const Eigen::Matrix3d* rotation = data.body_rotation.data();
  const Eigen::Vector3d* position = data.body_position.data();
  const Eigen::Vector3d* axis = data.joint_axis.data();
  Eigen::Vector3d* w = data.body_angular_velocity.data();
  Eigen::Vector3d* lv = data.body_linear_velocity.data();
  Eigen::Vector3d* al = data.body_angular_acceleration.data();
  Eigen::Vector3d* la = data.body_linear_acceleration.data();
  Eigen::Vector3d* f = data.body_force.data();
  Eigen::Vector3d* n = data.body_moment.data();
  const int nj = model.jointCount(), nb = model.bodyCount();

  // Base: gravity as an upward acceleration −g₀ of the base, which every point inherits
  // (Luh, Walker & Paul's trick): each body's m a then already includes its weight.
  lv[0] = Eigen::Vector3d(v + nj);
  w[0] = Eigen::Vector3d(v + nj + 3);
  if constexpr (kAcceleration) {
    la[0] = Eigen::Vector3d(a + nj) - kGravity;
    al[0] = Eigen::Vector3d(a + nj + 3);
  } else {
    la[0] = -kGravity;
    al[0].setZero();
  }
  bodyWrench(bodies[0], rotation[0], w[0], al[0], la[0], f[0], n[0]);
  for (int b = 1; b < nb; ++b) {
    const KinematicBody& body = bodies[b];
    const int p = body.parent, j = Model::jointOfBody(b);
    propagate<kAcceleration>(body, axis[b], position[b] - position[p], v[j], kAcceleration ? a[j] : 0.0, w[p], lv[p],
                             al[p], la[p], w[b], lv[b], al[b], la[b]);
    bodyWrench(body, rotation[b], w[b], al[b], la[b], f[b], n[b]);
  }
  // Backward: a joint carries its whole subtree's wrench; moments shift as n_p = n_b + r × f_b.
  for (int b = nb - 1; b > 0; --b) {
    const KinematicBody& body = bodies[b];
    const int p = body.parent;
    tau[Model::jointOfBody(b)] = axis[b].dot(body.revolute ? n[b] : f[b]);
    f[p] += f[b];
    n[p] += n[b] + (position[b] - position[p]).cross(f[b]);
  }
  tau.segment<3>(nj) = f[0];
  tau.segment<3>(nj + 3) = n[0];
}

// J_B = J_A + (2 h·r + m|r|²) I − r hᵀ − h rᵀ − m r rᵀ: a rotational inertia about A moved to
// B = A − r (parallel axes), for mass m with first moment h = m (c − A) about A.
inline void addShiftedInertia(const Eigen::Matrix3d& J_A, double m, const Eigen::Vector3d& h, const Eigen::Vector3d& r,
                              Eigen::Matrix3d& J_B) {
  const Eigen::Vector3d mr = m * r;
  J_B.noalias() += J_A - r * (h + mr).transpose() - h * r.transpose();
  J_B.diagonal().array() += 2.0 * h.dot(r) + mr.dot(r);
}

}  // namespace

void inverseDynamics(const Model& model, Data& data, const Configuration& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v, const Eigen::Ref<const Eigen::VectorXd>& a,
                     Eigen::Ref<Eigen::VectorXd> tau) {
  forwardKinematics(model, data, q);
  newtonEuler<true>(model, data, v.data(), a.data(), tau);
}

void nonlinearEffects(const Model& model, Data& data, const Configuration& q,
                      const Eigen::Ref<const Eigen::VectorXd>& v, Eigen::Ref<Eigen::VectorXd> h) {
  forwardKinematics(model, data, q);
  newtonEuler<false>(model, data, v.data(), nullptr, h);
}

void gravityForces(const Model& model, Data& data, const Configuration& q, Eigen::Ref<Eigen::VectorXd> g) {
  forwardKinematics(model, data, q);
  centerOfGravity(model, data);
  const KinematicBody* bodies = model.kinematicBodies();
  const Eigen::Vector3d* position = data.body_position.data();
  const Eigen::Vector3d* axis = data.joint_axis.data();
  const Eigen::Vector3d* subtree_com = data.subtree_com.data();  // Σ m_k c_k
  const Eigen::Vector3d up = -kGravity;
  for (int b = 1; b < model.bodyCount(); ++b) {
    const double m = bodies[b].subtree_mass;
    g[Model::jointOfBody(b)] = bodies[b].revolute ? axis[b].dot((subtree_com[b] - m * position[b]).cross(up))
                                                  : m * axis[b].dot(up);
  }
  const double M = model.totalMass();
  g.segment<3>(model.baseLinearIndex()) = M * up;
  g.segment<3>(model.baseAngularIndex()) = (subtree_com[0] - M * position[0]).cross(up);
}

void massMatrix(const Model& model, Data& data, const Configuration& q, Eigen::Ref<Eigen::MatrixXd> M) {
  forwardKinematics(model, data, q);
  centerOfGravity(model, data);
  const KinematicBody* bodies = model.kinematicBodies();
  const Eigen::Matrix3d* rotation = data.body_rotation.data();
  const Eigen::Vector3d* position = data.body_position.data();
  const Eigen::Vector3d* axis = data.joint_axis.data();
  const Eigen::Vector3d* subtree_com = data.subtree_com.data();  // Σ m_k c_k over the subtree
  Eigen::Matrix3d* J = data.subtree_inertia.data();
  const int nb = model.bodyCount();
  const int lin = model.baseLinearIndex(), ang = model.baseAngularIndex();

  // Composite inertias about each body origin: own R J_o Rᵀ plus the children's, shifted.
  for (int b = 0; b < nb; ++b) J[b].noalias() = rotation[b] * bodies[b].inertia_origin * rotation[b].transpose();
  for (int b = nb - 1; b > 0; --b) {
    const int p = bodies[b].parent;
    const double m = bodies[b].subtree_mass;
    addShiftedInertia(J[b], m, subtree_com[b] - m * position[b], position[b] - position[p], J[p]);
  }

  M.setZero();
  // Column of joint i: the unit motion of joint i moves its subtree as one rigid body, with
  // linear momentum F and angular momentum N about o_i (h = first moment about o_i):
  //   revolute F = z × h, N = J_i z;   prismatic F = m z, N = h × z.
  // Row k on the path to the base is z_k · N (moment shifted to o_k) or z_k · F (RBDA eq. 6.19).
  for (int i = nb - 1; i > 0; --i) {
    const KinematicBody& body = bodies[i];
    const int col = Model::jointOfBody(i);
    const double m = body.subtree_mass;
    const Eigen::Vector3d& z = axis[i];
    const Eigen::Vector3d h = subtree_com[i] - m * position[i];
    Eigen::Vector3d F, N;
    if (body.revolute) {
      F = z.cross(h);
      N.noalias() = J[i] * z;
      M(col, col) = z.dot(N);
    } else {
      F = m * z;
      N = h.cross(z);
      M(col, col) = m;
    }
    int below = i;
    for (int k = body.parent; k > 0; k = bodies[k].parent) {
      N += (position[below] - position[k]).cross(F);
      const int row = Model::jointOfBody(k);
      M(row, col) = M(col, row) = axis[k].dot(bodies[k].revolute ? N : F);
      below = k;
    }
    N += (position[below] - position[0]).cross(F);
    M.block<3, 1>(lin, col) = F;
    M.block<3, 1>(ang, col) = N;
    M.block<1, 3>(col, lin) = F.transpose();
    M.block<1, 3>(col, ang) = N.transpose();
  }
  // Base block: [M I, −[h₀]× ; [h₀]×, J₀], h₀ = M (p_cog − p_b).
  const double mass = model.totalMass();
  const Eigen::Vector3d h0 = subtree_com[0] - mass * position[0];
  M.block<3, 3>(lin, lin) = mass * Eigen::Matrix3d::Identity();
  Eigen::Matrix3d skew;
  skew << 0.0, -h0.z(), h0.y(), h0.z(), 0.0, -h0.x(), -h0.y(), h0.x(), 0.0;
  M.block<3, 3>(ang, lin) = skew;
  M.block<3, 3>(lin, ang) = -skew;
  M.block<3, 3>(ang, ang) = J[0];
}

void bodyVelocities(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& v) {
  const KinematicBody* bodies = model.kinematicBodies();
  const Eigen::Vector3d* position = data.body_position.data();
  const Eigen::Vector3d* axis = data.joint_axis.data();
  Eigen::Vector3d* w = data.body_angular_velocity.data();
  Eigen::Vector3d* lv = data.body_linear_velocity.data();
  Eigen::Vector3d* al = data.body_angular_drift.data();
  Eigen::Vector3d* la = data.body_linear_drift.data();
  const int nj = model.jointCount(), nb = model.bodyCount();
  lv[0] = v.segment<3>(nj);
  w[0] = v.segment<3>(nj + 3);
  al[0].setZero();  // the base's own drift: a = 0 means p̈_b = ω̇_b = 0
  la[0].setZero();
  for (int b = 1; b < nb; ++b) {
    const int p = bodies[b].parent;
    propagate<false>(bodies[b], axis[b], position[b] - position[p], v[Model::jointOfBody(b)], 0.0, w[p], lv[p], al[p],
                     la[p], w[b], lv[b], al[b], la[b]);
  }
}

Eigen::Vector3d pointDrift(const Data& data, int body, const Eigen::Vector3d& p) {
  const Eigen::Vector3d r = p - data.body_position[body];
  const Eigen::Vector3d& w = data.body_angular_velocity[body];
  return data.body_linear_drift[body] + data.body_angular_drift[body].cross(r) + w.cross(w.cross(r));
}

Eigen::Vector3d frameDrift(const Model& model, const Data& data, int frame) {
  return pointDrift(data, model.kinematicFrames()[frame].body, data.frame_position[frame]);
}

Eigen::Vector3d cogDrift(const Model& model, const Data& data) {
  const KinematicBody* bodies = model.kinematicBodies();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.bodyCount(); ++b) sum += bodies[b].mass * pointDrift(data, b, data.body_com[b]);
  return sum / model.totalMass();
}

Vector6d centroidalMomentum(const Model& model, const Data& data) {
  // Body k about its origin o: L_k = m (v_o + ω × d), H_o = R J_o Rᵀ ω + d × m v_o (d = c − o);
  // about the COG: H = H_o + (o − p_cog) × L_k.
  const KinematicBody* bodies = model.kinematicBodies();
  Eigen::Vector3d linear = Eigen::Vector3d::Zero(), angular = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.bodyCount(); ++b) {
    const KinematicBody& body = bodies[b];
    const Eigen::Matrix3d& R = data.body_rotation[b];
    const Eigen::Vector3d& w = data.body_angular_velocity[b];
    const Eigen::Vector3d& vo = data.body_linear_velocity[b];
    const Eigen::Vector3d md = body.mass * (R * body.com);
    const Eigen::Vector3d L = body.mass * vo + w.cross(md);
    linear += L;
    angular += R * (body.inertia_origin * (R.transpose() * w)) + md.cross(vo) +
               (data.body_position[b] - data.cog).cross(L);
  }
  Vector6d out;
  out << linear, angular;
  return out;
}

}  // namespace legik
