#include "legik/model/kinematics.hpp"

#include <cmath>

namespace legik {

namespace {

using detail::FramePlacement;
using detail::KinematicBody;
using detail::KinematicFrame;

// R = Rp · Rot(axis_k, θ) for a principal axis k, without forming Rot: column k is kept and
// the other two mix. k is a template parameter so the column indices are constants and the
// whole update is straight-line code. Rp and R must be distinct matrices.
template <int k>
inline void rotateAboutPrincipalAxis(const Eigen::Matrix3d& Rp, Eigen::Matrix3d& R, double c, double s) {
  constexpr int i = (k + 1) % 3, j = (k + 2) % 3;
  // Read both columns before writing: R and Rp live in the same array, so the compiler cannot
  // prove the writes leave Rp alone.
  const Eigen::Vector3d ci = Rp.col(i), cj = Rp.col(j), ck = Rp.col(k);
  R.col(k) = ck;
  R.col(i) = c * ci + s * cj;
  R.col(j) = c * cj - s * ci;
}

inline void rotateAboutPrincipalAxis(int k, const Eigen::Matrix3d& Rp, Eigen::Matrix3d& R, double c, double s) {
  switch (k) {
    case 0: rotateAboutPrincipalAxis<0>(Rp, R, c, s); break;
    case 1: rotateAboutPrincipalAxis<1>(Rp, R, c, s); break;
    default: rotateAboutPrincipalAxis<2>(Rp, R, c, s); break;
  }
}

// Writes −[r]× into the three columns at `col`: the matrix with −[r]× ω = ω × r.
inline void writeNegSkew(Eigen::Ref<Matrix3X>& J, int col, const Eigen::Vector3d& r) {
  J.col(col) << 0.0, -r.z(), r.y();
  J.col(col + 1) << r.z(), 0.0, -r.x();
  J.col(col + 2) << -r.y(), r.x(), 0.0;
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Configuration& q) {
  // Raw pointers into the packed model and the workspace: the loops below index them by the
  // parent, and plain arrays keep that indexing free of bounds logic and reloads.
  const KinematicBody* bodies = model.kinematicBodies();
  Eigen::Matrix3d* rotation = data.body_rotation.data();
  Eigen::Vector3d* position = data.body_position.data();
  Eigen::Vector3d* axis = data.joint_axis.data();
  const double* joints = q.joints.data();

  const int nb = model.bodyCount();
  rotation[0] = q.base_orientation.normalized().toRotationMatrix();
  position[0] = q.base_position;
  for (int b = 1; b < nb; ++b) {
    const KinematicBody& body = bodies[b];
    const Eigen::Matrix3d& Rp = rotation[body.parent];
    const double qj = joints[Model::jointOfBody(b)];
    Eigen::Matrix3d& R = rotation[b];
    Eigen::Vector3d& p = position[b];
    p = position[body.parent] + Rp * body.origin_translation;
    // The joint frame at q = 0: Rp itself in the common identity-origin case (no product).
    Eigen::Matrix3d rotated_origin;
    const Eigen::Matrix3d* R0 = &Rp;
    if (!body.origin_identity) {
      rotated_origin.noalias() = Rp * body.origin_rotation;
      R0 = &rotated_origin;
    }
    const int k = body.axis_kind;
    if (body.revolute) {
      if (k >= 0) {
        // One place computes both, so that GCC fuses them into a single sincos call.
        const double c = std::cos(qj), s = std::sin(qj);
        rotateAboutPrincipalAxis(k, *R0, R, c, s);
        axis[b] = R.col(k);
      } else {
        axis[b] = *R0 * body.axis;
        R.noalias() = *R0 * Eigen::AngleAxisd(qj, body.axis).toRotationMatrix();
      }
    } else {
      R = *R0;
      axis[b] = k >= 0 ? Eigen::Vector3d(R.col(k)) : Eigen::Vector3d(R * body.axis);
      p += axis[b] * qj;
    }
  }

  const KinematicFrame* frames = model.kinematicFrames();
  const int nf = model.frameCount();
  for (int f = 0; f < nf; ++f) {
    const KinematicFrame& fr = frames[f];
    const Eigen::Matrix3d& Rb = rotation[fr.body];
    switch (fr.placement) {
      case FramePlacement::BodyFrame:  // a body's own frame: no product needed
        data.frame_rotation[f] = Rb;
        data.frame_position[f] = position[fr.body];
        break;
      case FramePlacement::Translated:  // Rb · I = Rb: only the offset needs a product
        data.frame_rotation[f] = Rb;
        data.frame_position[f].noalias() = position[fr.body] + Rb * fr.translation;
        break;
      case FramePlacement::General:
        data.frame_rotation[f].noalias() = Rb * fr.rotation;
        data.frame_position[f].noalias() = position[fr.body] + Rb * fr.translation;
        break;
    }
  }
}

void centerOfGravity(const Model& model, Data& data) {
  const KinematicBody* bodies = model.kinematicBodies();
  const Eigen::Matrix3d* rotation = data.body_rotation.data();
  const Eigen::Vector3d* position = data.body_position.data();
  Eigen::Vector3d* body_com = data.body_com.data();
  Eigen::Vector3d* subtree_com = data.subtree_com.data();
  const int nb = model.bodyCount();
  for (int b = 0; b < nb; ++b) {
    const Eigen::Vector3d c = position[b] + rotation[b] * bodies[b].com;
    body_com[b] = c;
    subtree_com[b] = bodies[b].mass * c;
  }
  // Children follow their parents, so one backward sweep accumulates whole subtrees.
  for (int b = nb - 1; b > 0; --b) subtree_com[bodies[b].parent] += subtree_com[b];
  data.cog = subtree_com[0] / model.totalMass();
}

Eigen::Vector3d pointPosition(const Data& data, int body, const Eigen::Vector3d& offset) {
  return data.body_position[body] + data.body_rotation[body] * offset;
}

void pointJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p,
                   Eigen::Ref<Matrix3X> J) {
  // Zero the joint columns first (36 doubles for LittleDog: cheaper than tracking which are
  // off the path), then fill the path's columns; the base block is written outright.
  J.leftCols(model.jointCount()).setZero();
  const KinematicBody* bodies = model.kinematicBodies();
  const Eigen::Vector3d* axis = data.joint_axis.data();
  const Eigen::Vector3d* position = data.body_position.data();
  for (int b = body; b > 0; b = bodies[b].parent) {
    if (bodies[b].revolute)
      J.col(Model::jointOfBody(b)) = axis[b].cross(p - position[b]);
    else
      J.col(Model::jointOfBody(b)) = axis[b];
  }
  J.middleCols<3>(model.baseLinearIndex()).setIdentity();
  writeNegSkew(J, model.baseAngularIndex(), p - position[0]);
}

void framePositionJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix3X> J) {
  pointJacobian(model, data, model.kinematicFrames()[frame].body, data.frame_position[frame], J);
}

void frameJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix6X> J) {
  const int body = model.kinematicFrames()[frame].body;
  framePositionJacobian(model, data, frame, J.topRows<3>());
  J.bottomRows<3>().setZero();
  const KinematicBody* bodies = model.kinematicBodies();
  for (int b = body; b > 0; b = bodies[b].parent)
    if (bodies[b].revolute) J.block<3, 1>(3, Model::jointOfBody(b)) = data.joint_axis[b];
  J.block<3, 3>(3, model.baseAngularIndex()).setIdentity();
}

void baseJacobian(const Model& model, Eigen::Ref<Matrix6X> J) {
  J.setZero();
  J.rightCols<6>().setIdentity();
  (void)model;
}

void cogJacobian(const Model& model, const Data& data, Eigen::Ref<Matrix3X> J) {
  // Column of joint j: Σ over the subtree of m_k (z_j × (c_k − o_j)) / M
  //                  = z_j × (Σ m_k c_k − m_subtree o_j) / M   (revolute), z_j m_subtree / M (prismatic).
  // Every joint column is written, so only the base block needs explicit zeros.
  const double inv_mass = 1.0 / model.totalMass();
  const KinematicBody* bodies = model.kinematicBodies();
  const Eigen::Vector3d* axis = data.joint_axis.data();
  const Eigen::Vector3d* position = data.body_position.data();
  const Eigen::Vector3d* subtree_com = data.subtree_com.data();
  const int nb = model.bodyCount();
  for (int b = 1; b < nb; ++b) {
    const double m = bodies[b].subtree_mass;
    if (bodies[b].revolute)
      J.col(Model::jointOfBody(b)) = inv_mass * axis[b].cross(subtree_com[b] - m * position[b]);
    else
      J.col(Model::jointOfBody(b)) = (m * inv_mass) * axis[b];
  }
  J.middleCols<3>(model.baseLinearIndex()).setIdentity();
  writeNegSkew(J, model.baseAngularIndex(), data.cog - position[0]);
}

}  // namespace legik
