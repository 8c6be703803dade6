// A whole text file as a string (for tests that compile MJCF or parse URDF text).
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace legik::testing {

inline std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace legik::testing
