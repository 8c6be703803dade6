#include "legik/urdf/robot_description.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <fstream>
#include <nlohmann/json.hpp>

#include "legik/error.hpp"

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
  const std::string path = (std::filesystem::temp_directory_path() / "legik_bad.robot.json").string();
  std::ofstream(path) << text;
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
  expectError(with([](auto& j) { j.erase("legs"); }), "missing field 'legs'", load);
  expectError(with([](auto& j) { j["foot_radius"] = -0.01; }), "'foot_radius' must be a finite positive", load);
  expectError(with([](auto& j) { j["servo"]["kp"] = "stiff"; }), "'kp' must be a number", load);
  expectError(with([](auto& j) { j["legs"][0]["foot_offset"] = {0, 0}; }), "'foot_offset' must be [x, y, z]", load);
  expectError(with([](auto& j) { j["gait"]["swing_order"] = {"hr", "xx", "hl", "fl"}; }), "unknown leg 'xx'", load);
  expectError(with([](auto& j) { j["legs"][1]["name"] = "fl"; }), "two legs named 'fl'", load);
  expectError(with([](auto& j) { j["stance"]["fl_elbow"] = 0.3; }), "stance names joint 'fl_elbow'", build);
  expectError(with([](auto& j) { j["torque_limits"] = {{"nope", 1.0}}; }), "torque_limits names unknown joint 'nope'", build);
}

TEST(RobotDescription, UnknownFootLinkIsReported) {
  nlohmann::json j = littleDog();
  j["urdf"] = kDir + "littledog.urdf";
  j["legs"][2]["foot_link"] = "hl_paw";
  const std::string path = (std::filesystem::temp_directory_path() / "legik_paw.robot.json").string();
  std::ofstream(path) << j.dump();
  const RobotDescription d = RobotDescription::load(path);
  try {
    d.buildModel();
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("link 'hl_paw' not found"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace legik
