#include "legik/urdf/robot_description.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "legik/error.hpp"
#include "legik/urdf/urdf_loader.hpp"

namespace legik {

namespace {

using nlohmann::json;

struct Reader {
  const std::string& source;
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(source + ": " + what); }

  const json& field(const json& j, const char* key) const {
    if (!j.is_object() || !j.contains(key)) fail(std::string("missing field '") + key + "'");
    return j.at(key);
  }
  double number(const json& j, const char* key, bool positive = false) const {
    const json& v = field(j, key);
    if (!v.is_number()) fail(std::string("field '") + key + "' must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || (positive && x <= 0) || x < 0)
      fail(std::string("field '") + key + "' must be a finite" + (positive ? " positive" : " non-negative") + " number");
    return x;
  }
  double numberOr(const json& j, const char* key, double fallback, bool positive = false) const {
    return j.contains(key) ? number(j, key, positive) : fallback;
  }
  std::string string(const json& j, const char* key) const {
    const json& v = field(j, key);
    if (!v.is_string()) fail(std::string("field '") + key + "' must be a string");
    return v.get<std::string>();
  }
};

}  // namespace

RobotDescription RobotDescription::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open the robot description");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ModelError(path + ": not valid JSON (" + e.what() + ")");
  }
  const Reader r{path};
  RobotDescription d;
  d.source = path;
  d.name = r.string(j, "name");
  const std::filesystem::path urdf = r.string(j, "urdf");
  d.urdf_path = urdf.is_absolute() ? urdf.string() : (std::filesystem::path(path).parent_path() / urdf).string();

  const json& legs = r.field(j, "legs");
  if (!legs.is_array() || legs.size() < 3) r.fail("'legs' must list at least three legs");
  for (const json& l : legs) {
    LegDescription leg;
    leg.name = r.string(l, "name");
    if (l.contains("foot")) {
      if (l.contains("foot_link") || l.contains("foot_offset"))
        r.fail("leg '" + leg.name + "': give either 'foot' (a URDF <frame>) or 'foot_link' and 'foot_offset', not both");
      leg.foot_frame = r.string(l, "foot");
    } else {
      leg.foot_link = r.string(l, "foot_link");
      const json& off = r.field(l, "foot_offset");
      if (!off.is_array() || off.size() != 3) r.fail("leg '" + leg.name + "': 'foot_offset' must be [x, y, z]");
      for (int k = 0; k < 3; ++k) {
        if (!off[k].is_number() || !std::isfinite(off[k].get<double>())) r.fail("leg '" + leg.name + "': 'foot_offset' must be finite numbers");
        leg.foot_offset[k] = off[k].get<double>();
      }
    }
    if (l.contains("knee")) leg.knee_joint = r.string(l, "knee");
    for (const LegDescription& other : d.legs)
      if (other.name == leg.name) r.fail("two legs named '" + leg.name + "'");
    d.legs.push_back(leg);
  }
  d.foot_radius = r.number(j, "foot_radius", true);

  const json& stance = r.field(j, "stance");
  if (!stance.is_object()) r.fail("'stance' must map joint names to angles");
  for (auto it = stance.begin(); it != stance.end(); ++it) {
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>())) r.fail("stance angle of '" + it.key() + "' must be a finite number");
    d.stance[it.key()] = it.value().get<double>();
  }
  if (j.contains("servo")) {
    const json& s = j.at("servo");
    d.servo.kp = r.number(s, "kp", true);
    d.servo.kd = r.number(s, "kd");
    d.servo.armature = r.numberOr(s, "armature", 0.0);
  }
  if (j.contains("torque_limits")) {
    const json& t = j.at("torque_limits");
    if (!t.is_object()) r.fail("'torque_limits' must map joint names to N·m");
    for (auto it = t.begin(); it != t.end(); ++it) d.torque_limits[it.key()] = r.number(t, it.key().c_str(), true);
  }
  d.friction = r.numberOr(j, "friction", 1.0, true);
  if (j.contains("gait")) {
    const json& g = j.at("gait");
    d.gait.period = r.numberOr(g, "period", d.gait.period, true);
    d.gait.stride = r.numberOr(g, "stride", d.gait.stride, true);
    d.gait.lift = r.numberOr(g, "lift", d.gait.lift, true);
    d.gait.margin = r.numberOr(g, "margin", d.gait.margin);
    if (g.contains("swing_order")) {
      for (const json& name : g.at("swing_order")) {
        if (!name.is_string()) r.fail("'swing_order' must list leg names");
        int found = -1;
        for (size_t i = 0; i < d.legs.size(); ++i)
          if (d.legs[i].name == name.get<std::string>()) found = static_cast<int>(i);
        if (found < 0) r.fail("'swing_order' names unknown leg '" + name.get<std::string>() + "'");
        d.gait.swing_order.push_back(found);
      }
    }
  }
  if (d.gait.swing_order.empty())
    for (size_t i = 0; i < d.legs.size(); ++i) d.gait.swing_order.push_back(static_cast<int>(d.legs.size() - 1 - i));
  return d;
}

Model RobotDescription::buildModel() const {
  urdf::UrdfFile file = urdf::readUrdfFile(urdf_path);
  ModelBuilder& builder = file.builder;
  for (const LegDescription& leg : legs) {
    if (!leg.foot_frame.empty()) {
      // The feet are "<leg>_foot" everywhere (MJCF sites, metrics): a copy of the URDF frame.
      if (leg.foot_frame == leg.name + "_foot") continue;
      auto it = std::find_if(file.frames.begin(), file.frames.end(), [&](const FrameSpec& f) { return f.name == leg.foot_frame; });
      if (it == file.frames.end())
        throw ModelError(source + ": leg '" + leg.name + "': foot '" + leg.foot_frame + "' is not a <frame> of " + urdf_path);
      builder.addFrame({leg.name + "_foot", it->link, it->translation, it->rotation});
      continue;
    }
    // A URDF that already has a "<leg>_foot" link at the foot needs no extra frame.
    if (leg.foot_link == leg.name + "_foot" && leg.foot_offset.isZero()) continue;
    builder.addFrame({leg.name + "_foot", leg.foot_link, leg.foot_offset});
  }
  return builder.build();
}

std::vector<std::string> RobotDescription::urdfWarnings() const { return urdf::readUrdfFile(urdf_path).warnings; }

std::vector<int> RobotDescription::footFrames(const Model& model) const {
  std::vector<int> frames;
  for (const LegDescription& leg : legs) frames.push_back(model.frameIndex(leg.name + "_foot"));
  return frames;
}

Eigen::VectorXd RobotDescription::stanceJoints(const Model& model) const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.jointCount());
  for (const auto& [joint, angle] : stance) {
    int j = -1;
    try {
      j = model.jointIndex(joint);
    } catch (const ModelError&) {
      throw ModelError(source + ": stance names joint '" + joint + "', which " + urdf_path + " does not have");
    }
    q[j] = angle;
  }
  return q;
}

Eigen::VectorXd RobotDescription::torqueLimits(const Model& model) const {
  Eigen::VectorXd limits(model.jointCount());
  for (int j = 0; j < model.jointCount(); ++j) limits[j] = model.body(Model::bodyOfJoint(j)).effort_limit;
  for (const auto& [joint, limit] : torque_limits) {
    try {
      limits[model.jointIndex(joint)] = limit;
    } catch (const ModelError&) {
      throw ModelError(source + ": torque_limits names unknown joint '" + joint + "'");
    }
  }
  for (int j = 0; j < model.jointCount(); ++j)
    if (!std::isfinite(limits[j]) || limits[j] <= 0)
      throw ModelError(source + ": joint '" + model.jointName(j) + "' has no torque limit: " + urdf_path +
                       " gives it no effort, so add it to \"torque_limits\" here");
  return limits;
}

}  // namespace legik
