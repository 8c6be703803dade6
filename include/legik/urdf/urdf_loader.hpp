// Robot models from URDF, parsed by urdfdom (legik::urdf, the loading layer above legik::core).
#pragma once

#include <string>
#include <vector>

#include "legik/model/model.hpp"
#include "legik/model/model_builder.hpp"

namespace legik::urdf {

// The URDF as a ModelBuilder, for adding frames (points of interest) before build().
// Joint order is the order of the <joint> elements in the file. A link without <inertial> is a
// massless frame. Throws ModelError "FILE: problem" on a missing file, malformed XML, a joint
// naming an unknown link, two roots, a cycle, an unsupported (floating/planar) joint, or a
// non-finite or non-physical number.
ModelBuilder builderFromFile(const std::string& path);
ModelBuilder builderFromString(const std::string& xml, const std::string& source = "<string>");

// builderFromFile(path) plus `frames`, built.
Model loadModel(const std::string& path, const std::vector<FrameSpec>& frames = {});

}  // namespace legik::urdf
