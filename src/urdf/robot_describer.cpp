#include "legik/urdf/robot_describer.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "describe_steps.hpp"
#include "legik/error.hpp"
#include "legik/model/physical_bounds.hpp"
#include "legik/urdf/robot_description.hpp"
#include "legik/urdf/urdf_loader.hpp"

namespace legik::urdf {

namespace {

namespace rules = describe_rules;

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// A description is JSON, whose strings are UTF-8: a name that is not could not be written
// (nlohmann's dump throws a type_error) nor matched by any description. Found by
// fuzz/robot_describer_fuzzer (a joint named "fl_hi\xff\xff\xff\xfftch").
void requireUtf8(const std::string& name, const std::string& what, const std::string& source) {
  if (!legik::detail::isWellFormedUtf8(name))
    throw ModelError(source + ": " + what + " '" + name + "' is not valid UTF-8, which a robot description (JSON) cannot hold: rename it");
}

std::string format(const char* fmt, double x) {
  char s[64];
  std::snprintf(s, sizeof s, fmt, x);
  return s;
}

// What `legik describe` writes must load as `legik walk --robot` loads it: every value inferred
// within the loader's bounds (legik/model/physical_bounds.hpp). A robot whose description would
// not is refused here, naming the URDF, rather than written and refused later naming the JSON.
void requireLoadable(const DescribedRobot& robot, const std::string& urdf_path) {
  if (robot.description.legs.size() < 3) return;  // no description is written
  const std::string beside = urdf_path + ".robot.json";
  std::string json;
  try {
    json = descriptionJson(robot, beside);
  } catch (const ModelError&) {
    return;  // a path the description cannot name: the writer says so, for the path it is given
  }
  try {
    (void)RobotDescription::parse(json, beside);
  } catch (const ModelError& e) {
    std::string why = e.what();
    if (why.rfind(beside + ": ", 0) == 0) why.erase(0, beside.size() + 2);
    throw ModelError(urdf_path + ": the description inferred from it would not load: " + why);
  }
}

}  // namespace

DescribedRobot describeRobot(const std::string& urdf_path) { return describeRobot(readUrdfFile(urdf_path), urdf_path); }

DescribedRobot describeRobot(UrdfFile file, const std::string& urdf_path) {
  const Model model = file.builder.build();
  // Every joint is in the stance, so every joint name is written; the robot's name too.
  requireUtf8(model.name(), "robot name", urdf_path);
  for (int j = 0; j < model.jointCount(); ++j) requireUtf8(model.jointName(j), "joint name", urdf_path);
  detail::FoundLegs found = detail::findLegs(model, file, urdf_path);
  for (const detail::FoundLeg& leg : found.legs) {
    requireUtf8(leg.foot.name, "leg name", urdf_path);
    requireUtf8(leg.foot.foot_link, "link name", urdf_path);
    requireUtf8(leg.foot.foot_frame, "frame name", urdf_path);
  }

  DescribedRobot out;
  out.urdf_warnings = file.warnings;
  out.base_link = found.base_link;
  out.other_chains = found.others;
  out.unplaced_joints = found.unplaced_joints;
  out.mass = model.totalMass();
  for (int j = 0; j < model.jointCount(); ++j) out.joint_order.push_back(model.jointName(j));

  const Eigen::VectorXd stance = detail::solveStance(model, found.legs, out.foot_depth, urdf_path);
  for (const detail::FoundLeg& leg : found.legs) out.leg_length += leg.report.length / found.legs.size();

  RobotDescription& d = out.description;
  d.name = model.name();
  d.urdf_path = urdf_path;
  for (int j = 0; j < model.jointCount(); ++j) d.stance[model.jointName(j)] = stance[j];
  d.servo = detail::servoGains(model, found.legs, stance, out.servo, urdf_path);
  out.torque_fill = detail::torqueFill(model, static_cast<int>(found.legs.size()), out.leg_length, out.torque_filled);
  for (const std::string& joint : out.torque_filled) d.torque_limits[joint] = out.torque_fill;
  d.gait = detail::scaledGait(out.leg_length, found.legs);
  out.gait_scale = out.leg_length / rules::reference_leg_length;

  // The foot radius: the feet's spheres (or soles), else LittleDog's ratio to the leg length.
  std::vector<std::string> kneeless;
  double radius_sum = 0.0, radius_min = std::numeric_limits<double>::infinity(), radius_max = 0.0;
  int with_radius = 0;
  for (const detail::FoundLeg& leg : found.legs) {
    d.legs.push_back(leg.foot);
    out.legs.push_back(leg.report);
    if (!leg.report.name_note.empty())
      out.unknowns.push_back("leg '" + leg.report.name + "': so named because " + leg.report.name_note + " (rename it freely)");
    if (leg.report.foot_guessed)
      out.unknowns.push_back("leg '" + leg.report.name + "': no sphere, <frame> or box marks its foot, so it is " +
                             leg.report.foot_rule + ", at the joint '" + leg.report.joints.back() +
                             "' itself: put the foot's offset in 'foot_offset'");
    if (leg.report.knee_joint.empty()) kneeless.push_back("'" + leg.report.name + "'");
    // A foot as large as no robot's (the URDF loads: its collision shapes are read for this only).
    // Found by fuzz/robot_describer_fuzzer: a sphere of 4e6 m gave a description that did not load.
    if (leg.report.foot_radius > bounds::max_length)
      throw ModelError(urdf_path + ": leg '" + leg.report.name + "': " +
                       bounds::beyond("the radius of its foot (" + leg.report.foot_rule + ")", leg.report.foot_radius,
                                      bounds::max_length, "m"));
    if (leg.report.foot_radius > 0) {
      radius_sum += leg.report.foot_radius;
      radius_min = std::min(radius_min, leg.report.foot_radius);
      radius_max = std::max(radius_max, leg.report.foot_radius);
      ++with_radius;
    }
  }
  if (!kneeless.empty())
    out.unknowns.push_back("legs " + joined(kneeless) +
                           ": no knee (no revolute joint parallel to an earlier one, away from that one's axis and from the foot): none written");
  if (with_radius == 0) {
    d.foot_radius = detail::roundNearest(rules::foot_radius_fraction * out.leg_length, 3);
    out.unknowns.push_back("foot radius: no foot has a sphere or box, so " + format("%.3g m", d.foot_radius) +
                           " (LittleDog's ratio to the leg length, 0.058)");
  } else {
    d.foot_radius = radius_sum / with_radius;
    if (with_radius < static_cast<int>(found.legs.size()) || radius_max - radius_min > 1e-9)
      out.unknowns.push_back("foot radius: one for all feet, the mean " + format("%.4g m", d.foot_radius) +
                             " of the feet that have one (from " + format("%.4g", radius_min) + " to " + format("%.4g m", radius_max) + ")");
  }
  out.standing_height = out.foot_depth + d.foot_radius;
  std::vector<std::string> quoted;
  for (const std::string& joint : out.torque_filled) quoted.push_back("'" + joint + "'");
  if (!quoted.empty())
    out.unknowns.push_back("no effort limit in the URDF for " + joined(quoted) + ": each given " + format("%.3g", out.torque_fill) +
                           " N·m (N for a prismatic joint) in 'torque_limits', the weight share times the leg length");
  quoted.clear();
  for (const std::string& joint : out.servo.prismatic_joints) quoted.push_back("'" + joint + "'");
  if (!quoted.empty() && !d.servo.prismatic)
    out.unknowns.push_back("prismatic joints " + joined(quoted) + ": none moves a foot vertically, so the servo rule gives them no "
                           "stiffness and they read the revolute kp in N/m: check them");
  out.unknowns.push_back("ground friction: not in a URDF, 1.0 written");
  requireLoadable(out, urdf_path);
  return out;
}

std::string descriptionJson(const DescribedRobot& robot, const std::string& description_path) {
  namespace fs = std::filesystem;
  const RobotDescription& d = robot.description;
  std::error_code error;
  const fs::path folder = fs::absolute(fs::path(description_path), error).parent_path();
  fs::path urdf = fs::absolute(fs::path(d.urdf_path), error).lexically_normal();
  const fs::path relative = urdf.lexically_relative(folder.lexically_normal());
  if (!relative.empty()) urdf = relative;
  // The names were checked by describeRobot; the path is only known here.
  if (!legik::detail::isWellFormedUtf8(urdf.generic_string()))
    throw ModelError(d.urdf_path + ": the description would name it '" + urdf.generic_string() +
                     "', which is not valid UTF-8, as a robot description (JSON) must be: rename the file or its folder");

  nlohmann::ordered_json j;
  j["name"] = d.name;
  j["urdf"] = urdf.generic_string();
  j["legs"] = nlohmann::ordered_json::array();
  for (const LegDescription& leg : d.legs) {
    nlohmann::ordered_json l;
    l["name"] = leg.name;
    if (!leg.foot_frame.empty()) {
      l["foot"] = leg.foot_frame;
    } else {
      l["foot_link"] = leg.foot_link;
      l["foot_offset"] = {leg.foot_offset.x(), leg.foot_offset.y(), leg.foot_offset.z()};
    }
    if (!leg.knee_joint.empty()) l["knee"] = leg.knee_joint;
    j["legs"].push_back(l);
  }
  j["foot_radius"] = d.foot_radius;
  nlohmann::ordered_json stance = nlohmann::ordered_json::object();
  for (const std::string& joint : robot.joint_order) stance[joint] = d.stance.at(joint);
  j["stance"] = stance;
  j["servo"] = {{"kp", d.servo.kp}, {"kd", d.servo.kd}, {"armature", d.servo.armature}};
  if (d.servo.prismatic)
    j["servo"]["prismatic"] = {{"kp", d.servo.prismatic->kp}, {"kd", d.servo.prismatic->kd}, {"armature", d.servo.prismatic->armature}};
  if (!d.torque_limits.empty()) {
    nlohmann::ordered_json limits;
    for (const std::string& joint : robot.joint_order)
      if (d.torque_limits.count(joint)) limits[joint] = d.torque_limits.at(joint);
    j["torque_limits"] = limits;
  }
  j["friction"] = d.friction;
  nlohmann::ordered_json order = nlohmann::ordered_json::array();
  for (int leg : d.gait.swing_order) order.push_back(d.legs[leg].name);
  j["gait"] = {{"period", d.gait.period}, {"stride", d.gait.stride}, {"lift", d.gait.lift}, {"margin", d.gait.margin}, {"swing_order", order}};
  return j.dump(2) + "\n";
}

}  // namespace legik::urdf
