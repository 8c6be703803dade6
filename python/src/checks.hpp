// Argument checks the C++ API leaves to its callers (its stage functions are hot paths and
// take indices and sizes on trust). From Python a wrong index must raise, not read out of
// bounds: every check throws legik::InvalidArgument (→ ValueError) naming the value.
#pragma once

#include <string>

#include "legik/error.hpp"
#include "legik/model/configuration.hpp"
#include "legik/model/data.hpp"
#include "legik/model/model.hpp"

namespace legik::python {

inline void checkIndex(int index, int count, const char* what) {
  if (index < 0 || index >= count)
    throw InvalidArgument(std::string(what) + " index " + std::to_string(index) + " out of range [0, " +
                          std::to_string(count) + ")");
}

inline void checkSize(long size, long expected, const char* what) {
  if (size != expected)
    throw InvalidArgument(std::string(what) + " has " + std::to_string(size) + " entries, expected " +
                          std::to_string(expected));
}

// Data sized for this model (same body and frame counts).
inline void checkData(const Model& model, const Data& data) {
  if (static_cast<int>(data.body_position.size()) != model.bodyCount() ||
      static_cast<int>(data.frame_position.size()) != model.frameCount())
    throw InvalidArgument("Data was built for another model (" + std::to_string(data.body_position.size()) +
                          " bodies, " + std::to_string(data.frame_position.size()) + " frames; model '" +
                          model.name() + "' has " + std::to_string(model.bodyCount()) + " and " +
                          std::to_string(model.frameCount()) + ")");
}

inline void checkConfiguration(const Model& model, const Configuration& q) {
  checkSize(q.joints.size(), model.jointCount(), "Configuration.joints");
}

}  // namespace legik::python
