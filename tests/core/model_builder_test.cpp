#include "legik/model/model_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "legik/error.hpp"
#include "legik/model/kinematics.hpp"

namespace legik {
namespace {

LinkSpec link(const std::string& name, double mass = 1.0) {
  LinkSpec l;
  l.name = name;
  l.mass = mass;
  l.inertia = Eigen::Vector3d(0.01, 0.02, 0.025).asDiagonal();
  return l;
}

JointSpec joint(const std::string& name, const std::string& parent, const std::string& child,
                JointSpecType type = JointSpecType::Revolute) {
  JointSpec j;
  j.name = name;
  j.parent = parent;
  j.child = child;
  j.type = type;
  j.lower_limit = -1;
  j.upper_limit = 1;
  j.origin_translation = Eigen::Vector3d(0.1, 0, 0);
  return j;
}

ModelBuilder twoLinks() {
  ModelBuilder b("two");
  b.addLink(link("a")).addLink(link("b")).addJoint(joint("j", "a", "b"));
  return b;
}

// The message must name the problem; a test of the error text's key words.
void expectError(const ModelBuilder& b, const std::string& words) {
  try {
    b.build();
    FAIL() << "expected ModelError containing '" << words << "'";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
  }
}

TEST(ModelBuilder, BuildsATree) {
  const Model m = twoLinks().build();
  EXPECT_EQ(m.jointCount(), 1);
  EXPECT_EQ(m.velocityCount(), 7);
  EXPECT_EQ(m.bodyIndex("b"), 1);
  EXPECT_EQ(m.jointIndex("j"), 0);
  EXPECT_DOUBLE_EQ(m.totalMass(), 2.0);
}

TEST(ModelBuilder, MergesFixedChildrenIntoTheirParentAndKeepsThemAsFrames) {
  ModelBuilder b("merge");
  LinkSpec tip = link("tip", 0.5);
  tip.com = Eigen::Vector3d(0, 0, 0.1);
  JointSpec fixed = joint("f", "b", "tip", JointSpecType::Fixed);
  fixed.origin_translation = Eigen::Vector3d(0, 0.2, 0);
  b.addLink(link("a")).addLink(link("b")).addLink(tip).addJoint(joint("j", "a", "b")).addJoint(fixed);
  const Model m = b.build();
  ASSERT_EQ(m.bodyCount(), 2);
  const Body& body = m.body(1);
  EXPECT_DOUBLE_EQ(body.mass, 1.5);
  // COM of {b: 1 kg at 0, tip: 0.5 kg at (0, 0.2, 0.1)}.
  EXPECT_TRUE(body.com.isApprox(Eigen::Vector3d(0, 0.2, 0.1) / 3.0, 1e-12));
  // Parallel axis: I_xx about the merged COM.
  const double dy = 0.2 - 0.2 / 3, dz = 0.1 - 0.1 / 3;
  const double ixx = 0.01 + (0.2 / 3) * (0.2 / 3) * 1.0 + (0.1 / 3) * (0.1 / 3) * 1.0 + 0.01 + 0.5 * (dy * dy + dz * dz);
  EXPECT_NEAR(body.inertia(0, 0), ixx, 1e-12);
  const Frame& f = m.frame(m.frameIndex("tip"));
  EXPECT_EQ(f.body, 1);
  EXPECT_TRUE(f.translation.isApprox(Eigen::Vector3d(0, 0.2, 0)));
}

TEST(ModelBuilder, MasslessLinksAreLegalFrames) {
  ModelBuilder b = twoLinks();
  b.addLink(LinkSpec{"sensor"}).addJoint(joint("s", "b", "sensor", JointSpecType::Fixed));
  const Model m = b.build();
  EXPECT_TRUE(m.hasFrame("sensor"));
  EXPECT_DOUBLE_EQ(m.totalMass(), 2.0);
}

TEST(ModelBuilder, NamedPointIsALinkPlusAnOffset) {
  ModelBuilder b = twoLinks();
  b.addFrame({"toe", "b", Eigen::Vector3d(0.3, 0, -0.1)});
  const Model m = b.build();
  const Frame& toe = m.frame(m.frameIndex("toe"));
  EXPECT_EQ(toe.body, m.bodyIndex("b"));
  EXPECT_TRUE(toe.translation.isApprox(Eigen::Vector3d(0.3, 0, -0.1)));
}

TEST(ModelBuilder, JointsAreDepthFirstInTheOrderAdded) {
  ModelBuilder b("tree");
  b.addLink(link("root")).addLink(link("l1")).addLink(link("l2")).addLink(link("r1"));
  b.addJoint(joint("left1", "root", "l1")).addJoint(joint("right1", "root", "r1")).addJoint(joint("left2", "l1", "l2"));
  const Model m = b.build();
  EXPECT_EQ(m.jointName(0), "left1");
  EXPECT_EQ(m.jointName(1), "left2");
  EXPECT_EQ(m.jointName(2), "right1");
  for (int i = 1; i < m.bodyCount(); ++i) EXPECT_LT(m.body(i).parent, i);
}

TEST(ModelBuilder, RejectsBadInput) {
  { ModelBuilder b = twoLinks(); b.addLink(link("neg", -1.0)); b.addJoint(joint("k", "b", "neg")); expectError(b, "negative mass"); }
  {
    ModelBuilder b = twoLinks();
    LinkSpec l = link("flat");
    l.inertia = Eigen::Vector3d(0.01, 0.0, 0.01).asDiagonal();
    b.addLink(l).addJoint(joint("k", "b", "flat"));
    expectError(b, "not positive definite");
  }
  { ModelBuilder b = twoLinks(); b.addLink(link("c")); expectError(b, "two root links"); }
  {
    ModelBuilder b("cycle");
    b.addLink(link("r")).addLink(link("a")).addLink(link("b"));
    b.addJoint(joint("ra", "r", "a")).addJoint(joint("ab", "a", "b")).addJoint(joint("ba", "b", "a"));
    expectError(b, "child of two joints");
  }
  {
    ModelBuilder b("loop");
    b.addLink(link("a")).addLink(link("b"));
    b.addJoint(joint("ab", "a", "b")).addJoint(joint("ba", "b", "a"));
    expectError(b, "cycle");
  }
  { ModelBuilder b = twoLinks(); b.addJoint(joint("k", "b", "ghost")); expectError(b, "child link 'ghost' not found"); }
  { ModelBuilder b = twoLinks(); b.addJoint(joint("k", "ghost", "b")); expectError(b, "parent link 'ghost' not found"); }
  {
    ModelBuilder b("massless");
    b.addLink(LinkSpec{"a"}).addLink(LinkSpec{"b"}).addJoint(joint("j", "a", "b"));
    expectError(b, "total mass");
  }
  {
    ModelBuilder b("nan");
    LinkSpec l = link("b");
    l.com.x() = std::nan("");
    b.addLink(link("a")).addLink(l).addJoint(joint("j", "a", "b"));
    expectError(b, "NaN or Inf");
  }
  {
    ModelBuilder b("inf");
    JointSpec j = joint("j", "a", "b");
    j.origin_translation.y() = std::numeric_limits<double>::infinity();
    b.addLink(link("a")).addLink(link("b")).addJoint(j);
    expectError(b, "NaN or Inf");
  }
  { ModelBuilder b = twoLinks(); b.addFrame({"toe", "nowhere"}); expectError(b, "link 'nowhere' not found"); }
}

// Finite but absurd numbers would load and overflow the kinematics; they are refused with the
// bound of legik/model/physical_bounds.hpp in the message.
TEST(ModelBuilder, RejectsMagnitudesNoRobotHas) {
  auto withJoint = [](const std::function<void(JointSpec&)>& edit) {
    ModelBuilder b("absurd");
    JointSpec j = joint("fl_knee", "a", "b");
    edit(j);
    b.addLink(link("a")).addLink(link("b")).addJoint(j);
    return b;
  };
  auto withLink = [](const std::function<void(LinkSpec&)>& edit) {
    ModelBuilder b("absurd");
    LinkSpec l = link("b");
    edit(l);
    b.addLink(link("a")).addLink(l).addJoint(joint("j", "a", "b"));
    return b;
  };
  expectError(withJoint([](JointSpec& j) { j.origin_translation.x() = 1e308; }),
              "joint 'fl_knee': origin offset 1e+308 m is beyond the 1e+03 m any robot has");
  // Three components near the largest double: a naive norm would overflow to inf.
  expectError(withJoint([](JointSpec& j) { j.origin_translation.setConstant(1e308); }), "origin offset 1.73205e+308 m");
  expectError(withJoint([](JointSpec& j) { j.type = JointSpecType::Prismatic; j.upper_limit = 1e308; }),
              "position limit 1e+308 m is beyond");
  expectError(withJoint([](JointSpec& j) { j.lower_limit = -1e10; }), "position limit -1e+10 rad is beyond");
  expectError(withJoint([](JointSpec& j) { j.velocity_limit = 1e30; }), "velocity limit 1e+30 rad/s is beyond");
  expectError(withJoint([](JointSpec& j) { j.effort_limit = 1e30; }), "effort limit 1e+30 N·m is beyond");
  expectError(withJoint([](JointSpec& j) { j.effort_limit = -1; }), "effort limit -1 must be > 0");
  expectError(withLink([](LinkSpec& l) { l.mass = 1e21; }), "link 'b': mass 1e+21 kg is beyond the 1e+06 kg");
  expectError(withLink([](LinkSpec& l) { l.com.z() = -1e300; }), "link 'b': COM offset 1e+300 m is beyond");
  // 1 kg within 1 km of its COM has principal inertias of at most 1e6 kg·m².
  expectError(withLink([](LinkSpec& l) { l.inertia = Eigen::Vector3d(1e300, 1e300, 1e300).asDiagonal(); }),
              "link 'b': inertia entry 1e+300 kg·m² is beyond the 1e+06 kg·m² of a link of mass 1 kg");
  {
    ModelBuilder b = twoLinks();
    b.addFrame({"toe", "b", Eigen::Vector3d(0, 0, -1e308)});
    expectError(b, "frame 'toe': offset 1e+308 m is beyond");
  }
  {
    ModelBuilder b("heavy");  // each link within bounds, the robot not
    b.addLink(link("a", 6e5)).addLink(link("b", 6e5)).addJoint(joint("j", "a", "b"));
    expectError(b, "total mass 1.2e+06 kg is beyond the 1e+06 kg");
  }
}

TEST(ModelBuilder, AcceptsTheBoundsThemselvesWithFiniteKinematics) {
  // A chain of 50 links, 2e4 kg each (1e6 kg in all), 1 km apart, with the largest inertia
  // their mass allows: about the worst model that loads. At the neutral configuration the
  // links lie on the x axis at 0, 1, ..., 49 km, so the COG is their literal average, 24.5 km.
  ModelBuilder b("largest");
  const int links = 50;
  // Names appended, not "l" + std::to_string(i): GCC 12 warns (-Wrestrict, a false positive in
  // its inlined std::string operator+) on the latter here.
  auto name = [](char prefix, int i) { return std::string(1, prefix).append(std::to_string(i)); };
  for (int i = 0; i < links; ++i) {
    LinkSpec l = link(name('l', i), 2e4);
    l.inertia = Eigen::Vector3d(0.5, 0.7, 1.0).asDiagonal() * 2e4 * 1e6;  // ≤ m · (1 km)², triangle-valid
    b.addLink(l);
  }
  for (int i = 0; i + 1 < links; ++i) {
    JointSpec j = joint(name('j', i), name('l', i), name('l', i + 1));
    j.origin_translation = Eigen::Vector3d(1e3, 0, 0);
    j.lower_limit = -1e3;
    j.upper_limit = 1e3;
    j.axis = Eigen::Vector3d(0, 1e200, 0);  // a direction: its size is irrelevant and must not overflow
    b.addJoint(j);
  }
  const Model m = b.build();
  EXPECT_EQ(m.totalMass(), 1e6);
  EXPECT_EQ(m.body(1).axis, Eigen::Vector3d::UnitY());
  Data data(m);
  forwardKinematics(m, data, Configuration::neutral(m));
  centerOfGravity(m, data);
  // 50 sums of multiples of 1e3 and 2e4 (exact in double), one division: 1e-12 relative.
  EXPECT_NEAR(data.cog.x(), 24.5e3, 24.5e3 * 1e-12);
  Matrix3X J(3, m.velocityCount());
  cogJacobian(m, data, J);
  EXPECT_TRUE(J.allFinite());
}

TEST(ModelBuilder, UnknownNamesAskedOfTheModelThrow) {
  const Model m = twoLinks().build();
  EXPECT_THROW(m.bodyIndex("nope"), ModelError);
  EXPECT_THROW(m.jointIndex("nope"), ModelError);
  EXPECT_THROW(m.frameIndex("nope"), ModelError);
  try {
    m.frameIndex("nope");
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("'nope'"), std::string::npos);
  }
}

}  // namespace
}  // namespace legik
