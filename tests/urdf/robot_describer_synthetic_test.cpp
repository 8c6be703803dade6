// legik describe on URDFs written here: a biped, a quadruped with a head and an arm, one with
// unusual joint signs and zeros, and bad URDFs. The stance is checked by forward kinematics of
// the description as written, the knees' bend by where the knee ends up.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <tuple>

#include "legik/error.hpp"
#include "legik/model/kinematics.hpp"
#include "urdf/describer_checks.hpp"

namespace legik {
namespace {

namespace rules = urdf::describe_rules;
using testing::inertial;
using testing::joint;

urdf::DescribedRobot describe(const std::string& name, const std::string& xml) {
  return urdf::describeRobot(testing::writeScratchFile(name + ".urdf", xml));
}

// The position at the stance, base frame, of a joint's origin.
Eigen::Vector3d jointAtStance(const RobotDescription& d, const std::string& joint_name) {
  const Model model = d.buildModel();
  Data data(model);
  Configuration q = Configuration::neutral(model);
  q.joints = d.stanceJoints(model);
  forwardKinematics(model, data, q);
  return data.body_position[Model::bodyOfJoint(model.jointIndex(joint_name))];
}

TEST(RobotDescriberSynthetic, BipedWithSixJointLegsAndFlatFeet) {
  const urdf::DescribedRobot r = describe("biped", testing::bipedUrdf());
  ASSERT_EQ(r.legs.size(), 2u);
  // Left before right; "l" and "r" would name the feet "l_foot" and "r_foot", links of the
  // URDF that are not at the feet (the sole's centre is), so the legs take "_leg", and say so.
  EXPECT_EQ(r.legs[0].name, "l_leg");
  EXPECT_EQ(r.legs[1].name, "r_leg");
  EXPECT_NE(std::find_if(r.unknowns.begin(), r.unknowns.end(), [](const std::string& u) { return u.find("'l_leg'") != std::string::npos; }),
            r.unknowns.end());
  const RobotDescription& d = r.description;
  for (size_t i = 0; i < 2; ++i) {
    const std::string s = r.legs[i].name.substr(0, 1);
    EXPECT_EQ(r.legs[i].joints.size(), 6u);
    EXPECT_EQ(r.legs[i].knee_joint, s + "_knee");
    EXPECT_EQ(r.legs[i].hip_joint, s + "_hip_pitch");
    // The sole's centre, and a sphere there touching the ground where the sole does.
    EXPECT_EQ(d.legs[i].foot_link, s + "_foot");
    EXPECT_LT((d.legs[i].foot_offset - Eigen::Vector3d(0.05, 0, -0.05)).norm(), 1e-12);
  }
  EXPECT_NEAR(d.foot_radius, 0.02, 1e-12);
  // Feet under the hips at the fraction of 0.4 + 0.4 + |(0.05, −0.05)|, soles level (a leg of
  // six joints holds the foot's zero-pose orientation), knees ahead of the hips (bending to
  // positive angles about +y only).
  testing::expectFeetUnderHips(d, {"l_hip_pitch", "r_hip_pitch"}, rules::stance_height_fraction * (0.8 + std::hypot(0.05, 0.05)));
  const Model model = d.buildModel();
  Data data(model);
  Configuration q = Configuration::neutral(model);
  q.joints = d.stanceJoints(model);
  forwardKinematics(model, data, q);
  for (const std::string s : {"l", "r"}) {
    EXPECT_LT((data.body_rotation[model.bodyIndex(s + "_foot")] - Eigen::Matrix3d::Identity()).norm(), 1e-6) << s;
    EXPECT_GT(jointAtStance(d, s + "_knee").x() - jointAtStance(d, s + "_hip_pitch").x(), 0.05) << s;
  }
  // Two point feet: a description needs three contact points to stand, and says so (the describer
  // gives every leg a point foot; flat soles are written by hand).
  try {
    RobotDescription::parse(urdf::descriptionJson(r, testing::scratchPath("biped.robot.json").string()), "biped.robot.json");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("the legs give 2 contact points; standing needs at least three"), std::string::npos) << e.what();
  }
}

// A quadruped with a head (neck yaw and pitch, a sphere on the head) and an arm on its back
// pointing up at the zero pose: neither reaches below the base, so neither is a leg.
TEST(RobotDescriberSynthetic, HeadAndArmAreNotLegs) {
  const std::string head = joint("neck_yaw", "revolute", "body", "neck", "0.15 0 0.03", "0 0 1", -1, 1) + "<link name=\"neck\">" +
                           inertial(0.1) + "</link>" + joint("neck_pitch", "revolute", "neck", "head", "0.02 0 0.02", "0 1 0", -1, 1) +
                           "<link name=\"head\">" + inertial(0.2) + testing::sphere("0.05 0 0.03", 0.03) + "</link>";
  const std::string arm = joint("arm_shoulder", "revolute", "body", "arm_base", "0 0 0.05", "0 0 1", -3, 3) + "<link name=\"arm_base\">" +
                          inertial(0.1) + "</link>" + joint("arm_elbow", "revolute", "arm_base", "arm_upper", "0 0 0.05", "0 1 0", -2, 2) +
                          "<link name=\"arm_upper\">" + inertial(0.1, "0 0 0.05") + "</link>" +
                          joint("arm_wrist", "revolute", "arm_upper", "arm_fore", "0 0 0.1", "0 1 0", -2, 2) + "<link name=\"arm_fore\">" +
                          inertial(0.05) + "</link>" + joint("arm_tip", "fixed", "arm_fore", "gripper", "0 0 0.1", "", 0, 0) +
                          "<link name=\"gripper\"/>";
  const urdf::DescribedRobot r = describe("dog_with_head_and_arm", testing::quadrupedUrdf(testing::synthQuadruped(), head + arm));
  std::vector<std::string> legs;
  for (const urdf::DescribedLeg& leg : r.legs) legs.push_back(leg.name);
  EXPECT_EQ(legs, (std::vector<std::string>{"fl", "fr", "hl", "hr"}));
  ASSERT_EQ(r.other_chains.size(), 2u);
  std::vector<std::string> tips{r.other_chains[0].tip, r.other_chains[1].tip};
  std::sort(tips.begin(), tips.end());
  EXPECT_EQ(tips, (std::vector<std::string>{"gripper", "head"}));
  for (const urdf::OtherChain& c : r.other_chains) EXPECT_LT(c.depth, 0) << c.tip;  // above the base
  const RobotDescription d = testing::writtenAndLoaded(r);
  testing::expectFeetUnderHips(d, {"fl_hip_pitch", "fr_hip_pitch", "hl_hip_pitch", "hr_hip_pitch"},
                               rules::stance_height_fraction * 0.2);
  for (const std::string j : {"neck_yaw", "neck_pitch", "arm_shoulder", "arm_elbow", "arm_wrist"}) EXPECT_EQ(d.stance.at(j), 0.0) << j;
}

// Signs and zeros as URDF authors write them: a knee axis flipped (its limits mirrored), a hip
// pitch and a knee with rpy offsets (the leg is not straight at zero), a hip roll axis flipped
// on a rolled origin. The feet must still stand under the hips, and the knees bend as the
// limits say: front knees behind the hips, hind knees ahead (as the plain quadruped's).
TEST(RobotDescriberSynthetic, UnusualJointSignsAndZerosStillStandUnderTheHips) {
  std::vector<testing::SynthLeg> legs = testing::synthQuadruped();
  legs[0].knee_axis = "0 -1 0";  // fl: bends to positive angles about −y, as the others' negative about +y
  legs[0].knee_lower = -0.3;
  legs[0].knee_upper = 2.8;
  legs[1].pitch_rpy = "0 0.4 0";  // fr: the thigh tilted 0.4 rad at zero
  legs[2].knee_rpy = "0 0.5 0";   // hl: the shank bent 0.5 rad at zero, its straight angle −0.5
  legs[2].knee_lower = -0.8;
  legs[2].knee_upper = 2.3;
  legs[3].roll_axis = "-1 0 0";  // hr: roll axis flipped, on an origin rolled by 0.2 rad
  legs[3].roll_rpy = "0.2 0 0";
  const urdf::DescribedRobot r = describe("unusual", testing::quadrupedUrdf(legs));
  ASSERT_EQ(r.legs.size(), 4u);
  for (const urdf::DescribedLeg& leg : r.legs) EXPECT_EQ(leg.knee_joint, leg.name + "_knee");
  EXPECT_NEAR(r.legs[2].knee_straight, -0.5, 1e-9);
  const RobotDescription d = testing::writtenAndLoaded(r);
  const std::vector<std::string> hips{"fl_hip_pitch", "fr_hip_pitch", "hl_hip_pitch", "hr_hip_pitch"};
  testing::expectFeetUnderHips(d, hips);
  for (const std::string& hip : hips) {
    const std::string leg = hip.substr(0, 2);
    const double ahead = jointAtStance(d, leg + "_knee").x() - jointAtStance(d, hip).x();
    if (leg[0] == 'f') {
      EXPECT_LT(ahead, -0.02) << leg;
    } else {
      EXPECT_GT(ahead, 0.02) << leg;
    }
  }
  // The flipped knee's angle is the plain front knee's negated (same geometry, opposite axis).
  const urdf::DescribedRobot plain = describe("plain", testing::quadrupedUrdf(testing::synthQuadruped()));
  EXPECT_NEAR(d.stance.at("fl_knee"), -plain.description.stance.at("fl_knee"), 2e-4);
}

// As Unitree's URDFs are laid out: a massless root "base" fixed to the "trunk", legs FR, FL, RR,
// RL (hip, thigh, calf) in that file order, each ending in a "<leg>_foot" link fixed to the calf
// with its sphere at the link's origin. The names and the foot links are kept as they are.
TEST(RobotDescriberSynthetic, UnitreeStyleNamesAndFootLinksAreKept) {
  std::string xml = "<?xml version=\"1.0\"?><robot name=\"go\"><link name=\"base\"/>" +
                    joint("floating_base", "fixed", "base", "trunk", "0 0 0", "", 0, 0) + "<link name=\"trunk\">" + inertial(6.0) + "</link>";
  for (const auto& [leg, x, y] : {std::tuple{"FR", 0.19, -0.05}, {"FL", 0.19, 0.05}, {"RR", -0.19, -0.05}, {"RL", -0.19, 0.05}}) {
    const std::string l = leg;
    char at[48];
    std::snprintf(at, sizeof at, "%g %g 0", x, y);
    xml += joint(l + "_hip_joint", "revolute", "trunk", l + "_hip", at, "1 0 0", -0.8, 0.8) + "<link name=\"" + l + "_hip\">" +
           inertial(0.7) + "</link>" +
           joint(l + "_thigh_joint", "revolute", l + "_hip", l + "_thigh", y > 0 ? "0 0.08 0" : "0 -0.08 0", "0 1 0", -1.0, 3.5) +
           "<link name=\"" + l + "_thigh\">" + inertial(1.0, "0 0 -0.03") + "</link>" +
           joint(l + "_calf_joint", "revolute", l + "_thigh", l + "_calf", "0 0 -0.2", "0 1 0", -2.7, -0.9) + "<link name=\"" + l +
           "_calf\">" + inertial(0.2, "0 0 -0.1") + "</link>" + joint(l + "_foot_fixed", "fixed", l + "_calf", l + "_foot", "0 0 -0.2", "", 0, 0) +
           "<link name=\"" + l + "_foot\">" + inertial(0.06) + testing::sphere("0 0 0", 0.02) + "</link>";
  }
  const urdf::DescribedRobot r = describe("go", xml + "</robot>");
  EXPECT_EQ(r.base_link, "trunk");
  std::vector<std::string> names;
  for (const urdf::DescribedLeg& leg : r.legs) names.push_back(leg.name);
  EXPECT_EQ(names, (std::vector<std::string>{"FL", "FR", "RL", "RR"}));
  std::vector<std::string> order;
  for (int leg : r.description.gait.swing_order) order.push_back(names[leg]);
  EXPECT_EQ(order, (std::vector<std::string>{"RR", "FR", "RL", "FL"}));
  for (size_t i = 0; i < r.legs.size(); ++i) {
    EXPECT_EQ(r.description.legs[i].foot_link, names[i] + "_foot");
    EXPECT_TRUE(r.description.legs[i].foot_offset.isZero());
    EXPECT_EQ(r.legs[i].knee_joint, names[i] + "_calf_joint");
    EXPECT_TRUE(r.legs[i].name_note.empty());
  }
  const RobotDescription d = testing::writtenAndLoaded(r);
  testing::expectFeetUnderHips(d, {"FL_thigh_joint", "FR_thigh_joint", "RL_thigh_joint", "RR_thigh_joint"},
                               rules::stance_height_fraction * 0.4);
}

void expectError(const std::string& name, const std::string& xml, const std::string& words) {
  const std::string path = testing::writeScratchFile(name + ".urdf", xml);
  try {
    urdf::describeRobot(path);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

TEST(RobotDescriberSynthetic, BadUrdfsGiveOneLineErrors) {
  const auto error = expectError;
  const std::string body = "<link name=\"body\">" + inertial(1.0) + "</link>";
  error("two_roots", "<robot name=\"r\">" + body + "<link name=\"stray\"/></robot>", "Two root links");
  error("cycle",
        "<robot name=\"r\">" + body + "<link name=\"a\"/><link name=\"b\"/>" + joint("j1", "revolute", "body", "a", "0 0 0", "0 1 0", -1, 1) +
            joint("j2", "revolute", "a", "b", "0 0 0", "0 1 0", -1, 1) + joint("j3", "revolute", "b", "a", "0 0 0", "0 1 0", -1, 1) + "</robot>",
        "child of two joints");
  error("no_joints", "<robot name=\"r\">" + body + "<link name=\"a\"/>" + joint("j", "fixed", "body", "a", "0 0 -0.1", "", 0, 0) + "</robot>",
        "no legs: the URDF has no movable joints");
  // Only an arm pointing up: nothing reaches below the base.
  error("arm_only",
        "<robot name=\"r\">" + body + "<link name=\"a\">" + inertial(0.1) + "</link>" +
            joint("shoulder", "revolute", "body", "a", "0 0 0.05", "0 1 0", -1, 1) + "<link name=\"tip\"/>" +
            joint("tip", "fixed", "a", "tip", "0 0 0.2", "", 0, 0) + "</robot>",
        "no legs: no chain of movable joints from the base reaches below it");
  std::vector<testing::SynthLeg> legs = testing::synthQuadruped();
  legs[0].type = "fixed";
  error("fixed_leg", testing::quadrupedUrdf(legs), "link 'fl_shank' has a foot-like sphere 0.2 m below the base but hangs from it by fixed joints only: a leg without joints");
  for (testing::SynthLeg& leg : legs) leg.type = "fixed";  // no movable joint at all: still a leg without joints
  error("all_fixed", testing::quadrupedUrdf(legs), "hangs from it by fixed joints only: a leg without joints");
  legs = testing::synthQuadruped();
  legs[2].knee_lower = -0.02;  // a knee that cannot bend: the leg cannot shorten to the stance
  legs[2].knee_upper = 0.02;
  error("stiff_knee", testing::quadrupedUrdf(legs), "leg 'hl': no stance inside its joint limits");
  error("world_root",
        "<robot name=\"r\"><link name=\"world\"/>" + joint("slide", "prismatic", "world", "body", "0 0 0", "0 0 1", -1, 1) +
            testing::quadrupedUrdf(testing::synthQuadruped()).substr(std::string("<?xml version=\"1.0\"?><robot name=\"synth\">").size()),
        "the root link 'world' is massless and joined to 'body' by the movable joint 'slide'");
}

// Found by fuzz/robot_describer_fuzzer: a bipedbot cut down to one leg of one joint, its child
// link a leaf without geometry, was described with a foot at the hip, a leg 0 m long, kp 0, a
// sag of "-nan mm" and a gait period of 0 s. Such a leg, and a servo rule giving no stiffness,
// are refused naming the URDF.
TEST(RobotDescriberSynthetic, FootAtItsHipAndNoStiffnessAreRefused) {
  const std::string stub = joint("stub", "revolute", "body", "stub_link", "0 0 -0.15", "0 1 0", -1, 1) + "<link name=\"stub_link\">" +
                           inertial(0.1) + "</link>";
  expectError("stub", testing::quadrupedUrdf(testing::synthQuadruped(), stub),
              "its foot is at its hip 'stub', so no joint of the leg moves it (nothing marks the foot, so it is the origin of the "
              "leaf link 'stub_link'): mark it with a sphere <collision> or a <frame>");
  // Legs of one vertical slide each: they stand, but no revolute joint carries the weight.
  std::string slides = "<?xml version=\"1.0\"?><robot name=\"slides\"><link name=\"body\">" + inertial(2.0) + "</link>";
  for (const auto& [leg, at] : {std::pair{"fl", "0.1 0.05 0"}, {"fr", "0.1 -0.05 0"}, {"hl", "-0.1 0.05 0"}, {"hr", "-0.1 -0.05 0"}})
    slides += joint(std::string(leg) + "_slide", "prismatic", "body", std::string(leg) + "_shank", at, "0 0 1", -0.05, 0.05) +
              "<link name=\"" + leg + "_shank\">" + inertial(0.1) + testing::sphere("0 0 -0.1", 0.01) + "</link>";
  expectError("slides", slides + "</robot>",
              "the servo rule gives no stiffness: no revolute joint of a leg moves its foot vertically at the stance");
}

// Found by fuzz/robot_describer_fuzzer: a joint named "fl_hi\xff\xff\xff\xfftch" was described, and
// writing the description then threw nlohmann's type_error (JSON strings are UTF-8), no legik
// error naming the URDF. A name the description would hold must be UTF-8; others may be anything.
TEST(RobotDescriberSynthetic, NamesADescriptionCannotHoldAreRefused) {
  const auto renamed = [](std::string xml, const std::string& from, const std::string& to) {
    for (std::size_t at = xml.find(from); at != std::string::npos; at = xml.find(from, at + to.size())) xml.replace(at, from.size(), to);
    return xml;
  };
  const std::string plain = testing::quadrupedUrdf(testing::synthQuadruped());
  expectError("joint", renamed(plain, "\"fl_knee\"", "\"fl_kn\xff\xff" "ee\""),
              "joint name 'fl_kn\\xff\\xffee' is not valid UTF-8, which a robot description (JSON) cannot hold");
  expectError("robot", renamed(plain, "robot name=\"synth\"", "robot name=\"synth\xc0\xaf\""), "robot name 'synth\\xc0\\xaf' is not valid UTF-8");
  expectError("foot_link", renamed(plain, "\"fl_shank\"", "\"fl_sh\xed\xa0\x80" "ank\""), "link name 'fl_sh\\xed\\xa0\\x80ank' is not valid UTF-8");
  // Well-formed UTF-8, and a name not written (the base link's), are fine; the description
  // written loads back with the names as they are.
  const urdf::DescribedRobot r =
      describe("utf8", renamed(renamed(plain, "\"fl_knee\"", "\"fl_knee_\u00b7\""), "\"body\"", "\"b\xff" "dy\""));
  EXPECT_EQ(r.legs[0].knee_joint, "fl_knee_\u00b7");
  EXPECT_EQ(testing::writtenAndLoaded(r).legs[0].knee_joint, "fl_knee_\u00b7");
  // The description's "urdf" is a path, checked when it is written.
  urdf::DescribedRobot moved = r;
  moved.description.urdf_path = (testing::scratchPath("dir\xff") / "q.urdf").string();
  try {
    urdf::descriptionJson(moved, testing::scratchPath("q.robot.json").string());
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("\\xff/q.urdf: the description would name it '"), std::string::npos) << e.what();
  }
}

// Found by fuzz/robot_describer_fuzzer after 534 k inputs: a foot sphere of radius 8e6 m was
// described, and the description written ("foot_radius": 4e6, the feet's mean) did not load
// (beyond legik/model/physical_bounds.hpp). The URDF loads (its collision shapes are read by
// describe only), so describe refuses it, naming the URDF, the leg and the sphere.
TEST(RobotDescriberSynthetic, AFootNoRobotHasIsRefused) {
  std::string xml = testing::quadrupedUrdf(testing::synthQuadruped());
  const std::string small = "<sphere radius=\"0.010000\"/>";
  const std::size_t at = xml.find(small);
  ASSERT_NE(at, std::string::npos);
  xml.replace(at, small.size(), "<sphere radius=\"8e6\"/>");
  expectError("huge_foot", xml,
              "leg 'fl': the radius of its foot (the sphere <collision> on 'fl_shank') 8e+06 m is beyond the 1e+03 m any robot has");
  // The fuzzer's input itself, the committed seed.
  const std::string seed = std::string(LEGIK_SOURCE_DIR) + "/fuzz/seeds/describe/regression_foot_sphere_no_robot_has.urdf";
  try {
    urdf::describeRobot(seed);
    FAIL() << "expected the seed to be refused";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(seed + ": leg '", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("is beyond the 1e+03 m any robot has"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace legik
