#include "legik/locomotion/gait_parameters.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "legik/error.hpp"
#include "legik/model/physical_bounds.hpp"

namespace legik {
namespace {

[[noreturn]] void fail(const std::string& message) { throw InvalidArgument("gait: " + message); }

std::string str(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

void requirePositive(const char* name, double v) {
  if (!std::isfinite(v) || !(v > 0.0)) fail(std::string(name) + " must be finite and > 0, got " + str(v));
}

// A bound from legik/model/physical_bounds.hpp: no gait of any robot goes beyond it.
void requireAtMost(const char* name, double v, double bound, const char* unit) {
  if (v > bound)
    fail(std::string(name) + " " + str(v) + " " + unit + " is beyond the " + str(bound) + " " + unit + " any robot walks");
}

}  // namespace

void validate(const GaitParameters& p) {
  requirePositive("period", p.period);
  requirePositive("stride", p.stride);
  requirePositive("lift_height", p.lift_height);
  if (!std::isfinite(p.swing_fraction) || !(p.swing_fraction > 0.0) || !(p.swing_fraction < 1.0)) {
    // A zero-length shift phase would make the COG jump between support triangles.
    fail("swing_fraction must be in (0, 1), got " + str(p.swing_fraction));
  }
  if (!std::isfinite(p.stability_margin) || p.stability_margin < 0.0) {
    fail("stability_margin must be finite and >= 0, got " + str(p.stability_margin));
  }
  if (!std::isfinite(p.cog_centering) || p.cog_centering < 0.0 || p.cog_centering > 1.0) {
    fail("cog_centering must be in [0, 1], got " + str(p.cog_centering));
  }
  if (!std::isfinite(p.zmp_height) || p.zmp_height < 0.0)
    fail("zmp_height must be finite and >= 0 (0: the static COG plan), got " + str(p.zmp_height));
  // Lengths of a robot of at most bounds::max_length; the robot-specific limits (the legs'
  // reach, the support triangles' size, the control rate) are checked by the walk.
  requireAtMost("period", p.period, bounds::max_gait_period, "s");
  requireAtMost("stride", p.stride, bounds::max_length, "m");
  requireAtMost("lift_height", p.lift_height, bounds::max_length, "m");
  requireAtMost("stability_margin", p.stability_margin, bounds::max_length, "m");
  requireAtMost("zmp_height", p.zmp_height, bounds::max_length, "m");
  if (p.cycles < 1) fail("cycles must be >= 1, got " + std::to_string(p.cycles));
  bool seen[4] = {false, false, false, false};
  bool permutation = true;
  for (int leg : p.swing_order) {
    if (leg < 0 || leg > 3 || seen[leg]) permutation = false;
    else seen[leg] = true;
  }
  if (!permutation) {
    const auto& o = p.swing_order;
    fail("swing_order must be a permutation of 0..3, got {" + std::to_string(o[0]) + ", " +
         std::to_string(o[1]) + ", " + std::to_string(o[2]) + ", " + std::to_string(o[3]) + "}");
  }
}

void validateFeet(const FootPositions& feet, const char* what) {
  for (int leg = 0; leg < 4; ++leg) {
    const Eigen::Vector3d& f = feet[leg];
    if (!f.allFinite()) {
      fail(std::string(what) + ": foot " + std::to_string(leg) + " position must be finite, got (" +
           str(f.x()) + ", " + str(f.y()) + ", " + str(f.z()) + ")");
    }
  }
}

}  // namespace legik
