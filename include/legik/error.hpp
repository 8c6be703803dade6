// The exceptions legik throws on bad input. Messages say what, where and why, on one line.
#pragma once

#include <stdexcept>
#include <string>

namespace legik {

// A message on one line: names and values quoted from the input (a URDF attribute, a JSON
// key, urdfdom's own message) may hold line breaks or other control characters; a newline
// becomes "\n", any other control character a space (found by fuzz/urdf_fuzzer).
inline std::string oneLine(std::string text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') text.replace(i++, 1, "\\n");
    else if (c < 0x20 || c == 0x7f) text[i] = ' ';
  }
  return text;
}

// A model that cannot be built or a name the model does not have.
class ModelError : public std::runtime_error {
 public:
  explicit ModelError(const std::string& what) : std::runtime_error(oneLine(what)) {}
};

// A parameter out of its domain (NaN, negative gain, impossible gait setting, ...).
class InvalidArgument : public std::invalid_argument {
 public:
  explicit InvalidArgument(const std::string& what) : std::invalid_argument(oneLine(what)) {}
};

}  // namespace legik
