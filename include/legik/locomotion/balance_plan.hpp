// The COG plan of every gait (SPEC §8, §10, §11): from the contact modes ahead (the intervals of
// constant stance set, with where the feet stand in each), a reference that rests, during every
// mode in which a leg swings, at a hold point of that mode's support region with the stability
// margin, and moves between holds by minimum-jerk splines in the modes with every foot down.
//
//  - Static plan (the paper's): the COG is that reference; it is C², the body advances only in
//    the all-feet-down modes, and the COG never leaves the support region of a swing. It needs
//    support regions with area in every swing (three or more feet, or a flat foot).
//  - Dynamic plan (zmp_height = z_c > 0): the reference is the zero-moment point's, and the COG
//    the cart-table trajectory whose ZMP follows it (ZmpPreview; Kajita et al. 2003): the ZMP keeps
//    the margins the static COG had, and line or point supports (a trot's diagonals, a biped's
//    single support) are allowed: there the reference rests on the segment, away from its ends.
//
// The plan is receding: plan(now, modes) re-plans from `now` to the end of the modes it is given
// (a horizon of the gait's choosing), keeping where the reference is at `now` (the hold it rests
// at, or the point its current move started from), so re-planning at a mode boundary is C² for
// the static plan; the dynamic plan's new COG differs from the one being followed by a little at
// `now`, and a quintic correction matching position, velocity and acceleration there fades to
// zero over the mode that starts at `now` (its ZMP departs from the reference by that
// correction's cart-table ZMP). Allocation-free after construction; plan() never throws.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <limits>
#include <span>
#include <vector>

#include "legik/locomotion/legs.hpp"
#include "legik/locomotion/quintic_spline.hpp"
#include "legik/locomotion/support_polygon.hpp"
#include "legik/locomotion/zmp_preview.hpp"

namespace legik {

// One interval of constant contacts: `stance` stand at feet[leg] from start to end (s).
struct SupportMode {
  double start = 0.0;
  double end = std::numeric_limits<double>::infinity();
  LegSet stance;
  FootPositions feet;  // every leg's position in this mode (a swinging leg: where it will land)
  double yaw = 0.0;    // the heading in this mode: flat soles lie level, turned by it
  // A stand that ends the plan (after a walk, or while no command asks to walk): the reference
  // moves to the feet's centroid over BalanceSettings::final_move, then rests there. A stand
  // before a cycle starts holds the reference where it is.
  bool final_stand = false;
  // Which legs swing in it: every leg of the robot not in `stance`.
  bool allDown(int legs) const { return stance == LegSet::all(legs); }
};

struct BalanceSettings {
  double stability_margin = 0.015;  // m, from the support region's boundary in every swing
  double cog_centering = 0.5;       // hold point: 0 nearest the previous, 1 the region's centre
  double zmp_height = 0.0;          // m, the cart-table z_c; 0: the static plan
  double final_move = 0.75;         // s, the move to the final stand point
};

// What the last plan() had to give up instead of throwing.
struct BalanceDegradation {
  int reduced_margins = 0;       // holds whose region could not keep the full margin
  double smallest_margin = 0.0;  // m, over all plans so far
};

class BalancePlan {
 public:
  BalancePlan() = default;
  // `start`: the COG xy before the walk, at rest; `leg_count`: the robot's legs;
  // `max_modes`: the most modes a plan() will be given; `horizon`: the longest span (s) from
  // `now` to the last mode's start that plan() will see (sizes the dynamic plan's samples).
  // Allocates here only.
  BalancePlan(const BalanceSettings& settings, int leg_count, const Eigen::Vector2d& start, int max_modes,
              double horizon);

  // Flat feet's sole outlines (empty for point feet, the default): their regions are the soles'.
  void setSoles(const SoleOutlines& soles) { soles_ = soles; }

  // Re-plans from `now` over `modes` (in time order, contiguous, the first containing `now`,
  // the last open-ended or followed by nothing the plan must know). Returns the smallest margin
  // planned (m). Never throws.
  double plan(double now, std::span<const SupportMode> modes);

  // Desired COG xy (world), velocity and acceleration at t ≥ the last plan's `now`; C² in t
  // within a plan.
  SplinePoint2d cog(double t) const;
  // The reference at t: the static plan's COG, the dynamic plan's ZMP.
  SplinePoint2d reference(double t) const;
  bool dynamic() const { return settings_.zmp_height > 0.0; }
  double omega() const { return zmp_.omega(); }
  const BalanceSettings& settings() const { return settings_; }
  const BalanceDegradation& degradation() const { return degradation_; }

  // The tightest support region of the last plan's swings: its room (a region's inradius, a
  // segment's half length), its stance and its start; room = +∞ when no leg swings.
  struct Tightest {
    double room = std::numeric_limits<double>::infinity();
    LegSet stance;
    double start = 0.0;
  };
  const Tightest& tightest() const { return tightest_; }

  // The hold planned for each mode of the last plan (the region's hold point, or for an
  // all-feet-down mode the point its move ends at), in the order given.
  std::span<const Eigen::Vector2d> holds() const { return {holds_.data(), static_cast<size_t>(mode_count_)}; }

 private:
  // The reference's pieces from `now` on: a rest at `from` (to == from) or a minimum-jerk move
  // from `from` to `to` over [t0, t1].
  struct Piece {
    double t0, t1;
    Eigen::Vector2d from, to;
  };
  SplinePoint2d referenceAt(double t) const;

  BalanceSettings settings_;
  SoleOutlines soles_{};
  int legs_ = 0;
  std::vector<Piece> pieces_;  // capacity 2 · max_modes + 2
  int piece_count_ = 0;
  std::vector<Eigen::Vector2d> holds_;
  int mode_count_ = 0;
  double planned_at_ = -std::numeric_limits<double>::infinity();
  bool planned_ = false;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  BalanceDegradation degradation_;
  Tightest tightest_;
  // Dynamic plan: the reference sampled every kZmpStep from the last plan's time, the
  // cart-table solution, and the correction fading from the last plan (time, duration, offsets
  // of c, ċ, c̈).
  std::vector<Eigen::Vector2d> samples_;
  ZmpPreview zmp_;
  double grid_origin_ = 0.0;
  double correction_start_ = 0.0, correction_duration_ = 1.0;
  Eigen::Vector2d correction_[3] = {Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
};

}  // namespace legik
