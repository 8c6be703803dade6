// libFuzzer target: URDF text → `legik describe`'s analysis (urdf::describeRobot) → the
// description it writes (urdf::descriptionJson) → loaded back as `legik walk --robot` loads it.
// Bad input must give a one-line ModelError naming the URDF (message_contract.hpp). A URDF that
// is described must give finite numbers in the report; if it has the three legs a description
// needs (the CLI writes none otherwise), the JSON must parse back (RobotDescription::parse) to
// the description reported, value for value, and build: the model with its foot frames, the
// stance within the limits and the torque limits, with finite kinematics at the stance and
// within the limits. Anything else aborts. The URDF is written to a scratch folder (the
// description names it by a path relative to itself, and buildModel reads it) only when it
// is described.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "finite_kinematics.hpp"
#include "legik/error.hpp"
#include "legik/urdf/robot_describer.hpp"
#include "legik/urdf/urdf_loader.hpp"
#include "message_contract.hpp"

namespace {

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: describe: %s\n", legik::printableLine(what).c_str());
  std::abort();
}

// A folder of this process's own (libFuzzer's -fork jobs run side by side), removed at exit.
const std::filesystem::path& scratchFolder() {
  static const std::filesystem::path folder = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/legik-describe-fuzz.XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) broken("cannot make a scratch folder from " + pattern);
    std::atexit([] { std::filesystem::remove_all(scratchFolder()); });
    return std::filesystem::path(pattern);
  }();
  return folder;
}

void requireFinite(double x, const std::string& what) {
  if (!std::isfinite(x)) broken(what + " is not finite");
}

void requireFiniteReport(const legik::urdf::DescribedRobot& r) {
  requireFinite(r.mass, "the mass");
  requireFinite(r.leg_length, "the leg length");
  requireFinite(r.foot_depth, "the foot depth");
  requireFinite(r.standing_height, "the standing height");
  requireFinite(r.gait_scale, "the gait scale");
  requireFinite(r.torque_fill, "the torque fill");
  const legik::urdf::DescribedServo& s = r.servo;
  for (double x : {s.weight_share, s.sag, s.min_inertia, s.omega_dt, s.zeta_min, s.zeta_max, s.leg_sag_max}) requireFinite(x, "a servo figure");
  const legik::urdf::DescribedGains& p = s.prismatic;
  for (double x : {p.sag, p.min_inertia, p.omega_dt, p.zeta_min, p.zeta_max}) requireFinite(x, "a prismatic servo figure");
  for (const legik::urdf::DescribedLeg& leg : r.legs) {
    for (double x : {leg.foot_radius, leg.knee_straight, leg.length, leg.stance_error, leg.vertical_compliance})
      requireFinite(x, "leg '" + leg.name + "': a figure");
    if (!leg.hip.allFinite() || !leg.foot_target.allFinite()) broken("leg '" + leg.name + "': hip or foot target not finite");
  }
}

// The description read back holds what describeRobot reported (the JSON prints doubles to
// round trip exactly; the stance in the model's joint order).
void requireSameDescription(const legik::RobotDescription& a, const legik::RobotDescription& b) {
  if (a.name != b.name || a.legs.size() != b.legs.size() || a.foot_radius != b.foot_radius || a.stance != b.stance ||
      a.torque_limits != b.torque_limits || a.friction != b.friction)
    broken("the description read back differs from the one described (name, legs, foot radius, stance, torques or friction)");
  for (std::size_t i = 0; i < a.legs.size(); ++i) {
    const legik::LegDescription &x = a.legs[i], &y = b.legs[i];
    if (x.name != y.name || x.foot_link != y.foot_link || x.foot_offset != y.foot_offset || x.foot_frame != y.foot_frame ||
        x.knee_joint != y.knee_joint || x.contact.isFlat() != y.contact.isFlat())
      broken("leg " + std::to_string(i) + " read back differs from the one described");
  }
  if (a.servo.kp != b.servo.kp || a.servo.kd != b.servo.kd || a.servo.armature != b.servo.armature)
    broken("the servo read back differs from the one described");
  if (a.servo.prismatic.has_value() != b.servo.prismatic.has_value() ||
      (a.servo.prismatic && (a.servo.prismatic->kp != b.servo.prismatic->kp || a.servo.prismatic->kd != b.servo.prismatic->kd ||
                             a.servo.prismatic->armature != b.servo.prismatic->armature)))
    broken("the prismatic servo read back differs from the one described");
  if (a.gait.period != b.gait.period || a.gait.stride != b.gait.stride || a.gait.lift != b.gait.lift ||
      a.gait.margin != b.gait.margin || a.gait.swing_order != b.gait.swing_order)
    broken("the gait read back differs from the one described");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const std::filesystem::path urdf_path = scratchFolder() / "fuzz.urdf";
  const std::string source = urdf_path.string();
  legik::urdf::DescribedRobot robot;
  try {
    robot = legik::urdf::describeRobot(legik::urdf::readUrdfString(xml, source), source);
  } catch (const legik::ModelError& e) {
    legik::fuzz::requireOneLineMessage(e.what(), source);
    return 0;
  }
  requireFiniteReport(robot);
  for (const std::string& warning : robot.urdf_warnings) legik::fuzz::requireOneLineMessage(warning, source);
  if (robot.legs.size() < 3) return 0;

  const std::string description_path = (scratchFolder() / "fuzz.robot.json").string();
  const std::string json = legik::urdf::descriptionJson(robot, description_path);
  legik::RobotDescription written;
  try {
    written = legik::RobotDescription::parse(json, description_path);
  } catch (const legik::ModelError& e) {
    broken(std::string("the description written does not load: ") + e.what());
  }
  if (std::filesystem::path(written.urdf_path).lexically_normal() != urdf_path.lexically_normal())
    broken("the description read back names " + written.urdf_path + ", not " + source);
  requireSameDescription(robot.description, written);
  {
    std::ofstream file(urdf_path, std::ios::binary);
    file.write(xml.data(), static_cast<std::streamsize>(xml.size()));
    if (!file) broken("cannot write " + source);
  }
  try {
    const legik::Model model = written.buildModel();
    written.footFrames(model);
    const Eigen::VectorXd stance = written.stanceJoints(model);
    written.torqueLimits(model);
    legik::fuzz::requireFiniteKinematics(model, legik::fuzz::hashOf(data, size), &stance);
  } catch (const legik::ModelError& e) {
    broken(std::string("the description written does not build: ") + e.what());
  }
  return 0;
}
