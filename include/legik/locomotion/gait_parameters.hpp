// Parameters of a static crawl on flat ground, straight ahead (+x in the world), with
// LittleDog defaults (SPEC §8, §9). Legs are indexed 0..3 in the caller's order; the LittleDog
// order is front-left 0, front-right 1, hind-left 2, hind-right 3.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <array>

namespace legik {

// World positions of the four feet, indexed by leg.
using FootPositions = std::array<Eigen::Vector3d, 4>;

// One gait cycle = four quarter-cycles; in quarter k the leg swing_order[k % 4] swings. Each
// quarter starts with a four-leg "shift" phase, (1 − swing_fraction) of the quarter, in which
// the COG moves into the next support triangle, then the swing, swing_fraction of the quarter.
struct GaitParameters {
  double period = 6.0;                        // s, one cycle (SPEC §8)
  std::array<int, 4> swing_order = {3, 1, 2, 0};  // hind-right, front-right, hind-left, front-left
  double stride = 0.08;                       // m, advance of each foot per cycle (§9)
  double lift_height = 0.025;                 // m, swing apex above the lift-off→target line (§9)
  double swing_fraction = 0.5;                // of a quarter-cycle, in (0, 1)
  double stability_margin = 0.015;            // m, min COG distance to every stance-triangle edge in a swing
  // Where the COG holds during a swing, inside the region of the triangle that keeps the
  // margin: 0 = the point of that region nearest the previous hold (least sway), 1 = the
  // incenter (largest margin). In [0, 1].
  double cog_centering = 0.5;
  // The COG plan. 0: the static plan above (the paper's): the COG itself holds in the triangle
  // during swings and moves by minimum-jerk splines in the shifts. > 0: the cart-table height
  // z_c (m) of a dynamic plan: the static plan becomes the reference of the zero-moment point,
  // and the COG is the trajectory whose ZMP c − (z_c/g) c̈ follows it exactly (Kajita et al.
  // 2003; CogTrajectory, ZmpPreview): the ZMP keeps the margins the static COG had, while the
  // COG moves early and smoothly, overlapping the swings. In [0, 1e3].
  double zmp_height = 0.0;
  int cycles = 4;  // length of the walk; afterwards the COG shifts to the feet's centre and stands
};

// The swing's share of a quarter-cycle when the user gives none, by COG plan. Static: the
// paper's 0.5, since its COG moves only in the four-leg shifts and needs their time. Dynamic:
// 0.7, since its COG moves through the swings and only the ZMP needs the shift; the longer swing
// lowers the swing foot's accelerations by (0.5 / 0.7)² = 0.51 at the same period (LittleDog,
// 1.2 s cycles: saturated ticks 28 % → 15 % for method 3, and it walks instead of falling).
inline constexpr double kStaticSwingFraction = 0.5;
inline constexpr double kDynamicSwingFraction = 0.7;
inline double defaultSwingFraction(bool dynamic_cog_plan) {
  return dynamic_cog_plan ? kDynamicSwingFraction : kStaticSwingFraction;
}

// Throws InvalidArgument naming the first bad field and its value
// (e.g. "gait: stride must be finite and > 0, got -0.1").
void validate(const GaitParameters& params);

// Throws InvalidArgument if a foot position is not finite ("gait: foot 2 position must be
// finite, got (nan, 0, 0)"); `what` names the set of feet in the message.
void validateFeet(const FootPositions& feet, const char* what);

}  // namespace legik
