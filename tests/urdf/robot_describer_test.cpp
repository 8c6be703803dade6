// legik describe on the repository's robots: what it infers is checked against their
// hand-written descriptions (an independent source: written by people from the same URDFs) and,
// for the stance, by forward kinematics of the description as written.
#include "legik/urdf/robot_describer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "legik/model/kinematics.hpp"
#include "support/read_file.hpp"
#include "urdf/describer_checks.hpp"

namespace legik {
namespace {

namespace rules = urdf::describe_rules;
const std::string kRobots = std::string(LEGIK_SOURCE_DIR) + "/robots/";
const std::string kLittleDog = kRobots + "littledog/littledog.urdf";
const std::string kLongDog = kRobots + "testbots/longdog.urdf";

// LittleDog's stretched hip-pitch-to-foot length from its URDF's numbers: the 0.0751 m thigh,
// then the foot at (∓0.0265, 0, −0.0985) on the lower leg.
const double kLittleDogLeg = 0.0751 + std::hypot(0.0265, 0.0985);
const double kLongDogLeg = 0.12 + 0.13;

std::vector<std::string> hipPitches(const RobotDescription& d, const std::string& joint_suffix) {
  std::vector<std::string> hips;
  for (const LegDescription& leg : d.legs) hips.push_back(leg.name + joint_suffix);
  return hips;
}

// The knee's offset along the base's x from its hip, at the stance (forward kinematics).
double kneeAheadOfHip(const RobotDescription& d, const std::string& hip, const std::string& knee) {
  const Model model = d.buildModel();
  Data data(model);
  Configuration q = Configuration::neutral(model);
  q.joints = d.stanceJoints(model);
  forwardKinematics(model, data, q);
  return data.body_position[Model::bodyOfJoint(model.jointIndex(knee))].x() - data.body_position[Model::bodyOfJoint(model.jointIndex(hip))].x();
}

void expectSameLegsAs(const urdf::DescribedRobot& r, const RobotDescription& hand) {
  const RobotDescription& d = r.description;
  ASSERT_EQ(d.legs.size(), hand.legs.size());
  for (size_t i = 0; i < hand.legs.size(); ++i) {
    SCOPED_TRACE("leg " + hand.legs[i].name);
    EXPECT_EQ(d.legs[i].name, hand.legs[i].name);
    EXPECT_EQ(d.legs[i].foot_link, hand.legs[i].foot_link);
    EXPECT_EQ(d.legs[i].foot_frame, hand.legs[i].foot_frame);
    EXPECT_LT((d.legs[i].foot_offset - hand.legs[i].foot_offset).norm(), 1e-12);
    EXPECT_EQ(d.legs[i].knee_joint, hand.legs[i].knee_joint);
  }
  EXPECT_EQ(d.gait.swing_order, hand.gait.swing_order);
  EXPECT_TRUE(r.other_chains.empty());
  EXPECT_TRUE(r.unplaced_joints.empty());
}

TEST(RobotDescriber, LittleDogLegsFeetAndKneesAreTheHandWrittenOnes) {
  const urdf::DescribedRobot r = urdf::describeRobot(kLittleDog);
  expectSameLegsAs(r, RobotDescription::load(kRobots + "littledog/littledog.robot.json"));
  EXPECT_EQ(r.base_link, "body");
  EXPECT_DOUBLE_EQ(r.description.foot_radius, 0.0103);  // the spheres'
  for (const urdf::DescribedLeg& leg : r.legs) {
    EXPECT_EQ(leg.hip_joint, leg.name + "_hip_pitch");
    EXPECT_NEAR(leg.length, kLittleDogLeg, 1e-12);
    EXPECT_FALSE(leg.foot_guessed);
  }
}

TEST(RobotDescriber, LittleDogStandsWithItsFeetUnderItsHips) {
  const RobotDescription d = testing::writtenAndLoaded(urdf::describeRobot(kLittleDog));
  testing::expectFeetUnderHips(d, hipPitches(d, "_hip_pitch"), rules::stance_height_fraction * kLittleDogLeg);
}

// The generated stance against the hand-written one (docs/describe.md quotes these lines): the
// knees bend the same way (front knees behind the hips, hind ahead) and the base stands within
// 10 % of the same height.
TEST(RobotDescriber, LittleDogStanceIsCloseToTheHandWrittenOne) {
  const RobotDescription generated = testing::writtenAndLoaded(urdf::describeRobot(kLittleDog));
  const RobotDescription hand = RobotDescription::load(kRobots + "littledog/littledog.robot.json");
  const testing::StanceFeet g = testing::stanceFeet(generated, hipPitches(generated, "_hip_pitch"));
  const testing::StanceFeet h = testing::stanceFeet(hand, hipPitches(hand, "_hip_pitch"));
  for (size_t i = 0; i < hand.legs.size(); ++i) {
    const std::string& leg = hand.legs[i].name;
    const double gk = kneeAheadOfHip(generated, leg + "_hip_pitch", leg + "_knee");
    const double hk = kneeAheadOfHip(hand, leg + "_hip_pitch", leg + "_knee");
    EXPECT_EQ(gk > 0, hk > 0) << leg;
    const Eigen::Vector3d gf = g.feet[i] - g.hips[i], hf = h.feet[i] - h.hips[i];
    std::printf("%s  generated: roll %+.4f pitch %+.4f knee %+.4f, foot from hip (%+.4f, %+.4f, %+.4f) m; "
                "hand-written: roll %+.4f pitch %+.4f knee %+.4f, foot from hip (%+.4f, %+.4f, %+.4f) m\n",
                leg.c_str(), generated.stance.at(leg + "_hip_roll"), generated.stance.at(leg + "_hip_pitch"),
                generated.stance.at(leg + "_knee"), gf.x(), gf.y(), gf.z(), hand.stance.at(leg + "_hip_roll"),
                hand.stance.at(leg + "_hip_pitch"), hand.stance.at(leg + "_knee"), hf.x(), hf.y(), hf.z());
  }
  const double g_height = -g.feet[0].z() + generated.foot_radius, h_height = -h.feet[0].z() + hand.foot_radius;
  std::printf("base above the ground: generated %.4f m, hand-written %.4f m\n", g_height, h_height);
  std::printf("servo: generated kp %.4g kd %.4g armature %.4g; hand-written kp %.4g kd %.4g armature %.4g\n", generated.servo.kp,
              generated.servo.kd, generated.servo.armature, hand.servo.kp, hand.servo.kd, hand.servo.armature);
  EXPECT_NEAR(g_height, h_height, 0.1 * h_height);
}

TEST(RobotDescriber, LongDogLegsAndStance) {
  const urdf::DescribedRobot r = urdf::describeRobot(kLongDog);
  expectSameLegsAs(r, RobotDescription::load(kRobots + "testbots/longdog.robot.json"));
  EXPECT_EQ(r.base_link, "trunk");
  const RobotDescription d = testing::writtenAndLoaded(r);
  testing::expectFeetUnderHips(d, hipPitches(d, "_hfe"), rules::stance_height_fraction * kLongDogLeg);
  // Every knee behind its hip, as the limits [-2.7, 0.2] imply and as the hand-written stance has.
  const RobotDescription hand = RobotDescription::load(kRobots + "testbots/longdog.robot.json");
  for (const LegDescription& leg : d.legs) {
    EXPECT_LT(kneeAheadOfHip(d, leg.name + "_hfe", leg.name + "_kfe"), 0) << leg.name;
    EXPECT_LT(kneeAheadOfHip(hand, leg.name + "_hfe", leg.name + "_kfe"), 0) << leg.name;
  }
}

// Froude scaling, v²/(gL) kept: lengths ∝ L, period ∝ √L; LittleDog is the reference, so its
// own gait comes back (to the 3 digits written).
TEST(RobotDescriber, GaitDefaultsScaleWithLegLengthAtEqualFroudeNumber) {
  for (const auto& [path, L] : {std::pair{kLittleDog, kLittleDogLeg}, {kLongDog, kLongDogLeg}}) {
    SCOPED_TRACE(path);
    const GaitDefaults g = urdf::describeRobot(path).description.gait;
    const double s = L / rules::reference_leg_length;
    EXPECT_NEAR(g.period, 6.0 * std::sqrt(s), 5e-3 * g.period);
    EXPECT_NEAR(g.stride, 0.08 * s, 5e-3 * g.stride);
    EXPECT_NEAR(g.lift, 0.025 * s, 5e-3 * g.lift);
    EXPECT_NEAR(g.margin, 0.015 * s, 5e-3 * g.margin);
    EXPECT_NEAR(g.stride / g.period / std::sqrt(9.81 * L), 0.08 / 6.0 / std::sqrt(9.81 * rules::reference_leg_length), 1e-2 * g.stride / g.period);
  }
}

TEST(RobotDescriber, DrakeDogFeetAreItsFramesAndItsTorquesFilledByTheRule) {
  const urdf::DescribedRobot r = urdf::describeRobot(kRobots + "testbots/drakedog.urdf");
  const RobotDescription hand = RobotDescription::load(kRobots + "testbots/drakedog.robot.json");
  expectSameLegsAs(r, hand);
  EXPECT_FALSE(r.urdf_warnings.empty());
  // No effort in the URDF: every joint gets M g / 3 × L, M summed from the URDF's masses.
  const double mass = 1.8 + 4 * (0.0623 + 0.1279 + 0.0464);
  ASSERT_EQ(r.description.torque_limits.size(), 12u);
  for (const auto& [joint, limit] : r.description.torque_limits) EXPECT_NEAR(limit, mass * 9.81 / 3 * kLittleDogLeg, 5e-3 * limit) << joint;
  const RobotDescription d = testing::writtenAndLoaded(r);
  const Model m = d.buildModel();
  EXPECT_EQ(d.torqueLimits(m).size(), 12);
  testing::expectFeetUnderHips(d, hipPitches(d, "_hip_pitch"), rules::stance_height_fraction * kLittleDogLeg);
}

TEST(RobotDescriber, HexapodHasSixLegsAndItsDescriptionLoads) {
  const urdf::DescribedRobot r = urdf::describeRobot(kRobots + "testbots/hexapod.urdf");
  ASSERT_EQ(r.legs.size(), 6u);
  const RobotDescription d = testing::writtenAndLoaded(r);
  std::vector<std::string> hips;
  for (const LegDescription& leg : d.legs) {
    EXPECT_EQ(leg.foot_link, leg.name + "_foot");  // the leaf links
    hips.push_back(leg.name + "_femur");
  }
  testing::expectFeetUnderHips(d, hips);
  // Front to back, left before right: leg0 and leg5 at the front, leg1 and leg4 at the middle.
  std::vector<std::string> names;
  for (const LegDescription& leg : d.legs) names.push_back(leg.name);
  EXPECT_EQ(names, (std::vector<std::string>{"leg0", "leg5", "leg1", "leg4", "leg2", "leg3"}));
  // A wave: each side hind to front, the right side first.
  std::vector<std::string> order;
  for (int leg : d.gait.swing_order) order.push_back(d.legs[leg].name);
  EXPECT_EQ(order, (std::vector<std::string>{"leg3", "leg4", "leg5", "leg2", "leg1", "leg0"}));
  EXPECT_EQ(r.servo.prismatic_joints, (std::vector<std::string>{"leg1_slide", "leg4_slide"}));
  // The slides' own gains (the rule: tests/urdf/described_gains_test.cpp) are written, read back
  // value for value, and reported with their units and the rule.
  ASSERT_TRUE(r.description.servo.prismatic.has_value());
  ASSERT_TRUE(d.servo.prismatic.has_value());
  EXPECT_EQ(d.servo.prismatic->kp, r.description.servo.prismatic->kp);
  EXPECT_EQ(d.servo.prismatic->kd, r.description.servo.prismatic->kd);
  EXPECT_EQ(d.servo.prismatic->armature, r.description.servo.prismatic->armature);
  const std::string report = urdf::describeReport(r);
  char line[96];
  std::snprintf(line, sizeof line, "servo, prismatic joints (the same rules on the slides alone): kp %.4g N/m",
                r.description.servo.prismatic->kp);
  EXPECT_NE(report.find(line), std::string::npos) << report;
  EXPECT_EQ(report.find("the one kp"), std::string::npos) << report;
  // A leg with a slide sags by both kinds' share, each within the rule's 1 mm.
  EXPECT_GT(r.servo.leg_sag_max, r.servo.sag);
  EXPECT_LE(r.servo.leg_sag_max, 2 * rules::max_static_sag * (1 + 1e-9));
}

// A robot without prismatic joints has no "prismatic" block: its description is as before.
TEST(RobotDescriber, RevoluteRobotWritesNoPrismaticServo) {
  const urdf::DescribedRobot r = urdf::describeRobot(kLittleDog);
  EXPECT_FALSE(r.description.servo.prismatic.has_value());
  const nlohmann::json j = nlohmann::json::parse(urdf::descriptionJson(r, testing::scratchPath("dog.robot.json").string()));
  EXPECT_FALSE(j["servo"].contains("prismatic"));
  EXPECT_EQ(r.servo.leg_sag_max, r.servo.sag);
}

// The file as written: its "urdf" is relative to the file's folder, and it reads back as the
// description it was written from.
TEST(RobotDescriber, WrittenFileReadsBackAsTheDescription) {
  const urdf::DescribedRobot r = urdf::describeRobot(kLittleDog);
  const std::string path = testing::scratchPath("out/dog.robot.json").string();
  std::filesystem::create_directories(std::filesystem::path(path).parent_path());
  const std::string text = urdf::descriptionJson(r, path);
  std::ofstream(path) << text;
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_TRUE(std::filesystem::path(j["urdf"].get<std::string>()).is_relative());
  const RobotDescription d = RobotDescription::load(path);
  EXPECT_TRUE(std::filesystem::equivalent(d.urdf_path, kLittleDog));
  EXPECT_EQ(d.stance, r.description.stance);
  EXPECT_EQ(d.servo.kp, r.description.servo.kp);
  EXPECT_EQ(d.servo.kd, r.description.servo.kd);
  EXPECT_EQ(d.servo.armature, r.description.servo.armature);
  EXPECT_EQ(d.foot_radius, r.description.foot_radius);
  EXPECT_EQ(d.gait.period, r.description.gait.period);
  EXPECT_EQ(d.gait.swing_order, r.description.gait.swing_order);
  EXPECT_EQ(d.torque_limits, r.description.torque_limits);
  // Every joint's stance is written, in the model's joint order.
  const nlohmann::ordered_json o = nlohmann::ordered_json::parse(text);
  std::vector<std::string> written;
  for (const auto& [joint, _] : o["stance"].items()) written.push_back(joint);
  EXPECT_EQ(written, r.joint_order);
}

}  // namespace
}  // namespace legik
