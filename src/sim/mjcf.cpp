#include "legik/sim/mjcf.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <charconv>
#include <filesystem>
#include <sstream>

#include "legik/model/kinematics.hpp"

namespace legik::sim {

namespace {

// Shortest text that reads back as the same double: MuJoCo's model equals legik's exactly.
std::string num(double x) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}
std::string vec(const Eigen::Vector3d& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }
std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

// A diagonal inertia as fullinertia; any other in its principal axes (quat + diaginertia), so
// that MuJoCo need not diagonalize it: its compile-time eigen solver leaves errors of ~1e-7 of
// the inertia (measured on the hexapod's merged torso), Eigen's are ~1e-16.
std::string inertia(const Eigen::Matrix3d& I) {
  if (I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 2) == 0.0)
    return "fullinertia=\"" + num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " 0 0 0\"";
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I);
  Eigen::Matrix3d axes = eig.eigenvectors();
  if (axes.determinant() < 0) axes.col(2) *= -1.0;  // a rotation, not a reflection
  return "quat=\"" + quat(axes) + "\" diaginertia=\"" + vec(eig.eigenvalues()) + "\"";
}

struct Writer {
  const Model& model;
  const RobotDescription& robot;
  const std::vector<int> foot_frames;
  std::ostringstream out;

  void body(int b, int depth) {
    const Body& B = model.body(b);
    const std::string pad(2 * depth + 4, ' ');
    if (b == 0) {
      out << pad << "<body name=\"" << B.name << "\" pos=\"0 0 0\">\n";
      out << pad << "  <freejoint name=\"root\"/>\n";
    } else {
      out << pad << "<body name=\"" << B.name << "\" pos=\"" << vec(B.origin_translation) << "\" quat=\""
          << quat(B.origin_rotation) << "\">\n";
      const bool hinge = B.joint_type == JointType::Revolute;
      out << pad << "  <joint name=\"" << B.joint_name << "\" type=\"" << (hinge ? "hinge" : "slide") << "\" axis=\""
          << vec(B.axis) << "\"";
      if (std::isfinite(B.lower_limit) && std::isfinite(B.upper_limit))
        out << " range=\"" << num(B.lower_limit) << " " << num(B.upper_limit) << "\"";
      out << " armature=\"" << num(robot.servo.of(B.joint_type).armature) << "\"/>\n";
    }
    // MuJoCo refuses a moving body without mass: a massless legik body gets a negligible one.
    const double mass = B.mass > 0 ? B.mass : 1e-9;
    const Eigen::Matrix3d I = B.mass > 0 ? B.inertia : Eigen::Matrix3d(1e-12 * Eigen::Matrix3d::Identity());
    out << pad << "  <inertial pos=\"" << vec(B.com) << "\" mass=\"" << num(mass) << "\" " << inertia(I) << "/>\n";
    visuals(b, pad + "  ");
    for (size_t leg = 0; leg < foot_frames.size(); ++leg) {
      const Frame& f = model.frame(foot_frames[leg]);
      if (f.body != b) continue;
      out << pad << "  <site name=\"" << f.name << "\" pos=\"" << vec(f.translation) << "\" size=\"0.004\"/>\n";
      const LegDescription& description = robot.legs[leg];
      if (!description.contact.isFlat()) {
        out << pad << "  <geom name=\"" << f.name << "\" class=\"foot\" pos=\"" << vec(f.translation) << "\" size=\""
            << num(robot.foot_radius) << "\"/>\n";
        continue;
      }
      // A flat foot: one contact sphere centred at each sole point, so that MuJoCo's contacts are
      // the description's contact points (one per point on the plane, TSID's forces at the
      // corners). A box would also touch the plane at its corners, but meets a height field by
      // general convex collision at points of MuJoCo's choosing, and its edges catch on steps.
      const std::vector<Eigen::Vector3d> sole = description.solePointsInFootFrame();
      for (size_t k = 0; k < sole.size(); ++k)
        out << pad << "  <geom name=\"" << soleGeomName(description, k) << "\" class=\"foot\" pos=\""
            << vec(f.translation + f.rotation * sole[k]) << "\" size=\"" << num(robot.foot_radius) << "\"/>\n";
    }
    for (int c = b + 1; c < model.bodyCount(); ++c)
      if (model.body(c).parent == b) body(c, depth + 1);
    out << pad << "</body>\n";
  }

  // Capsules from the body origin to each child joint and foot: looks only, no mass, no contact.
  void visuals(int b, const std::string& pad) {
    auto capsule = [&](const Eigen::Vector3d& to) {
      if (to.norm() < 1e-6) return;
      out << pad << "<geom class=\"visual\" type=\"capsule\" fromto=\"0 0 0 " << vec(to) << "\" size=\""
          << (b == 0 ? 0.012 : 0.007) << "\"/>\n";
    };
    if (b == 0) {
      // A box spanning the hips reads better than spokes for the base.
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
      for (int c = 1; c < model.bodyCount(); ++c)
        if (model.body(c).parent == 0) {
          lo = lo.cwiseMin(model.body(c).origin_translation);
          hi = hi.cwiseMax(model.body(c).origin_translation);
        }
      const Eigen::Vector3d half = ((hi - lo) / 2).cwiseMax(Eigen::Vector3d(0.02, 0.02, 0.015));
      out << pad << "<geom class=\"visual\" type=\"box\" pos=\"" << vec((hi + lo) / 2) << "\" size=\"" << vec(half)
          << "\" rgba=\"0.25 0.3 0.4 1\"/>\n";
      return;
    }
    for (int c = b + 1; c < model.bodyCount(); ++c)
      if (model.body(c).parent == b) capsule(model.body(c).origin_translation);
    for (size_t leg = 0; leg < foot_frames.size(); ++leg) {
      const Frame& f = model.frame(foot_frames[leg]);
      if (f.body != b) continue;
      capsule(f.translation);
      if (robot.legs[leg].contact.isFlat()) sole(f, robot.legs[leg].solePointsInFootFrame(), pad);
    }
  }

  // A flat foot's sole: a plate spanning its points' bounding box in the foot frame (looks only).
  void sole(const Frame& f, const std::vector<Eigen::Vector3d>& points, const std::string& pad) {
    Eigen::Vector3d lo = points[0], hi = points[0];
    for (const Eigen::Vector3d& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d half = ((hi - lo) / 2).cwiseMax(Eigen::Vector3d::Constant(robot.foot_radius / 2));
    out << pad << "<geom class=\"visual\" type=\"box\" pos=\"" << vec(f.translation + f.rotation * (hi + lo) / 2)
        << "\" quat=\"" << quat(f.rotation) << "\" size=\"" << vec(half) << "\" rgba=\"0.15 0.15 0.15 1\"/>\n";
  }
};

}  // namespace

std::string soleGeomName(const LegDescription& leg, size_t point) { return leg.name + "_sole" + std::to_string(point); }

double standingHeight(const Model& model, const RobotDescription& robot, const Eigen::VectorXd& joints) {
  Data data(model);
  Configuration q = Configuration::neutral(model);
  q.joints = joints;
  forwardKinematics(model, data, q);
  double lowest = 0.0;
  const std::vector<int> feet = robot.footFrames(model);
  for (size_t leg = 0; leg < feet.size(); ++leg) {
    const int f = feet[leg];
    lowest = std::min(lowest, data.frame_position[f].z());
    for (const Eigen::Vector3d& p : robot.legs[leg].solePointsInFootFrame())
      lowest = std::min(lowest, (data.frame_position[f] + data.frame_rotation[f] * p).z());
  }
  return -lowest + robot.foot_radius;
}

std::string generateMjcf(const Model& model, const RobotDescription& robot, const SceneOptions& options) {
  Writer w{model, robot, robot.footFrames(model), {}};
  const double friction = options.floor_friction >= 0 ? options.floor_friction : robot.friction;
  const Eigen::VectorXd stance = robot.stanceJoints(model);
  const double height = standingHeight(model, robot, stance);
  std::ostringstream& o = w.out;
  o << "<!-- Generated by legik from " << std::filesystem::path(robot.source).filename().string() << " and "
    << std::filesystem::path(robot.urdf_path).filename().string() << " (legik mjcf): edit those, not this file. -->\n";
  o << "<mujoco model=\"" << robot.name << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"" << num(options.timestep) << "\" solver=\"" << options.solver << "\" cone=\""
    << options.cone << "\" impratio=\"" << num(options.impratio) << "\"/>\n"
    << "  <visual><global offwidth=\"1280\" offheight=\"720\"/><quality shadowsize=\"2048\"/></visual>\n"
    << "  <asset>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.82 0.84 0.86\" rgb2=\"0.68 0.7 0.73\" width=\"512\" height=\"512\"/>\n"
    << "    <material name=\"grid\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\"0.1\"/>\n";
  const HeightMap* terrain = options.terrain && !options.terrain->empty() ? options.terrain : nullptr;
  // MuJoCo's height field: centred on its geom, ±size[0] × ±size[1], elevation pos.z + data·size[2]
  // with data in [0, 1] (filled after compiling), a base size[3] below.
  double lowest = 0.0, span = 0.0;
  Eigen::Vector2d half = Eigen::Vector2d::Zero(), centre = Eigen::Vector2d::Zero();
  if (terrain) {
    lowest = terrain->minHeight();
    span = std::max(terrain->maxHeight() - lowest, 1e-4);  // MuJoCo needs a positive elevation range
    half = 0.5 * terrain->resolution() * Eigen::Vector2d(terrain->cols() - 1, terrain->rows() - 1);
    centre = terrain->origin() + half;
    o << "    <texture name=\"terrain\" type=\"2d\" builtin=\"checker\" rgb1=\"0.62 0.55 0.45\" rgb2=\"0.52 0.46 0.38\" width=\"512\" height=\"512\"/>\n"
      << "    <material name=\"terrain\" texture=\"terrain\" texrepeat=\"16 16\" texuniform=\"true\"/>\n"
      << "    <hfield name=\"terrain\" nrow=\"" << terrain->rows() << "\" ncol=\"" << terrain->cols() << "\" size=\""
      << num(half.x()) << " " << num(half.y()) << " " << num(span) << " 0.02\"/>\n";
  }
  o << "  </asset>\n";
  if (terrain) {
    // A sphere on a height field makes up to 50 contacts (MuJoCo's mjMAXCONPAIR, one per nearby
    // triangle prism), a sphere on the plane one: MuJoCo 2.2's default buffer of 100 contacts
    // overflowed with four feet on the rocks, and a full buffer silently drops contacts (measured:
    // "contact buffer is full" during terrain walks). Condim 3: at most 4 constraint rows each (a
    // pyramidal cone's; an elliptic cone's are 3).
    int foot_geoms = 0;
    for (const LegDescription& leg : robot.legs) foot_geoms += leg.contact.isFlat() ? static_cast<int>(leg.contact.sole.size()) : 1;
    const int contacts = foot_geoms * (50 + 1) + 16;
    o << "  <size nconmax=\"" << contacts << "\" njmax=\"" << 4 * contacts << "\"/>\n";
  }
  o
    << "  <default>\n"
    << "    <geom contype=\"0\" conaffinity=\"0\"/>\n"
    << "    <default class=\"visual\"><geom group=\"1\" rgba=\"0.85 0.55 0.2 1\" mass=\"0\"/></default>\n"
    << "    <default class=\"foot\"><geom type=\"sphere\" contype=\"2\" conaffinity=\"1\" condim=\"3\" friction=\""
    << num(friction) << " 0.005 0.0001\" solref=\"" << num(options.contact_timeconst) << " "
    << num(options.contact_dampratio) << "\" rgba=\"0.15 0.15 0.15 1\" mass=\"0\"/></default>\n"
    << "  </default>\n"
    << "  <worldbody>\n"
    << "    <light name=\"sun\" pos=\"0 -1 3\" dir=\"0 0.3 -1\" directional=\"true\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"10 10 0.1\""
    // Under a height field the plane sits 1 mm below its lowest point: coplanar surfaces flicker
    // in the renderer (z-fighting), and a trench must be open.
    << (terrain ? " pos=\"0 0 " + num(std::min(0.0, lowest) - 0.001) + "\"" : std::string())
    << " material=\"grid\" contype=\"1\" conaffinity=\"2\" condim=\"3\" friction=\"" << num(friction)
    << " 0.005 0.0001\"/>\n";
  if (terrain)
    o << "    <geom name=\"terrain\" type=\"hfield\" hfield=\"terrain\" pos=\"" << num(centre.x()) << " " << num(centre.y())
      << " " << num(lowest) << "\" material=\"terrain\" contype=\"1\" conaffinity=\"2\" condim=\"3\" friction=\""
      << num(friction) << " 0.005 0.0001\"/>\n";
  w.body(0, 0);
  o << "  </worldbody>\n  <actuator>\n";
  const Eigen::VectorXd limits = robot.torqueLimits(model);
  for (int j = 0; j < model.jointCount(); ++j)
    o << "    <motor name=\"" << model.jointName(j) << "\" joint=\"" << model.jointName(j) << "\" ctrlrange=\""
      << num(-limits[j]) << " " << num(limits[j]) << "\"/>\n";
  o << "  </actuator>\n  <keyframe>\n    <key name=\"stand\" qpos=\"0 0 " << num(height) << " 1 0 0 0";
  for (int j = 0; j < model.jointCount(); ++j) o << " " << num(stance[j]);
  o << "\"/>\n  </keyframe>\n</mujoco>\n";
  return o.str();
}

}  // namespace legik::sim
