// A gait as data (SPEC §11): a cycle time T and, per leg, the phase φ_i ∈ [0, 1) of the cycle at
// which it lifts off and the share s_i ∈ (0, 1) of the cycle it swings (its duty factor is
// β_i = 1 − s_i). Leg i's k-th swing spans [(k + φ_i) T, (k + φ_i + s_i) T) of gait time. Every
// gait the project names is one of these: the paper's crawl, the hexapod's wave and tripod, the
// trots, the pace and the bound; the controller never branches on a gait's name.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "legik/locomotion/legs.hpp"

namespace legik {

struct GaitPattern {
  std::string name = "crawl";
  double period = 6.0;                 // s, one cycle T
  FixedVector<double, kMaxLegs> lift_off;  // φ_i: phase of leg i's lift-off in its cycle, [0, 1)
  FixedVector<double, kMaxLegs> swing;     // s_i: its swing's share of the cycle, (0, 1)

  int legCount() const { return lift_off.size(); }
  double duty(int leg) const { return 1.0 - swing[leg]; }
  // s of leg i's swing and stance (the rest of the cycle).
  double swingDuration(int leg) const { return swing[leg] * period; }
  double stanceDuration(int leg) const { return (1.0 - swing[leg]) * period; }
  // The fewest legs in stance at any moment of a cycle (3 for the crawl, 2 for a trot).
  int minimumStanceLegs() const;
};

// The legs' places, for the presets: each leg's nominal foot position in the robot's heading
// frame (x forward, y left), e.g. the stance feet relative to the COG.
using Footprint = std::span<const Eigen::Vector2d>;

// The crawl (SPEC §8) and the hexapod's wave (one leg at a time): the cycle is N slots of T/N,
// in slot k leg order[k] stands for (1 − f) of the slot (a "shift" with every foot down) and
// swings for f of it, i.e. φ = (k + 1 − f)/N, s = f/N. With LittleDog's order (hr, fr, hl, fl)
// and f = 0.5 this is the paper's crawl exactly. `order`: a permutation of the legs.
GaitPattern oneLegAtATime(std::string name, double period, std::span<const int> order, double swing_fraction);

// Two groups of legs in antiphase: each half-cycle is a shift of (1/2 − s) T with every foot
// down, then group h (0, then 1) swings for s T; s = 1/2 leaves no shift (a trot's diagonals,
// a tripod's triangles, in direct alternation). `group[i]`: 0 or 1.
GaitPattern twoGroups(std::string name, double period, std::span<const int> group, double swing_share);

// The named presets (SPEC §11), laid out by `footprint` (front/hind by x within each side,
// left/right by the sign of y):
//   crawl, wave     one leg at a time in `order` (see oneLegAtATime), swing fraction f;
//   walking_trot    diagonal pairs, duty 0.6 (s = 0.4);       trot   diagonal pairs, duty 0.5;
//   pace            lateral pairs (left, right), duty 0.5;    bound  front pair, hind pair, duty 0.5;
//   tripod          six legs: front and hind of one side with the middle of the other, duty 0.6
//                   (s = 0.4: a shift with every foot down between the triangles, for the static COG plan);
//   stand           no swings.
// Throws InvalidArgument naming the gait and the reason (an unknown name, a pair gait on a robot
// without two legs per side, a tripod without six legs).
GaitPattern gaitPreset(std::string_view name, double period, Footprint footprint, std::span<const int> order,
                       double swing_fraction);
// The names gaitPreset knows, for messages and --help.
const std::vector<std::string>& gaitPresetNames();

// A gait from explicit phases and swing shares (one per leg): `legik walk --gait-phases`.
GaitPattern customGait(double period, std::span<const double> lift_off, std::span<const double> swing);

// Throws InvalidArgument ("gait 'trot': leg 2's swing share must be in (0, 1), got 1.5") on a
// non-finite or out-of-range period, phase or share, or a leg count outside [1, kMaxLegs], or a
// leg that swings twice at once (φ + s spanning more than a cycle cannot happen: s < 1).
void validate(const GaitPattern& pattern);

}  // namespace legik
