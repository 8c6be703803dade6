#include "legik/kinematics.hpp"

#include <cmath>

namespace legik {

namespace {

// R · Rot(axis_k, θ) for a principal axis k, without forming Rot: two columns mix.
inline void rotateAboutPrincipalAxis(Eigen::Matrix3d& R, int k, double c, double s) {
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const Eigen::Vector3d ci = R.col(i), cj = R.col(j);
  R.col(i) = c * ci + s * cj;
  R.col(j) = c * cj - s * ci;
}

// −[r]×: the matrix with −[r]× ω = ω × r.
inline Eigen::Matrix3d negSkew(const Eigen::Vector3d& r) {
  Eigen::Matrix3d S;
  S << 0.0, r.z(), -r.y(), -r.z(), 0.0, r.x(), r.y(), -r.x(), 0.0;
  return S;
}

}  // namespace

void forwardKinematics(const Model& model, Data& data, const Configuration& q) {
  data.body_rotation[0] = q.base_orientation.normalized().toRotationMatrix();
  data.body_position[0] = q.base_position;
  const int nb = model.bodyCount();
  const auto& bodies = model.bodies();
  for (int b = 1; b < nb; ++b) {
    const Body& body = bodies[b];
    const Eigen::Matrix3d& Rp = data.body_rotation[body.parent];
    const double qj = q.joints[Model::jointOfBody(b)];
    Eigen::Matrix3d& R = data.body_rotation[b];
    Eigen::Vector3d& p = data.body_position[b];
    R = model.originIsIdentity(b) ? Rp : Eigen::Matrix3d(Rp * body.origin_rotation);
    p = data.body_position[body.parent] + Rp * body.origin_translation;
    const int k = model.axisKind(b);
    if (body.joint_type == JointType::Revolute) {
      if (k >= 0) {
        rotateAboutPrincipalAxis(R, k, std::cos(qj), std::sin(qj));
        data.joint_axis[b] = R.col(k);
      } else {
        data.joint_axis[b] = R * body.axis;
        R = R * Eigen::AngleAxisd(qj, body.axis).toRotationMatrix();
      }
    } else {
      data.joint_axis[b] = k >= 0 ? Eigen::Vector3d(R.col(k)) : Eigen::Vector3d(R * body.axis);
      p += data.joint_axis[b] * qj;
    }
  }
  const auto& frames = model.frames();
  for (int f = 0; f < model.frameCount(); ++f) {
    const Frame& fr = frames[f];
    const Eigen::Matrix3d& Rb = data.body_rotation[fr.body];
    if (model.frameIsBodyFrame(f)) {  // a body's own frame: no product needed
      data.frame_rotation[f] = Rb;
      data.frame_position[f] = data.body_position[fr.body];
      continue;
    }
    data.frame_rotation[f].noalias() = Rb * fr.rotation;
    data.frame_position[f].noalias() = data.body_position[fr.body] + Rb * fr.translation;
  }
}

void centerOfGravity(const Model& model, Data& data) {
  const int nb = model.bodyCount();
  const auto& bodies = model.bodies();
  for (int b = 0; b < nb; ++b) {
    data.body_com[b] = data.body_position[b] + data.body_rotation[b] * bodies[b].com;
    data.subtree_com[b] = bodies[b].mass * data.body_com[b];
  }
  for (int b = nb - 1; b > 0; --b) data.subtree_com[bodies[b].parent] += data.subtree_com[b];
  data.cog = data.subtree_com[0] / model.totalMass();
}

Eigen::Vector3d pointPosition(const Data& data, int body, const Eigen::Vector3d& offset) {
  return data.body_position[body] + data.body_rotation[body] * offset;
}

void pointJacobian(const Model& model, const Data& data, int body, const Eigen::Vector3d& p,
                   Eigen::Ref<Matrix3X> J) {
  J.setZero();
  const auto& bodies = model.bodies();
  for (int b = body; b > 0; b = bodies[b].parent) {
    const Eigen::Vector3d& z = data.joint_axis[b];
    if (bodies[b].joint_type == JointType::Revolute)
      J.col(Model::jointOfBody(b)) = z.cross(p - data.body_position[b]);
    else
      J.col(Model::jointOfBody(b)) = z;
  }
  J.middleCols<3>(model.baseLinearIndex()).setIdentity();
  J.middleCols<3>(model.baseAngularIndex()) = negSkew(p - data.body_position[0]);
}

void frameJacobian(const Model& model, const Data& data, int frame, Eigen::Ref<Matrix6X> J) {
  const int body = model.frames()[frame].body;
  pointJacobian(model, data, body, data.frame_position[frame], J.topRows<3>());
  J.bottomRows<3>().setZero();
  const auto& bodies = model.bodies();
  for (int b = body; b > 0; b = bodies[b].parent)
    if (bodies[b].joint_type == JointType::Revolute)
      J.block<3, 1>(3, Model::jointOfBody(b)) = data.joint_axis[b];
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
  const double inv_mass = 1.0 / model.totalMass();
  const auto& bodies = model.bodies();
  for (int b = 1; b < model.bodyCount(); ++b) {
    const Eigen::Vector3d& z = data.joint_axis[b];
    const double m = model.subtreeMass(b);
    if (bodies[b].joint_type == JointType::Revolute)
      J.col(Model::jointOfBody(b)) = inv_mass * z.cross(data.subtree_com[b] - m * data.body_position[b]);
    else
      J.col(Model::jointOfBody(b)) = (m * inv_mass) * z;
  }
  J.middleCols<3>(model.baseLinearIndex()).setIdentity();
  J.middleCols<3>(model.baseAngularIndex()) = negSkew(data.cog - data.body_position[0]);
}

}  // namespace legik
