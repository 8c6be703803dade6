// Builds a validated Model from links, joints and frames, in any order (a URDF's order, or
// code). build() checks the tree (one root, no cycle, no unknown link), merges links attached by
// fixed joints into their parent body (mass, COM, inertia) while keeping them as named frames,
// and rejects non-finite or non-physical numbers. Every error is a ModelError naming the culprit.
#pragma once

#include <string>
#include <vector>

#include "legik/model/model.hpp"

namespace legik {

struct LinkSpec {
  std::string name;
  double mass = 0.0;  // 0: a massless frame, legal
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the COM, link frame
};

enum class JointSpecType { Revolute, Continuous, Prismatic, Fixed };

struct JointSpec {
  std::string name;
  JointSpecType type = JointSpecType::Revolute;
  std::string parent;
  std::string child;
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();  // child frame in parent frame
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // in the child frame; normalized by build()
  double lower_limit = -std::numeric_limits<double>::infinity();
  double upper_limit = std::numeric_limits<double>::infinity();
  double velocity_limit = std::numeric_limits<double>::infinity();
  double effort_limit = std::numeric_limits<double>::infinity();
};

// A named point of interest: a link plus an offset (and orientation) in that link's frame.
struct FrameSpec {
  std::string name;
  std::string link;
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

class ModelBuilder {
 public:
  explicit ModelBuilder(std::string robot_name = "robot") : name_(std::move(robot_name)) {}

  ModelBuilder& addLink(LinkSpec link);
  ModelBuilder& addJoint(JointSpec joint);
  ModelBuilder& addFrame(FrameSpec frame);
  // Where the error messages say the model comes from (e.g. a file name).
  ModelBuilder& setSource(std::string source) {
    source_ = std::move(source);
    return *this;
  }

  // Joints of the result are ordered depth first from the root, siblings in the order their
  // joints were added. Throws ModelError.
  Model build() const;

 private:
  std::string name_;
  std::string source_;
  std::vector<LinkSpec> links_;
  std::vector<JointSpec> joints_;
  std::vector<FrameSpec> frames_;
};

}  // namespace legik
