// The exceptions legik throws on bad input. Messages say what, where and why, on one line.
#pragma once

#include <stdexcept>
#include <string>

namespace legik {

// A model that cannot be built or a name the model does not have.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A parameter out of its domain (NaN, negative gain, impossible gait setting, ...).
class InvalidArgument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace legik
