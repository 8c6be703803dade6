// The contract of legik/error.hpp for text quoted in messages: control bytes and bytes that are
// not well-formed UTF-8 are escaped visibly ("\x7f"), never replaced; every loader names its file
// that way; an error of the URDF a robot description names also names the description.
// Oracles: hand-written expected strings, a UTF-8 encoder (simpler than the decoder under test)
// run over every code point, and an unescaper that must give back the original bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>

#include "legik/error.hpp"
#include "legik/urdf/robot_description.hpp"
#include "legik/urdf/terrain_file.hpp"
#include "legik/urdf/urdf_loader.hpp"
#include "support/scratch_file.hpp"

namespace legik {
namespace {

using namespace std::string_literals;  // "a\0b"s keeps the NUL

const std::string kDir = std::string(LEGIK_SOURCE_DIR) + "/robots/littledog/";

std::string hexEscapes(const std::string& bytes) {
  std::string out;
  char e[8];
  for (unsigned char c : bytes) {
    std::snprintf(e, sizeof e, "\\x%02x", c);
    out += e;
  }
  return out;
}

// UTF-8's bit layout, for any value below 2^21 (surrogates and values beyond U+10FFFF too: the
// escaper must refuse those). `length` above the shortest gives an overlong form.
std::string encode(std::uint32_t cp, int length) {
  if (length == 1) return std::string(1, static_cast<char>(cp));
  const unsigned char lead_marks[] = {0, 0, 0xc0, 0xe0, 0xf0};
  std::string out(length, '\0');
  for (int k = length - 1; k > 0; --k, cp >>= 6) out[k] = static_cast<char>(0x80 | (cp & 0x3f));
  out[0] = static_cast<char>(lead_marks[length] | cp);
  return out;
}
int shortestLength(std::uint32_t cp) { return cp < 0x80 ? 1 : cp < 0x800 ? 2 : cp < 0x10000 ? 3 : 4; }

// The inverse of printableLine for text without a backslash of its own.
std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    const char kind = s.at(++i);
    if (kind == 'n') out += '\n';
    else if (kind == 'r') out += '\r';
    else if (kind == 't') out += '\t';
    else {
      EXPECT_EQ(kind, 'x') << s;
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    }
  }
  return out;
}

TEST(MessageContract, PrintableTextPassesUnchanged) {
  std::string ascii;
  for (char c = 0x20; c < 0x7f; ++c) ascii += c;
  EXPECT_EQ(printableLine(ascii), ascii);
  for (const std::string s : {"N·m·s/rad", "kg·m²", "Ångström € 𝄞", "a\\x7f"})  // a literal backslash stays
    EXPECT_EQ(printableLine(s), s);
}

TEST(MessageContract, ControlBytesAreEscapedVisibly) {
  EXPECT_EQ(printableLine("../testb\x7fts/longdog.urdf"), "../testb\\x7fts/longdog.urdf");
  EXPECT_EQ(printableLine("one\ntwo\r\nthree\tfour"), "one\\ntwo\\r\\nthree\\tfour");
  EXPECT_EQ(printableLine("a\0b"s), "a\\x00b");
  EXPECT_EQ(printableLine("\x1b[2Jred"), "\\x1b[2Jred");
  EXPECT_EQ(printableLine("\x01\x1f"), "\\x01\\x1f");
  EXPECT_EQ(printableLine("next\xc2\x85line \xc2\x9b"), "next\\xc2\\x85line \\xc2\\x9b");  // C1: NEL, CSI
  EXPECT_EQ(printableLine("\xc2\xa0"), "\xc2\xa0");  // U+00A0, the first after C1, is kept
}

TEST(MessageContract, MalformedUtf8IsEscapedByteByByte) {
  EXPECT_EQ(printableLine("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(printableLine("a\x80z"), "a\\x80z");                  // a stray continuation byte
  EXPECT_EQ(printableLine("\xc0\xaf"), "\\xc0\\xaf");             // '/' overlong
  EXPECT_EQ(printableLine("\xe0\x80\xaf"), "\\xe0\\x80\\xaf");    // '/' overlong, 3 bytes
  EXPECT_EQ(printableLine("\xed\xa0\x80"), "\\xed\\xa0\\x80");    // a surrogate, U+D800
  EXPECT_EQ(printableLine("\xf4\x90\x80\x80"), "\\xf4\\x90\\x80\\x80");  // U+110000
  EXPECT_EQ(printableLine("\xe2\x82"), "\\xe2\\x82");              // "€" cut off at the end
  EXPECT_EQ(printableLine("\xe2\x82z\xe2\x82\xac"), "\\xe2\\x82z\xe2\x82\xac");  // cut off, then whole
}

TEST(MessageContract, EveryCodePointIsKeptOrEscapedAsTheContractSays) {
  for (std::uint32_t cp = 0; cp < 0x110000; ++cp) {
    const std::string bytes = encode(cp, shortestLength(cp));
    const bool control = cp < 0x20 || (cp >= 0x7f && cp <= 0x9f);
    const bool surrogate = cp >= 0xd800 && cp <= 0xdfff;
    const std::string expected = cp == '\n' ? "\\n" : cp == '\r' ? "\\r" : cp == '\t' ? "\\t"
                                 : control || surrogate     ? hexEscapes(bytes)
                                                            : bytes;
    ASSERT_EQ(printableLine(bytes), expected) << "U+" << std::hex << cp;
    // Every longer form of the same value is overlong: not UTF-8, every byte escaped.
    for (int length = shortestLength(cp) + 1; length <= 4; ++length)
      ASSERT_EQ(printableLine(encode(cp, length)), hexEscapes(encode(cp, length))) << "U+" << std::hex << cp << " in " << length;
  }
  for (std::uint32_t cp = 0x110000; cp < 0x200000; cp += 0x101)  // beyond Unicode
    ASSERT_EQ(printableLine(encode(cp, 4)), hexEscapes(encode(cp, 4))) << std::hex << cp;
}

TEST(MessageContract, EscapingIsIdempotentAndReversible) {
  std::mt19937 rng(23);
  std::uniform_int_distribution<int> kind(0, 3), byte(0, 255), ascii(0x20, 0x7e), length(0, 24);
  const std::string pieces[] = {"é", "€", "𝄞", "\xc2\x85", "\xed\xa0\x80", "\xf0\x9f"};
  for (int trial = 0; trial < 20000; ++trial) {
    std::string text;
    for (int n = length(rng); n > 0; --n) {
      switch (kind(rng)) {
        case 0: text += static_cast<char>(ascii(rng)); break;
        case 1: text += static_cast<char>(byte(rng) & 0x1f); break;  // a C0 control
        case 2: text += static_cast<char>(byte(rng)); break;
        default: text += pieces[byte(rng) % 6];
      }
    }
    std::erase(text, '\\');  // the one byte that is not escaped (idempotence)
    const std::string shown = printableLine(text);
    EXPECT_EQ(printableLine(shown), shown) << shown;
    EXPECT_EQ(unescape(shown), text) << shown;
    for (unsigned char c : shown) ASSERT_TRUE(c >= 0x20 && c != 0x7f) << shown;  // one line, no control byte
  }
}

TEST(MessageContract, ExceptionsCarryTheEscapedMessage) {
  EXPECT_STREQ(ModelError("f\x7f.urdf: bad").what(), "f\\x7f.urdf: bad");
  EXPECT_STREQ(InvalidArgument("--robot '\x1b': bad").what(), "--robot '\\x1b': bad");
  // A message quoting another message is not escaped twice.
  const ModelError inner("f\x7f.urdf: bad");
  EXPECT_STREQ(ModelError(std::string(inner.what()) + " (named by g\x01)").what(), "f\\x7f.urdf: bad (named by g\\x01)");
}

// Each loader names its file as the user can find it among their files.
TEST(MessageContract, LoadersNameTheFileEscaped) {
  try {
    urdf::readUrdfFile("/nonexistent/a\x7f\tb\xff.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/a\\x7f\\tb\\xff.urdf: cannot open the file");
  }
  try {
    loadTerrainFile("/nonexistent/\x1b[2J.terrain.json");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/\\x1b[2J.terrain.json: cannot open the terrain file");
  }
  try {
    RobotDescription::parse("{", "/x/\xc2\x9b" "1m.robot.json");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("/x/\\xc2\\x9b1m.robot.json: not valid JSON (", 0), 0u) << e.what();
  }
}

const char* kTwoLinks =
    R"(<link name="a"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)"
    R"(<link name="b"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)";

TEST(MessageContract, UrdfNamesAreEscapedInErrorsAndWarnings) {
  const std::string planar = std::string("<robot name=\"t\">") + kTwoLinks +
                             "<joint name=\"j\xff\" type=\"planar\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>";
  try {
    urdf::builderFromString(planar, "t.urdf");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(), "t.urdf: joint 'j\\xff': type 'planar' is not supported");
  }
  const std::string no_effort = std::string("<robot name=\"t\">") + kTwoLinks +
                                "<joint name=\"k\xc2\x85\" type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/>"
                                "<axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\"/></joint></robot>";
  const urdf::UrdfFile file = urdf::readUrdfString(no_effort, "t\x7f.urdf");
  ASSERT_EQ(file.warnings.size(), 1u);
  EXPECT_EQ(file.warnings[0], "t\\x7f.urdf: <limit> without effort or velocity, taken as unlimited, in joints: 'k\\xc2\\x85'");
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Found by fuzz/robot_description_fuzzer after 1.99 M inputs (issue 23): the DEL in the "urdf"
// path was shown as a space, so the message named no file the user has. The input is the
// committed seed fuzz/seeds/description/regression_del_in_urdf_path.robot.json.
TEST(MessageContract, RegressionDelInTheUrdfPathOfADescription) {
  const std::string text = fileText(std::string(LEGIK_SOURCE_DIR) + "/fuzz/seeds/description/regression_del_in_urdf_path.robot.json");
  ASSERT_NE(text.find("\"../testb\x7fts/longdog.urdf\""), std::string::npos) << "the seed lost its DEL";
  const std::string source = kDir + "fuzz.robot.json";  // as the fuzz target names it
  const RobotDescription d = RobotDescription::parse(text, source);
  EXPECT_EQ(d.urdf_path, kDir + "../testb\x7fts/longdog.urdf");
  const std::string expected = kDir + "../testb\\x7fts/longdog.urdf: cannot open the file (named by \"urdf\" in " + source + ")";
  try {
    d.buildModel();
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.what(), expected);
  }
  try {
    d.urdfWarnings();
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.what(), expected);
  }
}

// An error found in the URDF, here a foot on a link it lacks, names both files.
TEST(MessageContract, AnErrorOfTheNamedUrdfNamesTheDescription) {
  std::ifstream in(kDir + "littledog.robot.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["urdf"] = kDir + "littledog.urdf";
  j["legs"][2]["foot_link"] = "hl_paw\x7f";
  const std::string path = testing::writeScratchFile("paw.robot.json", j.dump());
  const RobotDescription d = RobotDescription::load(path);
  try {
    d.buildModel();
    FAIL();
  } catch (const ModelError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.rfind(kDir + "littledog.urdf: ", 0), 0u) << msg;
    EXPECT_NE(msg.find("'hl_paw\\x7f'"), std::string::npos) << msg;
    const std::string named_by = " (named by \"urdf\" in " + path + ")";
    EXPECT_EQ(msg.substr(msg.size() - std::min(msg.size(), named_by.size())), named_by) << msg;
  }
}

// Found by robot_description_fuzzer after 11.4 M inputs: a leg named "leg8" whose foot is the
// link "leg8_foot" (a URDF's own foot link gets no extra frame), on the six-legged hexapod that
// has no such link. The model's "no link or frame named" reached the user naming neither file.
TEST(MessageContract, RegressionAFootLinkNamedLikeItsLegThatTheUrdfLacks) {
  const std::string text =
      fileText(std::string(LEGIK_SOURCE_DIR) + "/fuzz/seeds/description/regression_foot_link_named_like_its_leg.robot.json");
  ASSERT_NE(text.find("\"leg8_foot\""), std::string::npos) << "the seed lost its leg8_foot";
  const std::string source = kDir + "fuzz.robot.json";  // as the fuzz target names it
  const RobotDescription d = RobotDescription::parse(text, source);
  try {
    d.buildModel();
    FAIL() << "no error";
  } catch (const ModelError& e) {
    EXPECT_EQ(std::string(e.what()), d.urdf_path + ": leg 'leg8': no link or frame named 'leg8_foot' (named by \"urdf\" in " +
                                         source + ")");
  }
}

}  // namespace
}  // namespace legik
