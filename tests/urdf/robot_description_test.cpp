#include "legik/urdf/robot_description.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "legik/error.hpp"
#include "support/scratch_file.hpp"

namespace legik {
namespace {

const std::string kDir = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/";

nlohmann::json littleDog() {
  std::ifstream in(kDir + "littledog.robot.json");
  return nlohmann::json::parse(in);
}

// Writes `text` beside the LittleDog URDF (so the relative "urdf" field resolves) and expects
// `call` to throw a one-line ModelError naming the file and containing `words`.
template <typename Call>
void expectError(const std::string& text, const std::string& words, Call call) {
  const std::string path = testing::writeScratchFile("bad.robot.json", text);
  try {
    call(path);
    FAIL() << "expected an error containing '" << words << "'";
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(words), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
}

std::string with(const std::function<void(nlohmann::json&)>& edit) {
  nlohmann::json j = littleDog();
  j["urdf"] = kDir + "littledog.urdf";
  edit(j);
  return j.dump();
}

auto load = [](const std::string& path) { RobotDescription::load(path); };
auto build = [](const std::string& path) {
  const RobotDescription d = RobotDescription::load(path);
  const Model m = d.buildModel();
  d.stanceJoints(m);
  d.torqueLimits(m);
};

TEST(RobotDescription, LittleDogLoads) {
  const RobotDescription d = RobotDescription::load(kDir + "littledog.robot.json");
  const Model m = d.buildModel();
  ASSERT_EQ(d.legs.size(), 4u);
  EXPECT_EQ(d.footFrames(m).size(), 4u);
  EXPECT_EQ(d.stanceJoints(m)[m.jointIndex("fl_knee")], -1.55);
  EXPECT_EQ(d.torqueLimits(m)[m.jointIndex("fl_knee")], 1.0);  // from the URDF effort
  EXPECT_EQ(d.gait.swing_order, (std::vector<int>{3, 1, 2, 0}));
}

TEST(RobotDescription, BadInputGivesAClearError) {
  try {
    RobotDescription::load("/nonexistent/robot.json");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/robot.json: cannot open the robot description");
  }
  expectError("{ \"name\": ", "not valid JSON", load);
  expectError("{ \"name\": 1e400 }", "not valid JSON", load);  // beyond double: out_of_range, not parse_error
  expectError(with([](auto& j) { j.erase("legs"); }), "missing field 'legs'", load);
  expectError(with([](auto& j) { j["foot_radius"] = -0.01; }), "'foot_radius' must be a finite positive", load);
  expectError(with([](auto& j) { j["servo"]["kp"] = "stiff"; }), "'kp' must be a number", load);
  expectError(with([](auto& j) { j["legs"][0]["foot_offset"] = {0, 0}; }), "'foot_offset' must be [x, y, z]", load);
  expectError(with([](auto& j) { j["gait"]["swing_order"] = {"hr", "xx", "hl", "fl"}; }), "unknown leg 'xx'", load);
  expectError(with([](auto& j) { j["legs"][1]["name"] = "fl"; }), "two legs named 'fl'", load);
  expectError(with([](auto& j) { j["stance"]["fl_elbow"] = 0.3; }), "stance names joint 'fl_elbow'", build);
  expectError(with([](auto& j) { j["torque_limits"] = {{"nope", 1.0}}; }), "torque_limits names unknown joint 'nope'", build);
}

TEST(RobotDescription, AbsurdNumbersGiveAClearError) {
  expectError(with([](auto& j) { j["legs"][0]["foot_offset"] = {0, 0, -1e308}; }),
              "leg 'fl': 'foot_offset' 1e+308 m is beyond the 1e+03 m any robot has", load);
  expectError(with([](auto& j) { j["foot_radius"] = 1e308; }), "field 'foot_radius' 1e+308 m is beyond", load);
  expectError(with([](auto& j) { j["servo"]["kp"] = 1e300; }), "field 'kp' 1e+300 N·m/rad is beyond the 1e+13", load);
  expectError(with([](auto& j) { j["servo"]["kd"] = 1e300; }), "field 'kd' 1e+300 N·m·s/rad is beyond", load);
  expectError(with([](auto& j) { j["servo"]["armature"] = 1e300; }), "field 'armature' 1e+300 kg·m² is beyond", load);
  expectError(with([](auto& j) { j["torque_limits"] = {{"fl_knee", 1e300}}; }), "field 'fl_knee' 1e+300 N·m is beyond", load);
  expectError(with([](auto& j) { j["friction"] = 1e6; }), "field 'friction' 1e+06", load);
  expectError(with([](auto& j) { j["gait"]["period"] = 1e308; }), "field 'period' 1e+308 s is beyond", load);
  expectError(with([](auto& j) { j["gait"]["stride"] = 1e308; }), "field 'stride' 1e+308 m is beyond", load);
  expectError(with([](auto& j) { j["gait"]["lift"] = 1e308; }), "field 'lift' 1e+308 m is beyond", load);
  expectError(with([](auto& j) { j["gait"]["margin"] = 1e308; }), "field 'margin' 1e+308 m is beyond", load);
  expectError(with([](auto& j) { j["stance"]["fl_knee"] = 1e308; }), "stance angle of 'fl_knee' 1e+308 rad is beyond", load);
  // Within the bound of any robot, outside this joint's URDF limits [-3.1, 1].
  expectError(with([](auto& j) { j["stance"]["fl_knee"] = 2.0; }), "stance angle 2 of joint 'fl_knee' is outside its limits [-3.1, 1]", build);
  expectError(with([](auto& j) { j["gait"]["swing_order"] = {"hr", "hr", "hl", "fl"}; }), "names leg 'hr' twice", load);
  expectError(with([](auto& j) { j["gait"]["swing_order"] = {"hr", "fl"}; }), "must name every leg once", load);
  expectError(with([](auto& j) { j["gait"]["swing_order"] = "hr"; }), "'swing_order' must list leg names", load);
}

// "servo": {..., "prismatic": {...}}: the prismatic joints' own gains (N/m, N·s/m, kg), the
// revolute joints keep the top-level ones; without the block every joint has the top-level ones.
TEST(RobotDescription, PrismaticServoBlockGivesTheSlidesTheirOwnGains) {
  const std::string testbots = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/";
  nlohmann::json j = nlohmann::json::parse(std::ifstream(testbots + "hexapod.robot.json"));
  j["urdf"] = testbots + "hexapod.urdf";
  j["servo"] = {{"kp", 20.0}, {"kd", 0.5}, {"armature", 0.002}};
  const RobotDescription plain = RobotDescription::parse(j.dump(), "plain.robot.json");
  EXPECT_FALSE(plain.servo.prismatic.has_value());
  j["servo"]["prismatic"] = {{"kp", 1.1e4}, {"kd", 160.0}, {"armature", 0.57}};
  const RobotDescription slides = RobotDescription::parse(j.dump(), "slides.robot.json");
  ASSERT_TRUE(slides.servo.prismatic.has_value());
  EXPECT_EQ(slides.servo.prismatic->kp, 1.1e4);
  EXPECT_EQ(slides.servo.prismatic->kd, 160.0);
  EXPECT_EQ(slides.servo.prismatic->armature, 0.57);
  j["servo"]["prismatic"].erase("armature");
  EXPECT_EQ(RobotDescription::parse(j.dump(), "no_armature.robot.json").servo.prismatic->armature, 0.0);

  const Model m = slides.buildModel();
  const JointServoGains with = slides.servo.perJoint(m), without = plain.servo.perJoint(m);
  ASSERT_EQ(with.kp.size(), m.jointCount());
  int prismatic = 0;
  for (int k = 0; k < m.jointCount(); ++k) {
    const bool slide = m.body(Model::bodyOfJoint(k)).joint_type == JointType::Prismatic;
    prismatic += slide;
    EXPECT_EQ(with.kp[k], slide ? 1.1e4 : 20.0) << m.jointName(k);
    EXPECT_EQ(with.kd[k], slide ? 160.0 : 0.5) << m.jointName(k);
    EXPECT_EQ(with.armature[k], slide ? 0.57 : 0.002) << m.jointName(k);
    EXPECT_EQ(without.kp[k], 20.0) << m.jointName(k);
    EXPECT_EQ(without.kd[k], 0.5) << m.jointName(k);
    EXPECT_EQ(without.armature[k], 0.002) << m.jointName(k);
  }
  EXPECT_EQ(prismatic, 2);  // leg1_slide, leg4_slide
}

TEST(RobotDescription, BadPrismaticServoGivesAClearError) {
  expectError(with([](auto& j) { j["servo"]["prismatic"] = 1000; }), "'servo': 'prismatic' must be {\"kp\"", load);
  expectError(with([](auto& j) { j["servo"]["prismatic"] = {{"kd", 1.0}}; }), "'servo': 'prismatic': missing field 'kp'", load);
  expectError(with([](auto& j) { j["servo"]["prismatic"] = {{"kp", 1000.0}}; }), "'servo': 'prismatic': missing field 'kd'",
              load);
  expectError(with([](auto& j) { j["servo"]["prismatic"] = {{"kp", 0.0}, {"kd", 1.0}}; }),
              "'servo': 'prismatic': field 'kp' must be a finite positive number", load);
  expectError(with([](auto& j) { j["servo"]["prismatic"] = {{"kp", 1000.0}, {"kd", -1.0}}; }),
              "'servo': 'prismatic': field 'kd' must be a finite non-negative number", load);
  expectError(with([](auto& j) { j["servo"]["prismatic"] = {{"kp", 1e300}, {"kd", 1.0}}; }),
              "'servo': 'prismatic': field 'kp' 1e+300 N/m is beyond the 1e+13 N/m", load);
  expectError(with([](auto& j) { j["servo"]["prismatic"] = {{"kp", 1000.0}, {"kd", 1e300}}; }),
              "'servo': 'prismatic': field 'kd' 1e+300 N·s/m is beyond the 1e+13 N·s/m", load);
  expectError(with([](auto& j) { j["servo"]["prismatic"] = {{"kp", 1000.0}, {"kd", 1.0}, {"armature", 1e300}}; }),
              "'servo': 'prismatic': field 'armature' 1e+300 kg is beyond the 1e+06 kg", load);
}

TEST(RobotDescription, ParsesTextAsLoadReadsTheFile) {
  std::ifstream in(kDir + "littledog.robot.json");
  std::stringstream text;
  text << in.rdbuf();
  const RobotDescription parsed = RobotDescription::parse(text.str(), kDir + "littledog.robot.json");
  const RobotDescription loaded = RobotDescription::load(kDir + "littledog.robot.json");
  EXPECT_EQ(parsed.urdf_path, loaded.urdf_path);
  EXPECT_EQ(parsed.stance, loaded.stance);
  EXPECT_EQ(parsed.gait.swing_order, loaded.gait.swing_order);
  EXPECT_EQ(parsed.servo.armature, loaded.servo.armature);
}

TEST(RobotDescription, UnknownFootLinkIsReported) {
  nlohmann::json j = littleDog();
  j["urdf"] = kDir + "littledog.urdf";
  j["legs"][2]["foot_link"] = "hl_paw";
  const std::string path = testing::writeScratchFile("paw.robot.json", j.dump());
  const RobotDescription d = RobotDescription::load(path);
  try {
    d.buildModel();
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("link 'hl_paw' not found"), std::string::npos) << e.what();
  }
}

// Flat-foot contacts, on the biped testbot (two legs, four-corner soles).
const std::string kTestbots = std::string(LEGIK_SOURCE_DIR) + "/robots/testbots/";

std::string biped(const std::function<void(nlohmann::json&)>& edit) {
  std::ifstream in(kTestbots + "bipedbot.robot.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["urdf"] = kTestbots + "bipedbot.urdf";
  edit(j);
  return j.dump();
}

TEST(RobotDescription, FlatSoleLoadsWithItsPointsInTheFootLinksFrame) {
  const std::string path = testing::writeScratchFile("biped.robot.json", biped([](auto&) {}));
  const RobotDescription d = RobotDescription::load(path);
  ASSERT_EQ(d.legs.size(), 2u);
  for (const LegDescription& leg : d.legs) {
    EXPECT_TRUE(leg.contact.isFlat()) << leg.name;
    ASSERT_EQ(leg.contact.sole.size(), 4u);
    // The file's corners, read as written, and the same corners relative to the foot frame
    // at foot_offset (0.03, 0, -0.05).
    EXPECT_EQ(leg.contact.sole[0], Eigen::Vector3d(0.14, -0.06, -0.05));
    EXPECT_EQ(leg.contact.sole[2], Eigen::Vector3d(-0.08, 0.06, -0.05));
    const std::vector<Eigen::Vector3d> in_foot = leg.solePointsInFootFrame();
    EXPECT_LT((in_foot[0] - Eigen::Vector3d(0.11, -0.06, 0.0)).norm(), 1e-15) << in_foot[0].transpose();
    EXPECT_LT((in_foot[2] - Eigen::Vector3d(-0.11, 0.06, 0.0)).norm(), 1e-15) << in_foot[2].transpose();
  }
  // "point" (either spelling) and no "contact" at all are today's point feet.
  const RobotDescription little = RobotDescription::load(kDir + "littledog.robot.json");
  for (const LegDescription& leg : little.legs) {
    EXPECT_FALSE(leg.contact.isFlat());
    EXPECT_TRUE(leg.contact.sole.empty());
    EXPECT_TRUE(leg.solePointsInFootFrame().empty());
  }
  for (const nlohmann::json& point : {nlohmann::json("point"), nlohmann::json{{"kind", "point"}}}) {
    const std::string text = with([&](auto& j) { j["legs"][0]["contact"] = point; });
    const RobotDescription d2 = RobotDescription::parse(text, kDir + "point.robot.json");
    EXPECT_FALSE(d2.legs[0].contact.isFlat());
  }
}

TEST(RobotDescription, BadSoleGivesAClearError) {
  using nlohmann::json;
  auto sole = [](json points) { return [points](json& j) { j["legs"][1]["contact"]["sole"] = points; }; };
  expectError(biped(sole(json::array({{0.1, 0.05, 0}, {0.1, -0.05, 0}}))), "leg 'r': a flat sole needs at least 3 points, got 2", load);
  expectError(biped(sole(json::array({{0.1, 0, 0}, {0, 0, 0}, {-0.1, 0, 0}, {0.2, 0, 0}}))),
              "leg 'r': the sole's points are collinear", load);
  // Collinear along an oblique line, and all at one point.
  expectError(biped(sole(json::array({{0.1, 0.1, -0.05}, {0, 0, -0.05}, {-0.2, -0.2, -0.05}}))), "collinear", load);
  expectError(biped(sole(json::array({{0.1, 0.1, 0}, {0.1, 0.1, 0}, {0.1, 0.1, 0}}))), "collinear", load);
  expectError(biped(sole(json::array({{0.1, 0.05, 0}, {0.1, -0.05, 0}, {0.1, 0}}))), "leg 'r': sole point 2 must be [x, y, z]", load);
  expectError(biped(sole(json::array({{0.1, 0.05, 0}, {0.1, "y", 0}, {0, 0, 0}}))), "leg 'r': sole point 1 must be finite numbers", load);
  expectError(biped(sole(json::array({{0.1, 0.05, 0}, {0.1, -0.05, 1e308}, {0, 0, 0}}))),
              "leg 'r': sole point 1 1e+308 m is beyond the 1e+03 m any robot has", load);
  // JSON has no NaN or infinity; a number beyond double is refused by the parser itself.
  expectError(R"({"name": "x", "legs": [{"name": "l", "foot_link": "a", "foot_offset": [0, 0, 0],
                 "contact": {"kind": "flat", "sole": [[0, 0, 1e400], [1, 0, 0], [0, 1, 0]]}}]})",
              "not valid JSON", load);
  expectError(biped([](json& j) { j["legs"][0]["contact"]["kind"] = "blob"; }), "leg 'l': unknown contact kind 'blob'", load);
  expectError(biped([](json& j) { j["legs"][0]["contact"] = "flat"; }), "leg 'l': 'contact' must be \"point\" or", load);
  expectError(biped([](json& j) { j["legs"][0]["contact"] = 3; }), "leg 'l': 'contact' must be", load);
  expectError(biped([](json& j) { j["legs"][0]["contact"].erase("sole"); }), "leg 'l': a flat contact needs 'sole'", load);
  expectError(biped([](json& j) { j["legs"][0]["contact"]["kind"] = "point"; }), "leg 'l': a point contact has no 'sole'", load);
  // A "foot" given as a URDF <frame> has no link frame to put the sole in.
  expectError(biped([](json& j) {
                j["legs"][0].erase("foot_link");
                j["legs"][0].erase("foot_offset");
                j["legs"][0]["foot"] = "l_sole_frame";
              }),
              "leg 'l': a flat contact needs 'foot_link' and 'foot_offset'", load);
  // Two point feet give no support polygon; two soles do (the good file above).
  expectError(biped([](json& j) {
                j["legs"][0].erase("contact");
                j["legs"][1].erase("contact");
              }),
              "the legs give 2 contact points; standing needs at least three", load);
  expectError(with([](json& j) { j["legs"] = json::array(); }), "'legs' must list the legs", load);
}

}  // namespace
}  // namespace legik
