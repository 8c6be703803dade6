#include "legik/model/model_builder.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <map>

#include "legik/error.hpp"
#include "legik/model/configuration.hpp"
#include "legik/model/kinematics.hpp"
#include "legik/model/physical_bounds.hpp"

namespace legik {

namespace {

std::string quoted(const std::string& s) { return "'" + s + "'"; }

template <typename Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

std::string number(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%g", x);
  return s;
}

using bounds::beyond;

// A length that does not overflow for components near 1e308 (Eigen's norm() squares them).
template <typename Derived>
double length(const Eigen::MatrixBase<Derived>& v) {
  return v.stableNorm();
}

// A rigid placement (R, t): x_parent = R x_child + t.
struct Placement {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Placement operator*(const Placement& o) const { return {R * o.R, R * o.t + t}; }
};

// Mass, first moment and inertia about the body origin, accumulated over merged links.
struct InertiaSum {
  double mass = 0.0;
  Eigen::Vector3d first_moment = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_origin = Eigen::Matrix3d::Zero();

  void add(const LinkSpec& link, const Placement& X) {
    if (link.mass == 0.0) return;
    const Eigen::Vector3d c = X.R * link.com + X.t;
    const Eigen::Matrix3d I = X.R * link.inertia * X.R.transpose();
    mass += link.mass;
    first_moment += link.mass * c;
    inertia_origin += I + link.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
  void writeTo(Body& body) const {
    body.mass = mass;
    if (mass <= 0.0) return;
    body.com = first_moment / mass;
    const Eigen::Vector3d& c = body.com;
    body.inertia = inertia_origin - mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
    body.inertia = 0.5 * (body.inertia + body.inertia.transpose());
  }
};

// The composed result, checked once: placements, COG and the COG Jacobian at the neutral
// configuration must be finite. The per-number bounds above make this hold; this catches a
// composition they miss (it costs one kinematics pass at load time).
template <typename Fail>
void requireFiniteNeutralKinematics(const Model& model, const Fail& fail) {
  Data data(model);
  forwardKinematics(model, data, Configuration::neutral(model));
  centerOfGravity(model, data);
  Matrix3X J(3, model.velocityCount());
  cogJacobian(model, data, J);
  for (int b = 0; b < model.bodyCount(); ++b)
    if (!data.body_position[b].allFinite() || !data.body_rotation[b].allFinite() || !data.body_com[b].allFinite())
      fail("body " + quoted(model.body(b).name) + ": its placement at the neutral configuration is not finite");
  for (int f = 0; f < model.frameCount(); ++f)
    if (!data.frame_position[f].allFinite() || !data.frame_rotation[f].allFinite())
      fail("frame " + quoted(model.frame(f).name) + ": its placement at the neutral configuration is not finite");
  if (!data.cog.allFinite() || !J.allFinite()) fail("the COG or its Jacobian at the neutral configuration is not finite");
}

}  // namespace

ModelBuilder& ModelBuilder::addLink(LinkSpec link) {
  links_.push_back(std::move(link));
  return *this;
}
ModelBuilder& ModelBuilder::addJoint(JointSpec joint) {
  joints_.push_back(std::move(joint));
  return *this;
}
ModelBuilder& ModelBuilder::addFrame(FrameSpec frame) {
  frames_.push_back(std::move(frame));
  return *this;
}

Model ModelBuilder::build() const {
  const std::string where = (source_.empty() ? "model " + quoted(name_) : source_) + ": ";
  auto fail = [&](const std::string& what) { throw ModelError(where + what); };

  // --- links: names and inertial numbers
  std::map<std::string, int> link_index;
  for (int i = 0; i < static_cast<int>(links_.size()); ++i) {
    const LinkSpec& l = links_[i];
    const std::string name = "link " + quoted(l.name);
    if (l.name.empty()) fail("a link has an empty name");
    if (!link_index.emplace(l.name, i).second) fail("two links named " + quoted(l.name));
    if (!std::isfinite(l.mass) || !allFinite(l.com) || !allFinite(l.inertia))
      fail(name + ": inertial values must be finite (NaN or Inf found)");
    if (l.mass < 0.0) fail(name + ": negative mass " + std::to_string(l.mass));
    if (l.mass > bounds::max_mass) fail(name + ": " + beyond("mass", l.mass, bounds::max_mass, "kg"));
    if (length(l.com) > bounds::max_length)
      fail(name + ": " + beyond("COM offset", length(l.com), bounds::max_length, "m"));
    // Every entry of a positive semi-definite matrix is at most its largest eigenvalue, which
    // for a mass m within max_length of its COM is at most m · max_length² (physical_bounds.hpp).
    // Checked before the symmetry test below, whose tolerance overflows on entries near 1e300.
    const double inertia_bound = l.mass > 0.0 ? l.mass * bounds::max_length * bounds::max_length : bounds::max_inertia;
    if (l.inertia.cwiseAbs().maxCoeff() > inertia_bound)
      fail(name + ": inertia entry " + number(l.inertia.cwiseAbs().maxCoeff()) + " kg·m² is beyond the " +
           number(inertia_bound) + " kg·m² of a link of mass " + number(l.mass) + " kg within " +
           number(bounds::max_length) + " m of its COM");
    if ((l.inertia - l.inertia.transpose()).cwiseAbs().maxCoeff() > 1e-12 * (1.0 + l.inertia.norm()))
      fail(name + ": inertia matrix is not symmetric");
    if (l.mass > 0.0) {
      const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(l.inertia).eigenvalues();
      if (ev.minCoeff() <= 0.0)
        fail(name + ": inertia is not positive definite (smallest eigenvalue " +
             std::to_string(ev.minCoeff()) + ") on a link of mass " + std::to_string(l.mass));
      const double tol = 1e-9 * ev.maxCoeff();
      if (ev(0) + ev(1) < ev(2) - tol)
        fail(name + ": principal inertias violate the triangle inequality (A + B >= C)");
    }
  }
  if (links_.empty()) fail("no links");

  // --- joints: names, links, numbers; each child has one parent
  std::map<std::string, int> parent_joint_of;  // child link -> joint
  std::map<std::string, bool> joint_names;
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) {
    const JointSpec& J = joints_[j];
    const std::string name = "joint " + quoted(J.name);
    if (J.name.empty()) fail("a joint has an empty name");
    if (!joint_names.emplace(J.name, true).second) fail("two joints named " + quoted(J.name));
    if (!link_index.count(J.parent)) fail(name + ": parent link " + quoted(J.parent) + " not found");
    if (!link_index.count(J.child)) fail(name + ": child link " + quoted(J.child) + " not found");
    if (J.parent == J.child) fail(name + ": link " + quoted(J.child) + " is its own parent");
    auto [it, fresh] = parent_joint_of.emplace(J.child, j);
    if (!fresh)
      fail("link " + quoted(J.child) + " is the child of two joints, " + quoted(joints_[it->second].name) +
           " and " + quoted(J.name));
    if (!allFinite(J.origin_rotation) || !allFinite(J.origin_translation) || !allFinite(J.axis) ||
        std::isnan(J.lower_limit) || std::isnan(J.upper_limit) || std::isnan(J.velocity_limit) ||
        std::isnan(J.effort_limit))
      fail(name + ": origin, axis and limits must be numbers (NaN or Inf found)");
    if (length(J.origin_translation) > bounds::max_length)
      fail(name + ": " + beyond("origin offset", length(J.origin_translation), bounds::max_length, "m"));
    if ((J.origin_rotation * J.origin_rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
        J.origin_rotation.determinant() < 0)
      fail(name + ": origin rotation is not a rotation matrix");
    if (J.type != JointSpecType::Fixed) {
      if (length(J.axis) < 1e-12) fail(name + ": axis is zero");
      if (J.type != JointSpecType::Continuous) {
        if (J.lower_limit > J.upper_limit)
          fail(name + ": lower limit " + std::to_string(J.lower_limit) + " > upper limit " +
               std::to_string(J.upper_limit));
        // ±inf means "no limit"; a finite limit is a position the joint can be driven to.
        const bool prismatic = J.type == JointSpecType::Prismatic;
        const double bound = prismatic ? bounds::max_length : bounds::max_angle;
        for (double limit : {J.lower_limit, J.upper_limit})
          if (std::isfinite(limit) && std::abs(limit) > bound)
            fail(name + ": " + beyond("position limit", limit, bound, prismatic ? "m" : "rad"));
      }
      if (!(J.velocity_limit > 0.0)) fail(name + ": velocity limit " + number(J.velocity_limit) + " must be > 0");
      if (!(J.effort_limit > 0.0)) fail(name + ": effort limit " + number(J.effort_limit) + " must be > 0");
      if (std::isfinite(J.velocity_limit) && J.velocity_limit > bounds::max_joint_speed)
        fail(name + ": " + beyond("velocity limit", J.velocity_limit, bounds::max_joint_speed,
                                  J.type == JointSpecType::Prismatic ? "m/s" : "rad/s"));
      if (std::isfinite(J.effort_limit) && J.effort_limit > bounds::max_effort)
        fail(name + ": " + beyond("effort limit", J.effort_limit, bounds::max_effort,
                                  J.type == JointSpecType::Prismatic ? "N" : "N·m"));
    }
  }

  // --- the tree: exactly one root, every link reachable from it (else there is a cycle)
  std::vector<std::string> roots;
  for (const LinkSpec& l : links_)
    if (!parent_joint_of.count(l.name)) roots.push_back(l.name);
  if (roots.empty()) fail("no root link: the joints form a cycle");
  if (roots.size() > 1) fail("two root links, " + quoted(roots[0]) + " and " + quoted(roots[1]) + " (a robot is one tree)");

  std::map<std::string, std::vector<int>> child_joints;  // parent link -> joints, in added order
  for (int j = 0; j < static_cast<int>(joints_.size()); ++j) child_joints[joints_[j].parent].push_back(j);

  Model model;
  model.name_ = name_;
  std::vector<InertiaSum> inertia;
  struct LinkPlace {
    int body;
    Placement X;  // link frame in its body frame
  };
  std::map<std::string, LinkPlace> place;

  Body base;
  base.name = roots[0];
  model.bodies_.push_back(base);
  inertia.emplace_back();

  // Depth-first, so that a leg's joints are contiguous; explicit stack keeps the added order.
  std::vector<std::string> stack{roots[0]};
  place[roots[0]] = {0, {}};
  std::vector<std::string> visit_order;
  while (!stack.empty()) {
    const std::string link = stack.back();
    stack.pop_back();
    visit_order.push_back(link);
    const LinkPlace lp = place.at(link);
    inertia[lp.body].add(links_[link_index.at(link)], lp.X);
    model.frames_.push_back({link, lp.body, lp.X.R, lp.X.t});
    auto cj = child_joints.find(link);
    if (cj == child_joints.end()) continue;
    for (auto it = cj->second.rbegin(); it != cj->second.rend(); ++it) {
      const JointSpec& J = joints_[*it];
      const Placement joint_in_body = lp.X * Placement{J.origin_rotation, J.origin_translation};
      if (J.type == JointSpecType::Fixed) {
        place[J.child] = {lp.body, joint_in_body};
      } else {
        // Bodies are numbered when first pushed; renumbered below into depth-first order.
        Body b;
        b.name = J.child;
        b.parent = lp.body;
        b.joint_name = J.name;
        b.joint_type = J.type == JointSpecType::Prismatic ? JointType::Prismatic : JointType::Revolute;
        b.origin_rotation = joint_in_body.R;
        b.origin_translation = joint_in_body.t;
        b.axis = J.axis.stableNormalized();
        if (J.type != JointSpecType::Continuous) {
          b.lower_limit = J.lower_limit;
          b.upper_limit = J.upper_limit;
        }
        b.velocity_limit = J.velocity_limit;
        b.effort_limit = J.effort_limit;
        model.bodies_.push_back(b);
        inertia.emplace_back();
        place[J.child] = {static_cast<int>(model.bodies_.size()) - 1, {}};
      }
      stack.push_back(J.child);
    }
  }
  if (visit_order.size() != links_.size()) {
    for (const LinkSpec& l : links_)
      if (!place.count(l.name)) fail("link " + quoted(l.name) + " is not reachable from the root " + quoted(roots[0]) + ": the joints form a cycle");
  }

  // Renumber bodies in depth-first visit order (parents before children, legs contiguous).
  std::vector<int> new_index(model.bodies_.size(), -1);
  int next = 0;
  for (const std::string& link : visit_order) {
    const int b = place.at(link).body;
    if (new_index[b] < 0) new_index[b] = next++;
  }
  std::vector<Body> bodies(model.bodies_.size());
  std::vector<InertiaSum> sums(model.bodies_.size());
  for (size_t b = 0; b < model.bodies_.size(); ++b) {
    Body body = model.bodies_[b];
    if (body.parent >= 0) body.parent = new_index[body.parent];
    bodies[new_index[b]] = body;
    sums[new_index[b]] = inertia[b];
  }
  for (Frame& f : model.frames_) f.body = new_index[f.body];
  for (size_t b = 0; b < bodies.size(); ++b) sums[b].writeTo(bodies[b]);
  model.bodies_ = std::move(bodies);

  // --- user frames: a link plus an offset
  for (const FrameSpec& F : frames_) {
    if (F.name.empty()) fail("a frame has an empty name");
    if (!allFinite(F.translation) || !allFinite(F.rotation)) fail("frame " + quoted(F.name) + ": offset must be finite");
    if (length(F.translation) > bounds::max_length)
      fail("frame " + quoted(F.name) + ": " + beyond("offset", length(F.translation), bounds::max_length, "m"));
    if ((F.rotation * F.rotation.transpose() - Eigen::Matrix3d::Identity()).norm() > 1e-9 || F.rotation.determinant() < 0)
      fail("frame " + quoted(F.name) + ": rotation is not a rotation matrix");
    auto it = place.find(F.link);
    if (it == place.end()) fail("frame " + quoted(F.name) + ": link " + quoted(F.link) + " not found");
    if (model.hasFrame(F.name)) fail("frame " + quoted(F.name) + ": the name is already taken");
    const Placement X = Placement{model.frames_[model.frameIndex(F.link)].rotation,
                                  model.frames_[model.frameIndex(F.link)].translation} *
                        Placement{F.rotation, F.translation};
    model.frames_.push_back({F.name, model.frames_[model.frameIndex(F.link)].body, X.R, X.t});
  }

  // --- masses
  model.subtree_mass_.assign(model.bodies_.size(), 0.0);
  for (int b = model.bodyCount() - 1; b >= 0; --b) {
    model.subtree_mass_[b] += model.bodies_[b].mass;
    if (b > 0) model.subtree_mass_[model.bodies_[b].parent] += model.subtree_mass_[b];
  }

  // --- the packed copies the kinematics iterate over, with their fast-path facts
  for (int i = 0; i < model.bodyCount(); ++i) {
    const Body& b = model.bodies_[i];
    std::int8_t kind = -1;
    for (int k = 0; k < 3; ++k)
      if ((b.axis - Eigen::Vector3d::Unit(k)).norm() < 1e-15) kind = static_cast<std::int8_t>(k);
    const Eigen::Matrix3d inertia_origin =
        b.inertia + b.mass * (b.com.squaredNorm() * Eigen::Matrix3d::Identity() - b.com * b.com.transpose());
    model.kinematic_bodies_.push_back({b.origin_rotation, b.origin_translation, b.axis, b.com, inertia_origin, b.mass,
                                       model.subtree_mass_[i], b.parent, kind,
                                       b.joint_type == JointType::Revolute,
                                       (b.origin_rotation - Eigen::Matrix3d::Identity()).norm() < 1e-15});
  }
  for (const Frame& f : model.frames_) {
    // Exact tests: a frame only takes a shortcut when skipping the product changes nothing.
    const bool identity_rotation = f.rotation.isIdentity(0.0);
    const detail::FramePlacement placement =
        !identity_rotation                 ? detail::FramePlacement::General
        : f.translation.isZero(0.0)        ? detail::FramePlacement::BodyFrame
                                           : detail::FramePlacement::Translated;
    model.kinematic_frames_.push_back({f.rotation, f.translation, f.body, placement});
  }

  model.total_mass_ = model.subtree_mass_[0];
  if (!(model.total_mass_ > 0.0)) fail("total mass is " + std::to_string(model.total_mass_) + ", it must be positive");
  if (model.total_mass_ > bounds::max_mass) fail(beyond("total mass", model.total_mass_, bounds::max_mass, "kg"));
  requireFiniteNeutralKinematics(model, fail);
  return model;
}

}  // namespace legik
