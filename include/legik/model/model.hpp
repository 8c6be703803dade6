// The immutable robot model: a tree of rigid bodies joined by 1-DOF joints on a floating base,
// plus named frames fixed to bodies. Build one with ModelBuilder (model_builder.hpp) or load it
// from URDF (legik/urdf/urdf_loader.hpp); the mutable values live in Data (data.hpp).
//
// Indexing (flat arrays, as MuJoCo's mjModel):
//  - body 0 is the floating base; bodies are in topological order (parent < child);
//  - body b > 0 carries exactly one movable joint, whose joint index is b - 1;
//  - generalized velocity v = [q̇_r (n) ; ṗ_b (3) ; ω_b (3)], SPEC §1: joints first, then the
//    base origin's linear and angular velocity, both in world coordinates.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace legik {

enum class JointType { Revolute, Prismatic };

// A rigid body (one URDF link, with the links attached to it by fixed joints merged in).
struct Body {
  std::string name;
  int parent = -1;  // -1 for the base

  // The joint between parent and this body (unused for the base). The joint frame is the body
  // frame; at q = 0 it sits at (origin_rotation, origin_translation) in the parent body frame.
  std::string joint_name;
  JointType joint_type = JointType::Revolute;
  Eigen::Matrix3d origin_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d origin_translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the body frame
  double lower_limit = -std::numeric_limits<double>::infinity();
  double upper_limit = std::numeric_limits<double>::infinity();
  double velocity_limit = std::numeric_limits<double>::infinity();
  double effort_limit = std::numeric_limits<double>::infinity();

  // Inertial parameters in the body frame; inertia about the COM.
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

// A frame fixed to a body: a merged fixed-joint link, or any named point of interest.
struct Frame {
  std::string name;
  int body = 0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // in the body frame
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

namespace detail {

// Internal (not API): the few numbers per body that the kinematics' and dynamics' hot loops read, packed
// without Body's strings and limits so that a whole model fits in a handful of cache lines
// and the loops need no lookups into side tables. Copies of Body's fields plus the derived
// fast-path facts; written once by ModelBuilder.
struct KinematicBody {
  Eigen::Matrix3d origin_rotation;
  Eigen::Vector3d origin_translation;
  Eigen::Vector3d axis;
  Eigen::Vector3d com;
  // Rotational inertia about the body origin (not the COM), body frame: I_com + m(|c|² I − c cᵀ).
  // The dynamics (dynamics.cpp) reference every body at its origin, where the joint sits.
  Eigen::Matrix3d inertia_origin;
  double mass;
  double subtree_mass;
  int parent;              // -1 for the base
  std::int8_t axis_kind;   // 0/1/2 when the axis is the body's x/y/z axis, else -1
  bool revolute;           // else prismatic
  bool origin_identity;    // origin_rotation is the identity
};

// How a frame sits on its body, so that forwardKinematics does only the work needed.
enum class FramePlacement : std::uint8_t {
  BodyFrame,    // identity placement: copy the body's placement
  Translated,   // identity rotation: copy the rotation, offset the position
  General,      // rotation and translation
};

struct KinematicFrame {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d translation;
  int body;
  FramePlacement placement;
};

}  // namespace detail

class Model {
 public:
  // Number of actuated joints n, of velocity coordinates n + 6, of bodies n + 1.
  int jointCount() const { return static_cast<int>(bodies_.size()) - 1; }
  int velocityCount() const { return jointCount() + 6; }
  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  int frameCount() const { return static_cast<int>(frames_.size()); }
  // Column of ṗ_b and of ω_b in a Jacobian.
  int baseLinearIndex() const { return jointCount(); }
  int baseAngularIndex() const { return jointCount() + 3; }

  const std::string& name() const { return name_; }
  const Body& body(int b) const { return bodies_.at(b); }
  const std::vector<Body>& bodies() const { return bodies_; }
  const Frame& frame(int f) const { return frames_.at(f); }
  const std::vector<Frame>& frames() const { return frames_; }
  double totalMass() const { return total_mass_; }
  // Mass of the subtree rooted at body b (b and all its descendants).
  double subtreeMass(int b) const { return subtree_mass_[b]; }

  // Lookups by name; throw ModelError naming the unknown name.
  int bodyIndex(std::string_view name) const;
  int jointIndex(std::string_view joint_name) const;
  int frameIndex(std::string_view name) const;
  // Every link name resolves to a frame (a body's own frame or a merged link's frame).
  bool hasFrame(std::string_view name) const;

  // The joint index of body b, or -1 for the base.
  static int jointOfBody(int b) { return b - 1; }
  static int bodyOfJoint(int j) { return j + 1; }
  const std::string& jointName(int j) const { return bodies_.at(bodyOfJoint(j)).joint_name; }

  // Derived at build time for the kinematics' fast paths: the joint axis as 0/1/2 when it is
  // the body's x/y/z axis (else -1), and whether the joint origin has no rotation.
  int axisKind(int b) const { return kinematic_bodies_[b].axis_kind; }
  bool originIsIdentity(int b) const { return kinematic_bodies_[b].origin_identity; }
  // Whether frame f coincides with its body's frame (identity placement).
  bool frameIsBodyFrame(int f) const {
    return kinematic_frames_[f].placement == detail::FramePlacement::BodyFrame;
  }

  // Internal, for the kinematics (kinematics.cpp): the packed per-body / per-frame arrays,
  // bodyCount() and frameCount() long.
  const detail::KinematicBody* kinematicBodies() const { return kinematic_bodies_.data(); }
  const detail::KinematicFrame* kinematicFrames() const { return kinematic_frames_.data(); }

 private:
  friend class ModelBuilder;
  std::string name_;
  std::vector<Body> bodies_;
  std::vector<Frame> frames_;
  std::vector<double> subtree_mass_;
  std::vector<detail::KinematicBody> kinematic_bodies_;
  std::vector<detail::KinematicFrame> kinematic_frames_;
  double total_mass_ = 0.0;
};

}  // namespace legik
