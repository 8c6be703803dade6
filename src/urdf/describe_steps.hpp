// The stages of describeRobot (robot_describer.hpp), internal to legik::urdf: finding the legs
// (describe_legs.cpp), their stance (describe_stance.cpp), and the servo, torque and gait rules
// (describe_servo.cpp). All geometry is at the zero pose (the joints at 0, clamped into their
// limits) with the base at the origin, unrotated: world = base frame.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <string>
#include <vector>

#include "legik/model/model.hpp"
#include "legik/urdf/robot_describer.hpp"
#include "legik/urdf/urdf_loader.hpp"

namespace legik::urdf::detail {

// One leg as found: the report's DescribedLeg plus what the later stages compute with.
struct FoundLeg {
  DescribedLeg report;
  LegDescription foot;             // name, foot_link + foot_offset or foot_frame, knee_joint
  std::vector<int> joints;         // model joint indices, base to foot
  int foot_body = 0;               // the body carrying the foot
  Eigen::Vector3d foot_point = Eigen::Vector3d::Zero();  // the foot in that body's frame
  Eigen::Vector3d foot_zero = Eigen::Vector3d::Zero();   // the foot at the zero pose
  Eigen::Vector3d first_joint = Eigen::Vector3d::Zero(); // origin of the leg's first joint, zero pose
  int hip = -1;                    // model joint index of the hip (report.hip_joint)
  int knee = -1;                   // ... of the knee, -1 if none
};

struct FoundLegs {
  std::vector<FoundLeg> legs;      // ordered front to back, left before right, and named
  std::vector<OtherChain> others;
  std::string base_link;
  std::vector<std::string> unplaced_joints;
};

// The legs of `model` (built from `file`); `source` names the URDF in errors. Throws ModelError
// (no legs, a leg without joints, a leg whose foot is at its hip, ...).
FoundLegs findLegs(const Model& model, const UrdfFile& file, const std::string& source);

// The stance joint angles (model order, rounded to 1e-4 rad) putting every foot under its hip
// at describe_rules::stance_height_fraction of its leg below it; fills each leg's knee_bend,
// knee_rule, foot_target and stance_error, and `foot_depth`. Throws ModelError naming a leg
// whose stance has no solution inside its joint limits.
Eigen::VectorXd solveStance(const Model& model, std::vector<FoundLeg>& legs, double& foot_depth, const std::string& source);

// Servo gains and armature for `stance` (describe_rules), and each leg's vertical compliance.
// Throws ModelError naming `source` when the rule gives no stiffness (no revolute joint moves a
// foot vertically).
ServoSettings servoGains(const Model& model, std::vector<FoundLeg>& legs, const Eigen::VectorXd& stance, DescribedServo& report,
                         const std::string& source);

// The joints without a URDF effort and the limit the rule gives them (N·m or N).
double torqueFill(const Model& model, int leg_count, double leg_length, std::vector<std::string>& joints);

// LittleDog's gait defaults scaled to `leg_length` at equal Froude number, and the swing order
// (each side hind to front, the right side first) of `legs`.
GaitDefaults scaledGait(double leg_length, const std::vector<FoundLeg>& legs);

// Rounded to `digits` significant digits, upward (so a bound the value meets stays met) or to
// nearest.
double roundUp(double x, int digits);
double roundNearest(double x, int digits);

}  // namespace legik::urdf::detail
