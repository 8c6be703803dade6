// The robot-specific facts a walk needs, kept beside the model in a small JSON file
// (e.g. robots/littledog/littledog.robot.json) rather than in code: which links carry the feet
// and where, the leg order, the nominal stance, servo gains, armature and gait defaults.
// Torque limits are the URDF joints' effort limits unless the file overrides them
// ("torque_limits": {"joint": N·m, ...}); a walk needs one for every joint.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "legik/locomotion/legs.hpp"
#include "legik/model/model.hpp"

namespace legik {

// How a foot touches the ground (STYLE.md, "From quadruped to legged"; TSID's point contact and
// its 6-D contact given by the points of a sole). In the file: a leg's optional "contact", either
// "point" (the default) or {"kind": "flat", "sole": [[x, y, z], ...]}.
struct FootContact {
  enum class Kind { Point, Flat };
  Kind kind = Kind::Point;
  // Flat: the sole's contact points (at least 3, not all on one line, typically the 4 corners)
  // in the foot link's frame, the frame of foot_offset; the foot frame "<leg>_foot" is the sole
  // frame, at foot_offset with the link's orientation. In simulation each point is the centre
  // of a contact sphere of the description's foot_radius, so the ground is foot_radius below
  // the points. Their order is free; listed counterclockwise seen from above (as the testbots'
  // are), consecutive corners give the sole's upward normal. Empty for a point foot.
  std::vector<Eigen::Vector3d> sole;

  bool isFlat() const { return kind == Kind::Flat; }
};

struct LegDescription {
  std::string name;       // e.g. "fl"
  // The foot: either a link and an offset ("foot_link", "foot_offset"), or ("foot") the name of
  // one of the URDF's <frame> elements (Drake style).
  std::string foot_link;  // the link carrying the foot
  Eigen::Vector3d foot_offset = Eigen::Vector3d::Zero();  // foot centre in that link's frame
  std::string foot_frame;  // a URDF <frame>; when set, foot_link and foot_offset are unused
  std::string knee_joint;  // for the knee-velocity figures; may be empty
  // Point: a sphere of foot_radius centred at the foot frame. Flat needs foot_link/foot_offset.
  FootContact contact;

  // The sole's points in the foot frame "<leg>_foot" (contact.sole − foot_offset, the frame
  // having the link's orientation); empty for a point foot.
  std::vector<Eigen::Vector3d> solePointsInFootFrame() const;
};

// One joint kind's servo: τ = kp (q* − q) + kd (q̇* − q̇), and the armature (the motor's reflected
// inertia) added to the joint's diagonal entry of M in simulation.
struct ServoGains {
  double kp = 0.0;
  double kd = 0.0;
  double armature = 0.0;
};

// Each joint's servo gains in the model's joint order (ServoSettings::perJoint).
struct JointServoGains {
  Eigen::VectorXd kp, kd, armature;  // n each
};

// In the file: "servo": {"kp", "kd", "armature", "prismatic": {"kp", "kd", "armature"}}. The
// top-level numbers are the revolute joints'; the optional "prismatic" block is the prismatic
// joints' in N/m, N·s/m and kg (its armature optional, 0 by default, as the top-level one).
// Without the block a prismatic joint reads the top-level numbers in those units.
struct ServoSettings {
  double kp = 10.0;        // N·m/rad
  double kd = 0.3;         // N·m·s/rad
  double armature = 0.0;   // kg·m², reflected rotor inertia added to each joint in simulation
  std::optional<ServoGains> prismatic;  // N/m, N·s/m, kg

  // The gains of a joint of that kind.
  ServoGains of(JointType type) const;
  // of() for every joint of `model`, in its joint order (computed once, before a walk).
  JointServoGains perJoint(const Model& model) const;
};

struct GaitDefaults {
  double period = 6.0;   // s per gait cycle
  double stride = 0.08;  // m per cycle
  double lift = 0.025;   // m
  double margin = 0.015; // m inside the support triangle
  std::vector<int> swing_order;  // leg indices
};

struct RobotDescription {
  std::string name;
  std::string source;     // the description file
  std::string urdf_path;  // resolved relative to the description file
  std::vector<LegDescription> legs;
  double foot_radius = 0.01;
  std::map<std::string, double> stance;  // joint name → angle
  ServoSettings servo;
  std::map<std::string, double> torque_limits;  // overrides of the URDF efforts
  double friction = 1.0;
  GaitDefaults gait;

  // Throws ModelError "FILE: problem" for a missing file, bad JSON, a missing or mistyped field,
  // a number beyond legik/model/physical_bounds.hpp, a sole of fewer than 3 or collinear points,
  // or legs that give fewer than three contact points in all (three point feet, or flat soles).
  static RobotDescription load(const std::string& path);
  // The same from the file's text; `path` names it in errors and locates a relative "urdf".
  static RobotDescription parse(const std::string& text, const std::string& path);

  // The URDF model with one frame per foot, named "<leg>_foot" (a URDF link of that name at
  // offset zero serves as it is; any other clash is a ModelError). An error of the URDF's (as
  // urdf::readUrdfFile or ModelBuilder::build give it, "URDF: problem") also names this file:
  // "URDF: problem (named by "urdf" in FILE)"; the description's own errors start "FILE: ".
  Model buildModel() const;
  // What the URDF loader overlooked in the URDF (urdf::UrdfFile::warnings), for showing; a URDF
  // that cannot be read is a ModelError as in buildModel().
  std::vector<std::string> urdfWarnings() const;
  // Frame index of each leg's foot, in leg order (the model must come from buildModel()).
  std::vector<int> footFrames(const Model& model) const;
  // Each leg's contact for the controllers, in leg order: a point, or a flat foot's sole points in
  // its foot frame (solePointsInFootFrame). ModelError naming the file if a sole has more than
  // GroundContact::kMaxSolePoints points.
  std::vector<GroundContact> groundContacts() const;
  // The stance joint angles in the model's joint order; throws on an unknown joint name or an
  // angle outside the joint's limits.
  Eigen::VectorXd stanceJoints(const Model& model) const;
  // Torque limit of each joint in the model's joint order (finite, > 0); a joint with neither a
  // URDF effort nor a "torque_limits" entry is a ModelError naming it.
  Eigen::VectorXd torqueLimits(const Model& model) const;
};

}  // namespace legik
