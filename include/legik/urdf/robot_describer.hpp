// `legik describe`: a robot description (robot_description.hpp) inferred from a URDF alone, for a
// user who has a legged robot's URDF and no hand-written description. The rules, each stated
// where it is applied and in docs/describe.md:
//  - base: the root link (with the links fixed to it); a massless root joined to the rest by a
//    movable joint (a "world" link) is refused, since legik's base floats already.
//  - chains: from the base, or from a link where the tree branches, to each leaf; a chain is a
//    leg if its tip (the foot below) lies below the base at the zero pose by at least half the
//    depth of the deepest chain's tip (an arm or a head does not reach that low).
//  - foot, on the leg's last body: a sphere <collision>'s centre (radius from it), else a
//    <frame>, else a box <collision>'s centre (a flat sole: radius half its height), else the
//    origin of the leaf link; the lowest at the zero pose when there are several.
//  - names: the leading (else trailing) words, split at '_', '-' or '.', that all of a leg's
//    link names share ("fl_upper", "fl_lower" -> "fl"); else "leg<i>". Order: front to back
//    (base x), left before right (base y), as URDF's x forward, y left.
//  - knee: the leg's last revolute joint whose axis is parallel (within 20°) to an earlier one's
//    (the hip pitch) and lies at least 10 % of the leg's length from that axis and from the foot.
//  - stance, gains, torque limits and gait: DescribeRules below.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

#include "legik/urdf/robot_description.hpp"
#include "legik/urdf/urdf_loader.hpp"

namespace legik::urdf {

// The numbers of the rules (docs/describe.md says why each).
namespace describe_rules {
// Stance: the feet under the hips, at this fraction of the stretched hip-to-foot length below
// them (the shortest leg's, if the hips differ in height).
inline constexpr double stance_height_fraction = 0.75;
// Stance joint angles stay this far inside their limits: the smaller of 10 % of the range and
// 0.05 rad (revolute) or 5 mm (prismatic).
inline constexpr double limit_margin_fraction = 0.1;
inline constexpr double limit_margin_angle = 0.05;   // rad
inline constexpr double limit_margin_travel = 0.005; // m
// A knee's limits "imply" a bend when one side of its straight angle has at least this many
// times the room of the other; otherwise the knee is put behind the hip-foot line.
inline constexpr double one_sided_room_ratio = 1.5;
// Servo: kp so that a stance leg under its share of the weight, M g / (legs − 1) (one leg in
// swing), sags at most this much (m) at the stance, joint deflections δq = Jᵀf / kp. Applied to
// the revolute and to the prismatic joints separately (each kind its own kp, kd and armature).
inline constexpr double max_static_sag = 1e-3;
// The control period of the servo (the walk's 500 Hz) and the bound on ω·dt, ω = √(kp / I)
// for the stiffest joint mode (I the smallest eigenvalue of the base-fixed joint-space inertia
// plus the armature): a sampled PD with zero-order hold and ζ = 1 is stable for ω·dt < 1
// (docs/describe.md derives it); 0.25 keeps a factor 4 from that limit.
inline constexpr double control_period = 0.002;  // s
inline constexpr double max_omega_dt = 0.25;
inline constexpr double damping_ratio = 1.0;  // of kd on that stiffest mode
// A joint without a URDF effort gets this many times (M g / (legs − 1)) · L: the torque holding
// a stance leg's share of the weight at the full leg length as lever (LittleDog's motors give
// 0.6–1.1 of it).
inline constexpr double torque_fill_factor = 1.0;
// Gait: LittleDog's defaults at LittleDog's leg length (hip-pitch-to-foot, stretched: 0.0751 m
// thigh + 0.1020 m shank to foot), scaled at equal Froude number v²/(gL): lengths ∝ L,
// period ∝ √L.
inline constexpr double reference_leg_length = 0.1771;  // m
inline constexpr double reference_period = 6.0;        // s
inline constexpr double reference_stride = 0.08;       // m
inline constexpr double reference_lift = 0.025;        // m
inline constexpr double reference_margin = 0.015;      // m
// Foot radius without a sphere to read it from: LittleDog's foot-to-leg ratio, 0.0103 / 0.1771.
inline constexpr double foot_radius_fraction = 0.0103 / 0.1771;
}  // namespace describe_rules

struct DescribedLeg {
  std::string name;
  std::string name_note;            // why the name is not the words its links share; "" if it is
  std::vector<std::string> joints;  // from the base to the foot
  std::string foot_rule;            // how the foot was found, e.g. "sphere <collision> on 'fl_lower'"
  bool foot_guessed = false;        // true: no geometry or frame marked it (the leaf link's origin)
  double foot_radius = 0.0;         // m, from the foot's sphere or box; 0: none
  std::string hip_joint;            // the joint the foot is placed under
  std::string knee_joint;           // "" if the leg has none
  double knee_straight = 0.0;       // rad: the knee angle aligning hip, knee and foot
  int knee_bend = 0;                // sign of (knee angle − knee_straight) in the stance; 0: no knee
  std::string knee_rule;            // why it bends that way
  double length = 0.0;              // m, stretched hip-to-foot length (segment lengths summed)
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();          // the hip joint's origin, base frame, zero pose
  Eigen::Vector3d foot_target = Eigen::Vector3d::Zero();  // base frame
  double stance_error = 0.0;        // m, |foot − target| at the written (rounded) stance
  double vertical_compliance = 0.0; // m²: |J_zᵀ|² over the revolute joints, sag = f·this/kp
  double prismatic_compliance = 0.0;  // |J_zᵀ|² over the prismatic joints, sag = f·this/kp_prismatic
};

// A chain that is not a leg (its tip is too high), left at its zero pose.
struct OtherChain {
  std::vector<std::string> joints;
  std::string tip;      // the tip's link
  double depth = 0.0;   // m below the base at the zero pose (negative: above)
};

// The servo rule's figures for one joint kind (the prismatic joints': DescribedServo::prismatic).
struct DescribedGains {
  double sag = 0.0;          // m, the largest leg's static sag from this kind's joints at its kp
  double min_inertia = 0.0;  // smallest eigenvalue of these joints' inertia, no armature (kg for slides)
  double omega_dt = 0.0;     // √(kp / (min_inertia + armature)) · control_period
  double zeta_min = 0.0, zeta_max = 0.0;  // kd / (2 √(kp (M_jj + armature))) over these joints
};

struct DescribedServo {
  double weight_share = 0.0;    // N, M g / (legs − 1)
  double sag = 0.0;             // m, the largest leg's static sag at kp (its revolute joints)
  double min_inertia = 0.0;     // kg·m², smallest eigenvalue of the revolute joints' inertia, no armature
  double omega_dt = 0.0;        // √(kp / (min_inertia + armature)) · control_period
  double zeta_min = 0.0, zeta_max = 0.0;  // kd / (2 √(kp (M_jj + armature))) over the revolute joints
  std::vector<std::string> prismatic_joints;
  // The same rules applied to the prismatic joints (description.servo.prismatic, N/m and kg),
  // when one of them moves a foot vertically; zeros otherwise (they then read kp in N/m).
  DescribedGains prismatic;
  double leg_sag_max = 0.0;     // m, the largest leg's sag from both kinds together
};

struct DescribedRobot {
  RobotDescription description;  // urdf_path as given; source empty
  std::vector<std::string> joint_order;  // the model's, for writing the stance
  std::string base_link;                  // the link on the base carrying the most legs
  std::vector<DescribedLeg> legs;         // in description.legs order
  std::vector<OtherChain> other_chains;
  std::vector<std::string> unplaced_joints;  // joints in no leg (held at 0 in the stance)
  double mass = 0.0;                // kg
  double leg_length = 0.0;          // m, the legs' mean stretched length (the gait's scale)
  double foot_depth = 0.0;          // m, the feet below the base origin at the stance
  double standing_height = 0.0;     // m, the base origin above the ground: foot_depth + foot radius
  DescribedServo servo;
  std::vector<std::string> torque_filled;  // joints without a URDF effort (description.torque_limits)
  double torque_fill = 0.0;               // N·m given to each of them
  double gait_scale = 1.0;                // leg_length / reference_leg_length
  // What could not be inferred (a guess was written instead), one line each, for the user.
  std::vector<std::string> unknowns;
  std::vector<std::string> urdf_warnings;  // what the URDF loader overlooked
};

// Infers a description from the URDF at `urdf_path`. Throws ModelError "FILE: problem" on a URDF
// that does not load (not a tree, ...), has no legs, hangs a foot-like sphere from the base by
// fixed joints only (a leg without joints), a leg whose stance has no solution inside its
// joint limits, or a name it would write (the robot's, a joint's, a leg's, its foot link or
// frame) that is not valid UTF-8, which JSON cannot hold, a leg whose foot is at its hip, or a
// servo rule giving no stiffness (no revolute joint moving a foot vertically).
// Describes robots of any number of legs (a description loads with three or more).
DescribedRobot describeRobot(const std::string& urdf_path);
// The same for a URDF already read (readUrdfFile, readUrdfString): `urdf_path` names it in the
// errors and is the description's "urdf".
DescribedRobot describeRobot(UrdfFile file, const std::string& urdf_path);

// The description as the JSON `RobotDescription::load` reads, pretty-printed, the stance in the
// model's joint order, "urdf" relative to the folder of `description_path` (where it is written).
// Throws ModelError naming the URDF if that relative path is not valid UTF-8.
std::string descriptionJson(const DescribedRobot& robot, const std::string& description_path);

// The report `legik describe` prints: the base, each leg (joints, foot, hip, knee), the chains
// that are not legs, the stance, the servo gains, the torque limits and the gait, with the rule
// behind each, and what could not be inferred. Lines end in '\n'.
std::string describeReport(const DescribedRobot& robot);

// `legik describe --out`: writes descriptionJson(robot, path) to `path` (creating its folder),
// then reads the file back as a walk will (RobotDescription::load, its stance and torque
// limits) and returns that. InvalidArgument if the robot has fewer than three legs (naming
// `urdf_path`), if `path` exists and not `force`, or if it cannot be written.
RobotDescription writeDescription(const DescribedRobot& robot, const std::string& urdf_path, const std::string& path,
                                  bool force);
// The command's default --out: the URDF's name with .robot.json, in the current folder.
std::string defaultDescriptionPath(const std::string& urdf_path);

}  // namespace legik::urdf
