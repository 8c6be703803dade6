#include "legik/locomotion/balance_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace legik {
namespace {

// s of the dynamic plan's reference samples: 1 ms resolves a minimum-jerk shift of 0.1 s with a
// linear-interpolation error below (0.1/100)² / 8 · p̈ ≈ 1e-6 m for p̈ ≈ 10 m/s².
constexpr double kZmpStep = 0.001;

// The dynamic plan solves its cart-table COG up to kZmpSettle/ω past the reference's last
// change: the held reference after it changes c there by at most e^{−32} ≈ 1e-14 of the
// reference's excursion, so the plan costs the same at the first cycle as at the hundredth.
constexpr double kZmpSettle = 32.0;

// Below this inradius (m) a region is degenerate: no interior point can be trusted.
constexpr double kDegenerate = 1e-6;

// Quintic Hermite basis on s ∈ [0, 1]: value, d/ds, d²/ds² of the three functions h_i with
// h_i^{(j)}(0) = δ_ij and every derivative up to the second zero at s = 1.
struct Hermite {
  double v[3], d1[3], d2[3];
};

Hermite fadeBasis(double s) {
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  return {{1 - 10 * s3 + 15 * s4 - 6 * s5, s - 6 * s3 + 8 * s4 - 3 * s5, 0.5 * (s2 - 3 * s3 + 3 * s4 - s5)},
          {-30 * s2 + 60 * s3 - 30 * s4, 1 - 18 * s2 + 32 * s3 - 15 * s4, 0.5 * (2 * s - 9 * s2 + 12 * s3 - 5 * s4)},
          {-60 * s + 180 * s2 - 120 * s3, -36 * s + 96 * s2 - 60 * s3, 0.5 * (2 - 18 * s + 36 * s2 - 20 * s3)}};
}

Eigen::Vector2d centroid(const FootPositions& feet) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& f : feet) c += f.head<2>();
  return c / std::max(feet.size(), 1);
}

}  // namespace

BalancePlan::BalancePlan(const BalanceSettings& settings, int leg_count, const Eigen::Vector2d& start, int max_modes,
                         double horizon)
    : settings_(settings),
      legs_(leg_count),
      pieces_(2 * static_cast<size_t>(max_modes) + 2),
      holds_(static_cast<size_t>(max_modes), start),
      start_(start) {
  degradation_.smallest_margin = settings.stability_margin;
  if (dynamic()) {
    const double omega = std::sqrt(kCartTableGravity / settings.zmp_height);
    const int capacity = static_cast<int>(std::ceil((horizon + settings.final_move + kZmpSettle / omega) / kZmpStep)) + 4;
    zmp_ = ZmpPreview(settings.zmp_height, kZmpStep, capacity);
    samples_.assign(static_cast<size_t>(capacity), start);
  }
}

double BalancePlan::plan(double now, std::span<const SupportMode> modes) {
  // Where the reference is now (kept), and the COG being followed (the dynamic plan's correction
  // matches it); before the first plan, at rest at the start.
  const bool first = !planned_;
  const Eigen::Vector2d kept = planned_ ? referenceAt(now).position : start_;
  SplinePoint2d followed;
  followed.position = start_;
  if (planned_ && dynamic()) followed = cog(now);
  const int n = std::min(static_cast<int>(modes.size()), static_cast<int>(holds_.size()));
  mode_count_ = n;
  double smallest = settings_.stability_margin;

  // Pass 1: the holds. A mode in which a leg swings rests at a hold point of its support region,
  // planned from the previous hold; the current one (the first, if a leg swings in it) keeps the
  // reference where it is. The final stand rests at the feet's centroid.
  Eigen::Vector2d previous = kept;
  tightest_ = Tightest{};
  for (int m = 0; m < n; ++m) {
    const SupportMode& mode = modes[m];
    if (mode.final_stand) {
      holds_[m] = centroid(mode.feet);
    } else if (mode.allDown(legs_)) {
      holds_[m] = previous;  // a move's target or a rest, set in pass 2
    } else if (m == 0 && planned_) {
      holds_[m] = kept;
    } else {
      const SupportPolygon region = SupportPolygon::ofFeet(mode.feet, mode.stance, soles_, mode.yaw);
      // A region with area keeps the margin up to half its inradius; a segment (two feet) up to
      // a quarter of its length from either end; a point is the hold itself.
      // The static plan needs area (the COG itself must be inside); the ZMP may rest on a line.
      const double room = region.hasArea()                      ? region.inradius()
                          : dynamic() && region.size() == 2     ? 0.5 * (region.vertex(1) - region.vertex(0)).norm()
                                                                : 0.0;
      if (room < tightest_.room) tightest_ = {room, mode.stance, mode.start};
      if (region.empty() || ((region.size() >= 2 || !dynamic()) && !(room > kDegenerate))) {
        holds_[m] = previous;
        smallest = 0.0;
      } else if (region.size() == 1) {
        holds_[m] = region.vertex(0);
        smallest = 0.0;
      } else {
        const double margin = std::min(settings_.stability_margin, 0.5 * room);
        smallest = std::min(smallest, margin);
        holds_[m] = holdPoint(region, previous, margin, settings_.cog_centering);
      }
    }
    previous = holds_[m];
  }

  // Pass 2: the pieces. A move under way at `now` (a re-plan inside an all-feet-down mode, e.g.
  // on a command change) is kept whole, so the reference stays C²; it ends at the hold it was
  // moving to. Then: an all-feet-down mode before a swing moves the reference from where it is
  // to that swing's hold over the mode (from `now` if the mode began earlier); before another
  // all-down mode it rests; the final stand moves to its hold over final_move.
  int carried = -1;
  for (int i = 0; i < piece_count_; ++i)
    if (pieces_[i].from != pieces_[i].to && pieces_[i].t0 < now && now < pieces_[i].t1) carried = i;
  Eigen::Vector2d at = kept;
  double carried_end = -std::numeric_limits<double>::infinity();
  if (carried >= 0) {
    pieces_[0] = pieces_[carried];
    piece_count_ = 1;
    at = pieces_[0].to;
    carried_end = pieces_[0].t1;
    if (n > 0 && modes[0].allDown(legs_) && !modes[0].final_stand) holds_[0] = at;
    for (int m = 1; m < n && modes[m].start < carried_end && !modes[m].allDown(legs_); ++m) holds_[m] = at;
  } else {
    piece_count_ = 0;
  }
  for (int m = 0; m < n; ++m) {
    const SupportMode& mode = modes[m];
    const double t0 = std::max({mode.start, now, carried_end}), t1 = std::max(mode.end, t0);
    if (mode.end <= carried_end) continue;  // covered by the move under way
    if (mode.final_stand) {
      const double t_end = t0 + settings_.final_move;
      pieces_[piece_count_++] = {t0, t_end, at, holds_[m]};
      pieces_[piece_count_++] = {t_end, t1, holds_[m], holds_[m]};
      at = holds_[m];
    } else if (mode.allDown(legs_) && m + 1 < n && !modes[m + 1].allDown(legs_)) {
      holds_[m] = holds_[m + 1];
      pieces_[piece_count_++] = {t0, t1, at, holds_[m]};
      at = holds_[m];
    } else if (mode.allDown(legs_)) {
      holds_[m] = at;
      pieces_[piece_count_++] = {t0, t1, at, at};
    } else {
      // A hold; after another hold without a move between (a trot's diagonals) the dynamic
      // plan's reference steps here (the static plan refuses such gaits).
      pieces_[piece_count_++] = {t0, t1, holds_[m], holds_[m]};
      at = holds_[m];
    }
  }
  if (piece_count_ == 0) pieces_[piece_count_++] = {now, now, kept, kept};
  planned_at_ = now;
  planned_ = true;
  if (smallest < settings_.stability_margin) {
    ++degradation_.reduced_margins;
    degradation_.smallest_margin = std::min(degradation_.smallest_margin, smallest);
  }

  if (dynamic()) {
    // The reference sampled from now to kZmpSettle/ω past its last change (held after it).
    double last_change = now;
    for (int i = 0; i < piece_count_; ++i)
      if (pieces_[i].from != pieces_[i].to || (i > 0 && pieces_[i].from != pieces_[i - 1].to))
        last_change = std::max(last_change, std::isfinite(pieces_[i].t1) ? pieces_[i].t1 : pieces_[i].t0);
    // Samples on one grid from the first plan's time on (each solve starts at the grid point at
    // or before `now`), so that re-plans sample the reference at the same instants.
    if (first) grid_origin_ = now;
    const double t0 = grid_origin_ + std::floor((now - grid_origin_) / kZmpStep + 1e-9) * kZmpStep;
    const double until = last_change + kZmpSettle / zmp_.omega();
    const int count = std::clamp(static_cast<int>(std::ceil((until - t0) / kZmpStep)) + 1, 2, zmp_.capacity());
    for (int k = 0; k < count; ++k) samples_[k] = referenceAt(t0 + k * kZmpStep).position;
    // The causal part of the solution followed so far (the past reference is what it was); at
    // the first plan the reference has rested at its first sample.
    const Eigen::Vector2d f0 = first ? samples_[0] : zmp_.causal(t0);
    zmp_.solve(t0, std::span<const Eigen::Vector2d>(samples_.data(), count), f0);
    const SplinePoint2d fresh = zmp_.evaluate(now);
    correction_start_ = now;
    // Over the mode that starts here (or, standing, over final_move).
    const double mode_end = n > 0 ? modes[0].end : now;
    correction_duration_ = std::isfinite(mode_end) && mode_end > now ? mode_end - now : settings_.final_move;
    correction_[0] = followed.position - fresh.position;
    correction_[1] = followed.velocity - fresh.velocity;
    correction_[2] = followed.acceleration - fresh.acceleration;
  }
  return smallest;
}

SplinePoint2d BalancePlan::referenceAt(double t) const {
  SplinePoint2d out;
  if (piece_count_ == 0) {
    out.position = start_;
    return out;
  }
  int i = 0;
  while (i + 1 < piece_count_ && !(t < pieces_[i].t1)) ++i;
  const Piece& p = pieces_[i];
  if (p.from == p.to || !(p.t1 > p.t0)) {
    out.position = t < p.t0 ? p.from : p.to;
    return out;
  }
  return QuinticSpline2d(p.from, p.to, p.t0, p.t1 - p.t0).evaluate(t);
}

SplinePoint2d BalancePlan::reference(double t) const { return referenceAt(t); }

SplinePoint2d BalancePlan::cog(double t) const {
  if (!dynamic()) return referenceAt(t);
  SplinePoint2d out = zmp_.evaluate(t);
  const double T = correction_duration_;
  const double s = (t - correction_start_) / T;
  if (s >= 0.0 && s < 1.0) {
    // c += Σ h_i(s) T^i Δ_i: position, velocity, acceleration offsets at the re-plan, faded out.
    const Hermite h = fadeBasis(s);
    for (int i = 0; i < 3; ++i) {
      const double scale = i == 0 ? 1.0 : (i == 1 ? T : T * T);
      out.position += h.v[i] * scale * correction_[i];
      out.velocity += h.d1[i] * scale / T * correction_[i];
      out.acceleration += h.d2[i] * scale / (T * T) * correction_[i];
    }
  }
  return out;
}

}  // namespace legik
