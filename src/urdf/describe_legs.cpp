// Finding a URDF's legs, feet, hips and knees (robot_describer.hpp states the rules).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "describe_steps.hpp"
#include "legik/error.hpp"
#include "legik/model/configuration.hpp"
#include "legik/model/kinematics.hpp"

namespace legik::urdf::detail {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }
std::string metres(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g m", x);
  return s;
}

// The world placement at the zero pose of every body and frame, and the tree's structure.
struct ZeroPose {
  Data data;
  std::vector<std::vector<int>> children;
  std::set<std::string> links;         // the URDF's link names
  std::set<std::string> parent_links;  // links with a child link
  ZeroPose(const Model& model, const UrdfFile& file) : data(model), children(model.bodyCount()) {
    forwardKinematics(model, data, Configuration::neutral(model));
    for (int b = 1; b < model.bodyCount(); ++b) children[model.body(b).parent].push_back(b);
    links.insert(model.body(0).name);
    for (const auto& [child, parent] : file.parent_link) {
      links.insert(child);
      parent_links.insert(parent);
    }
  }
  bool isLeafLink(const std::string& link) const { return links.count(link) && !parent_links.count(link); }
};

// The URDF links merged into body b (its own and those fixed to it).
std::vector<std::string> linksOfBody(const Model& model, const ZeroPose& zero, int b) {
  std::vector<std::string> out;
  for (const Frame& f : model.frames())
    if (f.body == b && zero.links.count(f.name)) out.push_back(f.name);
  return out;
}

struct FootGuess {
  std::string link;  // with offset: the foot on a link
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::string frame;  // or a URDF <frame>
  std::string rule;
  bool guessed = false;
  double radius = 0.0;
  Eigen::Vector3d world = Eigen::Vector3d::Zero();    // zero pose
  Eigen::Vector3d in_body = Eigen::Vector3d::Zero();  // in the body's frame
};

// The foot on body b: a sphere's centre, else a <frame>, else a box's centre, else a leaf link's
// origin; the lowest candidate at the zero pose of the first kind found.
FootGuess findFoot(const Model& model, const UrdfFile& file, const ZeroPose& zero, int b) {
  const std::vector<std::string> links = linksOfBody(model, zero, b);
  const auto on_body = [&](const std::string& link) { return std::find(links.begin(), links.end(), link) != links.end(); };
  const Data& d = zero.data;
  std::vector<FootGuess> found;
  const auto lowest = [&]() {
    return *std::min_element(found.begin(), found.end(), [](const auto& a, const auto& c) { return a.world.z() < c.world.z() - 1e-12; });
  };
  const auto onLink = [&](const std::string& link, const Eigen::Vector3d& offset, const std::string& rule) {
    const int f = model.frameIndex(link);
    FootGuess g;
    g.link = link;
    g.offset = offset;
    g.rule = rule;
    g.world = d.frame_position[f] + d.frame_rotation[f] * offset;
    g.in_body = model.frame(f).translation + model.frame(f).rotation * offset;
    return g;
  };
  for (const CollisionShape& c : file.collisions)
    if (c.kind == CollisionShape::Kind::Sphere && on_body(c.link)) {
      FootGuess g = onLink(c.link, c.position, "the sphere <collision> on " + quoted(c.link));
      g.radius = c.size.x();
      found.push_back(g);
    }
  if (!found.empty()) return lowest();
  for (const FrameSpec& spec : file.frames) {
    const int f = model.frameIndex(spec.name);
    if (model.frame(f).body != b) continue;
    FootGuess g;
    g.frame = spec.name;
    g.rule = "the <frame> " + quoted(spec.name) + " on " + quoted(spec.link);
    g.world = d.frame_position[f];
    g.in_body = model.frame(f).translation;
    found.push_back(g);
  }
  if (!found.empty()) return lowest();
  for (const CollisionShape& c : file.collisions)
    if (c.kind == CollisionShape::Kind::Box && on_body(c.link)) {
      FootGuess g = onLink(c.link, c.position, "the centre of the box <collision> on " + quoted(c.link) + " (a flat sole)");
      // A sphere at the box's centre touching the ground where its sole does: half the box's
      // vertical extent at the zero pose.
      const Eigen::Matrix3d R = d.frame_rotation[model.frameIndex(c.link)] * c.rotation;
      g.radius = 0.5 * R.row(2).cwiseAbs().dot(c.size);
      found.push_back(g);
    }
  if (!found.empty()) return lowest();
  for (const std::string& link : links)
    if (zero.isLeafLink(link)) found.push_back(onLink(link, Eigen::Vector3d::Zero(), "the origin of the leaf link " + quoted(link)));
  if (found.empty()) found.push_back(onLink(model.body(b).name, Eigen::Vector3d::Zero(), "the origin of the link " + quoted(model.body(b).name)));
  // The farthest from the body's joint; at the joint itself the leg has no last segment.
  FootGuess g = *std::max_element(found.begin(), found.end(), [](const auto& a, const auto& c) { return a.in_body.norm() < c.in_body.norm(); });
  g.guessed = g.in_body.norm() < 1e-9;
  return g;
}

// Words of a name, as [begin, end) spans: split at '_', '-', '.' and spaces.
std::vector<std::pair<size_t, size_t>> words(const std::string& s) {
  std::vector<std::pair<size_t, size_t>> w;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::string("_-. ").find(s[i]) != std::string::npos) ++i;
    const size_t start = i;
    while (i < s.size() && std::string("_-. ").find(s[i]) == std::string::npos) ++i;
    if (i > start) w.emplace_back(start, i);
  }
  return w;
}

// The leading words all `names` share ("fl_upper", "fl_lower" -> "fl"), else the trailing ones
// (not a generic "link"), else "".
std::string sharedWords(const std::vector<std::string>& names) {
  std::vector<std::vector<std::string>> split;
  for (const std::string& n : names) {
    split.emplace_back();
    for (const auto& [b, e] : words(n)) split.back().push_back(n.substr(b, e - b));
  }
  const auto& first = split.front();
  const auto spans = words(names.front());
  size_t lead = 0;
  while (lead < first.size() && std::all_of(split.begin(), split.end(), [&](const auto& s) { return lead < s.size() && s[lead] == first[lead]; }))
    ++lead;
  if (lead > 0) return names.front().substr(0, spans[lead - 1].second);
  size_t trail = 0;
  const auto at = [](const std::vector<std::string>& s, size_t k) { return s[s.size() - 1 - k]; };
  while (trail < first.size() && std::all_of(split.begin(), split.end(), [&](const auto& s) { return trail < s.size() && at(s, trail) == at(first, trail); }))
    ++trail;
  if (trail > 0) {
    const std::string name = names.front().substr(spans[first.size() - trail].first);
    if (name != "link" && name != "Link" && name != "LINK") return name;
  }
  return "";
}

Eigen::Vector3d across(const Eigen::Vector3d& r, const Eigen::Vector3d& axis) { return r - r.dot(axis) * axis; }

// Hip, knee, length and straight knee angle of a leg (the rules in robot_describer.hpp).
void findHipAndKnee(const Model& model, const ZeroPose& zero, FoundLeg& leg) {
  const Data& d = zero.data;
  std::vector<int> bodies;
  for (int j : leg.joints) bodies.push_back(Model::bodyOfJoint(j));
  const auto revolute = [&](int b) { return model.body(b).joint_type == JointType::Revolute; };
  const auto lengthFrom = [&](size_t first) {
    double L = 0.0;
    for (size_t i = first; i + 1 < bodies.size(); ++i) L += (d.body_position[bodies[i + 1]] - d.body_position[bodies[i]]).norm();
    return L + (leg.foot_zero - d.body_position[bodies.back()]).norm();
  };
  const double total = lengthFrom(0);
  const double parallel = std::cos(20.0 * std::numbers::pi / 180.0);
  size_t hip = 0;
  for (size_t k = bodies.size(); k-- > 1 && leg.knee < 0;) {
    if (!revolute(bodies[k])) continue;
    const Eigen::Vector3d& a = d.joint_axis[bodies[k]];
    const Eigen::Vector3d& o = d.body_position[bodies[k]];
    if (across(leg.foot_zero - o, a).norm() < 0.1 * total) continue;
    for (size_t h = 0; h < k; ++h)
      if (revolute(bodies[h]) && std::abs(d.joint_axis[bodies[h]].dot(a)) >= parallel &&
          across(o - d.body_position[bodies[h]], a).norm() >= 0.1 * total) {
        leg.knee = leg.joints[k];
        hip = h;
        break;
      }
  }
  if (leg.knee < 0) {
    // No knee: the hip is the first joint with a horizontal axis (|a_z| ≤ sin 30°), else the first.
    hip = 0;
    for (size_t h = 0; h < bodies.size(); ++h)
      if (revolute(bodies[h]) && std::abs(d.joint_axis[bodies[h]].z()) <= 0.5) {
        hip = h;
        break;
      }
  }
  leg.hip = leg.joints[hip];
  leg.report.hip_joint = model.jointName(leg.hip);
  leg.report.hip = d.body_position[bodies[hip]];
  leg.report.length = lengthFrom(hip);
  if (leg.knee < 0) return;
  leg.report.knee_joint = model.jointName(leg.knee);
  leg.foot.knee_joint = leg.report.knee_joint;
  // The straight knee: the angle turning the knee-to-foot arm v onto the line from the hip
  // through the knee, −u (both across the knee's axis a): θ = atan2(a·(v × −u), v·(−u)).
  const int kb = Model::bodyOfJoint(leg.knee);
  const Eigen::Vector3d& a = d.joint_axis[kb];
  const Eigen::Vector3d u = across(leg.report.hip - d.body_position[kb], a);
  const Eigen::Vector3d v = across(leg.foot_zero - d.body_position[kb], a);
  double straight = Configuration::neutral(model).joints[leg.knee] + std::atan2(a.dot(v.cross(-u)), v.dot(-u));
  const Body& knee = model.body(kb);
  if (std::isfinite(knee.lower_limit) && std::isfinite(knee.upper_limit)) {
    const double middle = 0.5 * (knee.lower_limit + knee.upper_limit);
    straight += 2 * std::numbers::pi * std::round((middle - straight) / (2 * std::numbers::pi));
  }
  leg.report.knee_straight = straight;
}

// Orders legs front to back (rows of nearly equal x), left before right within a row.
void orderLegs(std::vector<FoundLeg>& legs) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const FoundLeg& l : legs) {
    lo = std::min(lo, l.first_joint.x());
    hi = std::max(hi, l.first_joint.x());
  }
  const double row = 1e-3 + 0.05 * (hi - lo);
  std::sort(legs.begin(), legs.end(), [](const auto& a, const auto& b) { return a.first_joint.x() > b.first_joint.x(); });
  for (size_t i = 0; i < legs.size();) {
    size_t j = i + 1;
    while (j < legs.size() && legs[j - 1].first_joint.x() - legs[j].first_joint.x() <= row) ++j;
    std::stable_sort(legs.begin() + i, legs.begin() + j, [](const auto& a, const auto& b) { return a.first_joint.y() > b.first_joint.y(); });
    i = j;
  }
}

void nameLegs(const Model& model, std::vector<FoundLeg>& legs) {
  std::vector<std::string> names;
  for (const FoundLeg& leg : legs) {
    std::vector<std::string> links;
    for (int j : leg.joints) links.push_back(model.body(Model::bodyOfJoint(j)).name);
    if (!leg.foot.foot_link.empty() && leg.foot.foot_link != links.back()) links.push_back(leg.foot.foot_link);
    names.push_back(sharedWords(links));
  }
  for (size_t i = 0; i < legs.size(); ++i) {
    const bool taken = names[i].empty() || std::count(names.begin(), names.end(), names[i]) > 1;
    FoundLeg& leg = legs[i];
    leg.foot.name = taken ? "leg" + std::to_string(i) : names[i];
    if (taken)
      leg.report.name_note = names[i].empty() ? "its links' names share no leading or trailing word"
                                              : "another leg's links share the same words, '" + names[i] + "'";
    // The description names each foot "<leg>_foot": a URDF link or frame of that name must be
    // the foot itself (then it serves as it is), else the leg takes another name.
    const std::string foot = leg.foot.name + "_foot";
    if (model.hasFrame(foot) && leg.foot.foot_frame != foot && !(leg.foot.foot_link == foot && leg.foot.foot_offset.isZero())) {
      const Frame& f = model.frame(model.frameIndex(foot));
      if (f.body == leg.foot_body && (f.translation - leg.foot_point).norm() < 1e-12) {
        leg.foot.foot_link = foot;
        leg.foot.foot_offset.setZero();
        leg.foot.foot_frame.clear();
      } else {
        leg.report.name_note = "'" + foot + "', as the description names its foot, is a link or frame of the URDF elsewhere";
        leg.foot.name += "_leg";
      }
    }
    leg.report.name = leg.foot.name;
  }
}

}  // namespace

FoundLegs findLegs(const Model& model, const UrdfFile& file, const std::string& source) {
  const auto fail = [&](const std::string& what) { throw ModelError(source + ": " + what); };
  const ZeroPose zero(model, file);
  const Data& d = zero.data;
  if (model.body(0).mass == 0.0 && zero.children[0].size() == 1) {
    const Body& next = model.body(zero.children[0][0]);
    fail("the root link " + quoted(model.body(0).name) + " is massless and joined to " + quoted(next.name) +
         " by the movable joint " + quoted(next.joint_name) +
         ": legik's base floats already, so make that joint fixed or remove the root link");
  }

  // Chains: from the base, or a body where the tree branches, to each leaf body.
  struct Chain {
    std::vector<int> bodies;
    FootGuess foot;
    double depth = 0;
  };
  std::vector<Chain> chains;
  for (int b = 1; b < model.bodyCount(); ++b) {
    if (!zero.children[b].empty()) continue;
    Chain c;
    c.bodies = {b};
    for (int p = model.body(b).parent; p != 0 && zero.children[p].size() == 1; p = model.body(p).parent) c.bodies.insert(c.bodies.begin(), p);
    c.foot = findFoot(model, file, zero, b);
    c.depth = -c.foot.world.z();
    chains.push_back(c);
  }
  double deepest = -std::numeric_limits<double>::infinity();
  for (const Chain& c : chains) deepest = std::max(deepest, c.depth);

  // A foot-like sphere on the base itself: a leg whose joints are all fixed.
  for (const std::string& link : linksOfBody(model, zero, 0)) {
    if (!zero.isLeafLink(link)) continue;
    const int f = model.frameIndex(link);
    for (const CollisionShape& s : file.collisions) {
      const double depth = -(d.frame_position[f] + d.frame_rotation[f] * s.position).z();
      if (s.link == link && s.kind == CollisionShape::Kind::Sphere && depth > 0 && (chains.empty() || depth >= 0.5 * deepest))
        fail("link " + quoted(link) + " has a foot-like sphere " + metres(depth) +
             " below the base but hangs from it by fixed joints only: a leg without joints (make them movable, or remove the link)");
    }
  }
  if (model.jointCount() == 0) fail("no legs: the URDF has no movable joints");
  if (!(deepest > 0))
    fail("no legs: no chain of movable joints from the base reaches below it at the zero pose (the lowest tip is " +
         metres(-deepest) + " above the base)");

  FoundLegs out;
  std::map<std::string, int> legs_on_link;
  std::set<int> placed;
  for (const Chain& c : chains) {
    if (c.depth < 0.5 * deepest || !(c.depth > 0)) {
      OtherChain other;
      for (int b : c.bodies) other.joints.push_back(model.body(b).joint_name);
      other.tip = c.foot.link.empty() ? c.foot.frame : c.foot.link;
      other.depth = c.depth;
      out.others.push_back(other);
      continue;
    }
    FoundLeg leg;
    for (int b : c.bodies) {
      leg.joints.push_back(Model::jointOfBody(b));
      leg.report.joints.push_back(model.body(b).joint_name);
      placed.insert(Model::jointOfBody(b));
    }
    leg.foot.foot_link = c.foot.link;
    leg.foot.foot_offset = c.foot.offset;
    leg.foot.foot_frame = c.foot.frame;
    leg.report.foot_rule = c.foot.rule;
    leg.report.foot_guessed = c.foot.guessed;
    leg.report.foot_radius = c.foot.radius;
    leg.foot_body = c.bodies.back();
    leg.foot_point = c.foot.in_body;
    leg.foot_zero = c.foot.world;
    leg.first_joint = d.body_position[c.bodies.front()];
    findHipAndKnee(model, zero, leg);
    out.legs.push_back(leg);
    const std::string& first = model.body(c.bodies.front()).name;
    const auto parent = file.parent_link.find(first);
    if (parent != file.parent_link.end()) ++legs_on_link[parent->second];
  }
  for (int j = 0; j < model.jointCount(); ++j)
    if (!placed.count(j)) out.unplaced_joints.push_back(model.jointName(j));
  out.base_link = model.body(0).name;
  int most = 0;
  for (const auto& [link, count] : legs_on_link)
    if (count > most && model.frame(model.frameIndex(link)).body == 0) {
      most = count;
      out.base_link = link;
    }
  orderLegs(out.legs);
  nameLegs(model, out.legs);
  // A foot at its hip (a guessed foot at the joint itself) is moved by no joint of the leg: the
  // stance, the servo rule and the gait's scale would all be 0. Found by fuzz/robot_describer_fuzzer.
  for (const FoundLeg& leg : out.legs)
    if (!(leg.report.length > 0))
      fail("leg " + quoted(leg.report.name) + ": its foot is at its hip " + quoted(leg.report.hip_joint) +
           ", so no joint of the leg moves it" +
           (leg.report.foot_guessed ? " (nothing marks the foot, so it is " + leg.report.foot_rule +
                                          "): mark it with a sphere <collision> or a <frame>"
                                    : ""));
  return out;
}

}  // namespace legik::urdf::detail
