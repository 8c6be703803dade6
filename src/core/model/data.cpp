#include "legik/model/data.hpp"

namespace legik {

Data::Data(const Model& model)
    : body_rotation(model.bodyCount(), Eigen::Matrix3d::Identity()),
      body_position(model.bodyCount(), Eigen::Vector3d::Zero()),
      joint_axis(model.bodyCount(), Eigen::Vector3d::Zero()),
      frame_rotation(model.frameCount(), Eigen::Matrix3d::Identity()),
      frame_position(model.frameCount(), Eigen::Vector3d::Zero()),
      body_com(model.bodyCount(), Eigen::Vector3d::Zero()),
      subtree_com(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_angular_velocity(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_linear_velocity(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_angular_drift(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_linear_drift(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_angular_acceleration(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_linear_acceleration(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_force(model.bodyCount(), Eigen::Vector3d::Zero()),
      body_moment(model.bodyCount(), Eigen::Vector3d::Zero()),
      subtree_inertia(model.bodyCount(), Eigen::Matrix3d::Zero()) {}

}  // namespace legik
