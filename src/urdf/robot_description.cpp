#include "legik/urdf/robot_description.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "legik/error.hpp"
#include "legik/model/physical_bounds.hpp"
#include "legik/urdf/urdf_loader.hpp"

namespace legik {

namespace {

using nlohmann::json;

std::string str(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", x);
  return s;
}

using bounds::beyond;

struct Reader {
  const std::string& source;
  std::string where = "";  // the object read, for a nested one: "'servo': 'prismatic': "
  [[noreturn]] void fail(const std::string& what) const { throw ModelError(source + ": " + where + what); }

  // A number() no larger than `bound` (in `unit`).
  double bounded(const json& j, const char* key, double bound, const char* unit, bool positive = false) const {
    const double x = number(j, key, positive);
    if (x > bound) fail(beyond(std::string("field '") + key + "'", x, bound, unit));
    return x;
  }
  double boundedOr(const json& j, const char* key, double fallback, double bound, const char* unit,
                   bool positive = false) const {
    return j.contains(key) ? bounded(j, key, bound, unit, positive) : fallback;
  }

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

// Runs `read` (reading or building the URDF a description names) and gives its errors, which
// start with the URDF's name, the description that named it: the user may have to fix either
// file (a wrong path or foot link in the one, a bad joint in the other).
template <typename Read>
auto fromNamedUrdf(const RobotDescription& d, Read&& read) {
  try {
    return read();
  } catch (const ModelError& e) {
    // e.what() is printable already; printableLine leaves it as it is (legik/error.hpp).
    throw ModelError(std::string(e.what()) + " (named by \"urdf\" in " + d.source + ")");
  }
}

// A leg's "contact": "point", {"kind": "point"} or {"kind": "flat", "sole": [[x, y, z], ...]}.
FootContact readContact(const Reader& r, const json& c, const std::string& leg) {
  const std::string where = "leg '" + leg + "': ";
  const std::string usage = "'contact' must be \"point\" or {\"kind\": \"flat\", \"sole\": [[x, y, z], ...]}";
  FootContact contact;
  if (c.is_string()) {
    if (c.get<std::string>() != "point") r.fail(where + usage);
    return contact;
  }
  if (!c.is_object() || !c.contains("kind") || !c.at("kind").is_string()) r.fail(where + usage);
  const std::string kind = c.at("kind").get<std::string>();
  if (kind == "point") {
    if (c.contains("sole")) r.fail(where + "a point contact has no 'sole' (use \"kind\": \"flat\")");
    return contact;
  }
  if (kind != "flat") r.fail(where + "unknown contact kind '" + kind + "' (\"point\" or \"flat\")");
  contact.kind = FootContact::Kind::Flat;
  if (!c.contains("sole") || !c.at("sole").is_array()) r.fail(where + "a flat contact needs 'sole': [[x, y, z], ...]");
  const json& sole = c.at("sole");
  if (sole.size() < 3) r.fail(where + "a flat sole needs at least 3 points, got " + std::to_string(sole.size()));
  if (sole.size() > static_cast<size_t>(GroundContact::kMaxSolePoints))
    r.fail(where + "a flat sole has at most " + std::to_string(GroundContact::kMaxSolePoints) + " points, got " +
           std::to_string(sole.size()));
  for (size_t i = 0; i < sole.size(); ++i) {
    const std::string point = "sole point " + std::to_string(i);
    const json& p = sole[i];
    if (!p.is_array() || p.size() != 3) r.fail(where + point + " must be [x, y, z]");
    Eigen::Vector3d x;
    for (int k = 0; k < 3; ++k) {
      if (!p[k].is_number() || !std::isfinite(p[k].get<double>())) r.fail(where + point + " must be finite numbers");
      x[k] = p[k].get<double>();
    }
    if (x.stableNorm() > bounds::max_length) r.fail(where + beyond(point, x.stableNorm(), bounds::max_length, "m"));
    contact.sole.push_back(x);
  }
  // Collinear points (all on one line, or all at one point) hold no moment about that line: no
  // sole. They are collinear iff every point lies on the line through the first point and the
  // point farthest from it; within a millionth of that length counts as on it (a sole 1e-6 as
  // wide as it is long is a line to any solver).
  const Eigen::Vector3d& a = contact.sole[0];
  Eigen::Vector3d b = a;
  for (const Eigen::Vector3d& p : contact.sole)
    if ((p - a).norm() > (b - a).norm()) b = p;
  const double length = (b - a).norm();
  double widest = 0.0;
  for (const Eigen::Vector3d& p : contact.sole)
    if (length > 0) widest = std::max(widest, (b - a).cross(p - a).norm() / length);
  if (!(widest > 1e-6 * length)) r.fail(where + "the sole's points are collinear (a sole needs an area)");
  return contact;
}

}  // namespace

std::vector<Eigen::Vector3d> LegDescription::solePointsInFootFrame() const {
  std::vector<Eigen::Vector3d> points;
  for (const Eigen::Vector3d& p : contact.sole) points.push_back(p - foot_offset);
  return points;
}

RobotDescription RobotDescription::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ": cannot open the robot description");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

RobotDescription RobotDescription::parse(const std::string& text, const std::string& path) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // Also out_of_range: a number beyond double ("1e400"), found by fuzz/robot_description_fuzzer.
    throw ModelError(path + ": not valid JSON (" + e.what() + ")");
  }
  const Reader r{path};
  RobotDescription d;
  d.source = path;
  d.name = r.string(j, "name");
  const std::filesystem::path urdf = r.string(j, "urdf");
  d.urdf_path = urdf.is_absolute() ? urdf.string() : (std::filesystem::path(path).parent_path() / urdf).string();

  const json& legs = r.field(j, "legs");
  if (!legs.is_array() || legs.empty()) r.fail("'legs' must list the legs");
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
    if (leg.foot_offset.stableNorm() > bounds::max_length)
      r.fail("leg '" + leg.name + "': " + beyond("'foot_offset'", leg.foot_offset.stableNorm(), bounds::max_length, "m"));
    if (l.contains("knee")) leg.knee_joint = r.string(l, "knee");
    if (l.contains("contact")) leg.contact = readContact(r, l.at("contact"), leg.name);
    if (leg.contact.isFlat() && !leg.foot_frame.empty())
      r.fail("leg '" + leg.name + "': a flat contact needs 'foot_link' and 'foot_offset' (its sole points are in that "
             "link's frame), not 'foot'");
    for (const LegDescription& other : d.legs)
      if (other.name == leg.name) r.fail("two legs named '" + leg.name + "'");
    d.legs.push_back(leg);
  }
  // Standing needs a support polygon: three points at least, from point feet or soles.
  size_t points = 0;
  for (const LegDescription& leg : d.legs) points += leg.contact.isFlat() ? leg.contact.sole.size() : 1;
  if (points < 3)
    r.fail("the legs give " + std::to_string(points) +
           " contact points; standing needs at least three (three point feet, or flat soles)");
  d.foot_radius = r.bounded(j, "foot_radius", bounds::max_length, "m", true);

  const json& stance = r.field(j, "stance");
  if (!stance.is_object()) r.fail("'stance' must map joint names to angles");
  for (auto it = stance.begin(); it != stance.end(); ++it) {
    if (!it.value().is_number() || !std::isfinite(it.value().get<double>())) r.fail("stance angle of '" + it.key() + "' must be a finite number");
    const double angle = it.value().get<double>();
    // A stance value is a joint position: an angle, or a travel for a prismatic joint; the
    // larger of the two bounds here, the joint's own limits in stanceJoints().
    if (std::abs(angle) > bounds::max_angle)
      r.fail(beyond("stance angle of '" + it.key() + "'", angle, bounds::max_angle, "rad"));
    d.stance[it.key()] = angle;
  }
  if (j.contains("servo")) {
    const json& s = j.at("servo");
    d.servo.kp = r.bounded(s, "kp", bounds::max_stiffness, "N·m/rad", true);
    d.servo.kd = r.bounded(s, "kd", bounds::max_damping, "N·m·s/rad");
    d.servo.armature = r.boundedOr(s, "armature", 0.0, bounds::max_armature, "kg·m²");
    if (s.contains("prismatic")) {
      const json& p = s.at("prismatic");
      if (!p.is_object()) r.fail("'servo': 'prismatic' must be {\"kp\": N/m, \"kd\": N·s/m, \"armature\": kg}");
      const Reader in{path, "'servo': 'prismatic': "};
      ServoGains g;
      g.kp = in.bounded(p, "kp", bounds::max_linear_stiffness, "N/m", true);
      g.kd = in.bounded(p, "kd", bounds::max_linear_damping, "N·s/m");
      g.armature = in.boundedOr(p, "armature", 0.0, bounds::max_reflected_mass, "kg");
      d.servo.prismatic = g;
    }
  }
  if (j.contains("torque_limits")) {
    const json& t = j.at("torque_limits");
    if (!t.is_object()) r.fail("'torque_limits' must map joint names to efforts");
    for (auto it = t.begin(); it != t.end(); ++it)
      d.torque_limits[it.key()] = r.bounded(t, it.key().c_str(), bounds::max_effort, "N·m", true);
  }
  d.friction = r.boundedOr(j, "friction", 1.0, bounds::max_friction, "", true);
  if (j.contains("gait")) {
    const json& g = j.at("gait");
    if (!g.is_object()) r.fail("'gait' must be an object");
    d.gait.period = r.boundedOr(g, "period", d.gait.period, bounds::max_gait_period, "s", true);
    d.gait.stride = r.boundedOr(g, "stride", d.gait.stride, bounds::max_length, "m", true);
    d.gait.lift = r.boundedOr(g, "lift", d.gait.lift, bounds::max_length, "m", true);
    d.gait.margin = r.boundedOr(g, "margin", d.gait.margin, bounds::max_length, "m");
    if (g.contains("swing_order")) {
      const json& order = g.at("swing_order");
      if (!order.is_array()) r.fail("'swing_order' must list leg names");
      std::set<std::string> named;
      for (const json& name : order) {
        if (!name.is_string()) r.fail("'swing_order' must list leg names");
        int found = -1;
        for (size_t i = 0; i < d.legs.size(); ++i)
          if (d.legs[i].name == name.get<std::string>()) found = static_cast<int>(i);
        if (found < 0) r.fail("'swing_order' names unknown leg '" + name.get<std::string>() + "'");
        if (!named.insert(name.get<std::string>()).second) r.fail("'swing_order' names leg '" + name.get<std::string>() + "' twice");
        d.gait.swing_order.push_back(found);
      }
      if (named.size() != d.legs.size()) r.fail("'swing_order' must name every leg once");
    }
  }
  if (d.gait.swing_order.empty())
    for (size_t i = 0; i < d.legs.size(); ++i) d.gait.swing_order.push_back(static_cast<int>(d.legs.size() - 1 - i));
  return d;
}

ServoGains ServoSettings::of(JointType type) const {
  if (type == JointType::Prismatic && prismatic) return *prismatic;
  return {kp, kd, armature};
}

JointServoGains ServoSettings::perJoint(const Model& model) const {
  const int n = model.jointCount();
  JointServoGains g{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (int j = 0; j < n; ++j) {
    const ServoGains k = of(model.body(Model::bodyOfJoint(j)).joint_type);
    g.kp[j] = k.kp;
    g.kd[j] = k.kd;
    g.armature[j] = k.armature;
  }
  return g;
}

Model RobotDescription::buildModel() const {
  urdf::UrdfFile file = fromNamedUrdf(*this, [&] { return urdf::readUrdfFile(urdf_path); });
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
  // The builder's errors name the URDF (its source), also for a foot frame on a link it lacks.
  Model model = fromNamedUrdf(*this, [&] { return builder.build(); });
  // A leg whose foot is its own "<leg>_foot" link was given no frame above: that link must exist
  // (found by robot_description_fuzzer after 11.4 M inputs: a leg "leg8" on "leg8_foot" of the
  // hexapod, which has six legs, got the model's error, naming neither file).
  for (const LegDescription& leg : legs)
    if (!model.hasFrame(leg.name + "_foot"))
      throw ModelError(urdf_path + ": leg '" + leg.name + "': no link or frame named '" + leg.foot_link +
                       "' (named by \"urdf\" in " + source + ")");
  return model;
}

std::vector<std::string> RobotDescription::urdfWarnings() const {
  return fromNamedUrdf(*this, [&] { return urdf::readUrdfFile(urdf_path).warnings; });
}

std::vector<int> RobotDescription::footFrames(const Model& model) const {
  std::vector<int> frames;
  for (const LegDescription& leg : legs) frames.push_back(model.frameIndex(leg.name + "_foot"));
  return frames;
}

std::vector<GroundContact> RobotDescription::groundContacts() const {
  std::vector<GroundContact> out(legs.size());
  for (std::size_t i = 0; i < legs.size(); ++i) {
    if (!legs[i].contact.isFlat()) continue;
    const std::vector<Eigen::Vector3d> sole = legs[i].solePointsInFootFrame();
    if (static_cast<int>(sole.size()) > GroundContact::kMaxSolePoints)
      throw ModelError(source + ": leg '" + legs[i].name + "': a sole of " + std::to_string(sole.size()) +
                       " points, at most " + std::to_string(GroundContact::kMaxSolePoints));
    for (const Eigen::Vector3d& p : sole) out[i].sole.push_back(p);
  }
  return out;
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
    const Body& body = model.body(Model::bodyOfJoint(j));
    if (angle < body.lower_limit || angle > body.upper_limit)
      throw ModelError(source + ": stance angle " + str(angle) + " of joint '" + joint + "' is outside its limits [" +
                       str(body.lower_limit) + ", " + str(body.upper_limit) + "] in " + urdf_path);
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
