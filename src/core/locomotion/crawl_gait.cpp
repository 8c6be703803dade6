#include "legik/locomotion/crawl_gait.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "legik/error.hpp"

namespace legik {
namespace {

Eigen::Vector2d centroidXy(const FootPositions& feet) {
  Eigen::Vector2d c = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& f : feet) c += 0.25 * f.head<2>();
  return c;
}

// Whether `leg` is a front leg: its foot ahead of the feet's centroid (x, the walking direction).
bool isFrontLeg(const FootPositions& feet, int leg) { return feet[leg].x() > centroidXy(feet).x(); }

double meanHeight(const FootPositions& feet) {
  double z = 0.0;
  for (const Eigen::Vector3d& f : feet) z += 0.25 * f.z();
  return z;
}

// The fore-aft slope dz/dx of the feet: the least-squares line z = a + b x through them.
double foreAftSlope(const FootPositions& feet) {
  double mx = 0.0, mz = 0.0;
  for (const Eigen::Vector3d& f : feet) {
    mx += 0.25 * f.x();
    mz += 0.25 * f.z();
  }
  double sxx = 0.0, sxz = 0.0;
  for (const Eigen::Vector3d& f : feet) {
    sxx += (f.x() - mx) * (f.x() - mx);
    sxz += (f.x() - mx) * (f.z() - mz);
  }
  return sxx > 1e-12 ? sxz / sxx : 0.0;
}

// The step-over's default timing: the terrain's, or a rise of 0.45 for a foot changing height
// by more than 5 cm (the barrier, the mesa), so that it drops in 0.34 s rather than 0.23 s:
// measured on the mesa with method 1, a 10.7 cm drop in 0.23 s unloaded the diagonal hind foot
// and the body fell 4 cm onto it. The horizontal motion starts halfway up either way.
StepOverTiming defaultTiming(const GaitTerrain& terrain, const Eigen::Vector3d& start, const Eigen::Vector3d& target) {
  const double rise =
      std::abs(target.z() - start.z()) > 0.05 ? std::max(terrain.swing.timing.rise, 0.45) : terrain.swing.timing.rise;
  return {rise, 0.5 * rise};
}

// A step down: a foot whose target is lower than its lift-off point by more than this (the
// mesa's 10.7 cm, not the barrier's 6 cm, which the legs reach without the rules below: applied
// there they made torque mode fall on the barrier at 6 s with method 3, 72 % of the way).
constexpr double kStepDown = 0.08;

// On a step down the legs' reach decides, not the ground (measured on the mesa, method 1, whose
// swing task outranks the COG: an unreachable target pulls the body down onto the other legs).
// A hind foot stepping down lands about 0.1 m ahead of its hip (the COG holds over the front feet
// and the other hind foot, which still stands on the high side, its hip ≥ ~5 cm above that foot
// for its knee's torque), so its hip cannot also be low enough for the lower foothold: with the
// foothold 3.8 cm past the mesa's edge the leg was stretched to 0.172 m (its reach 0.177 m), the
// body sank 4.7 cm and the standing hind knee saturated, and method 1 fell at 45.9 s. Two
// footholds move that landing back under the hip:
//  - a front foot stepping down aims StepDownRules::front_reach (4 cm) further ahead (front legs reach forward),
//    so the triangles of the next swings, and the COG holds in them, lie further ahead;
//  - a hind foot stepping down may land StepDownRules::hind_wall_radius (2 cm) from a wall's foot instead of
//    FootholdOptions::wall_radius: the foot sphere (1.03 cm) still clears the riser by 1 cm on its
//    vertical descent, and the landing moves 1.5 cm nearer its hip.
// Then the base pitches at least StepDownRules::front_pitch (0.25 rad) nose down while a front foot steps down:
// the front hip, lowered by 0.101 m · sin(pitch), reaches a target now further ahead (at the
// 0.15 rad terrain clamp the front leg was stretched to 0.171 m and the walk fell at 39.6 s).

}  // namespace

CrawlGait::CrawlGait(const GaitParameters& params, const FootPositions& feet)
    : CrawlGait(params, feet, centroidXy(feet)) {}

CrawlGait::CrawlGait(const GaitParameters& params, const FootPositions& feet, const Eigen::Vector2d& cog_start)
    : CrawlGait(params, feet, cog_start, nullptr) {}

CrawlGait::CrawlGait(const GaitParameters& params, const FootPositions& feet, const Eigen::Vector2d& cog_start,
                     const GaitTerrain& terrain)
    : CrawlGait(params, feet, cog_start, &terrain) {}

CrawlGait::CrawlGait(const GaitParameters& params, const FootPositions& feet, const Eigen::Vector2d& cog_start,
                     const GaitTerrain* terrain)
    : schedule_(params),
      nominal_(schedule_.quarterCount() + 1, feet),
      feet_(nominal_),
      scratch_(feet_),
      cog_(schedule_, cog_start),
      terrain_(terrain ? *terrain : GaitTerrain{}),
      on_terrain_(terrain != nullptr),
      apex_(schedule_.quarterCount(), 0.0),
      timing_(schedule_.quarterCount()),
      height_(schedule_.quarterCount() + 2, 0.0),
      pitch_(schedule_.quarterCount() + 2, 0.0) {
  validateFeet(feet, "initial feet");
  if (!cog_start.allFinite()) {
    std::ostringstream os;
    os << "gait: cog_start must be finite, got (" << cog_start.x() << ", " << cog_start.y() << ")";
    throw InvalidArgument(os.str());
  }
  for (int n = 0; n < schedule_.quarterCount(); ++n) {
    nominal_[n + 1] = nominal_[n];
    nominal_[n + 1][schedule_.swingLeg(n)].x() += schedule_.parameters().stride;  // flat ground, straight ahead
  }
  if (on_terrain_) chooseFootholds(feet);
  cog_.requireMargin(0, nominal_);  // validation: the walk itself only degrades
  degradation_.smallest_margin = params.stability_margin;
  replan(-std::numeric_limits<double>::infinity(), feet);  // before the walk
  if (on_terrain_) planApexes(0, schedule_.quarterCount());
  last_phase_ = -1;
}

void CrawlGait::chooseFootholds(const FootPositions& feet) {
  const int q_count = schedule_.quarterCount();
  const GaitParameters& p = schedule_.parameters();
  const HeightMap& map = terrain_.map;
  terrain_.swing.min_lift = p.lift_height;
  for (int n = 0; n < q_count; ++n) {
    const int leg = schedule_.swingLeg(n);
    nominal_[n + 1] = nominal_[n];
    // The k-th swing of a leg aims one stride per cycle ahead of where it started (no drift
    // from earlier choices); the foot centre keeps its height above the ground.
    const Eigen::Vector2d ideal = feet[leg].head<2>() + Eigen::Vector2d((n / 4 + 1) * p.stride, 0.0);
    const double above = feet[leg].z() - map.height(feet[leg].head<2>());
    // Each support triangle is checked once, when its newest foothold is chosen: the triangle
    // of quarter n + 1 holds this swing's foothold and three already chosen.
    const auto keepsMargin = [&](const Eigen::Vector3d& c) {
      if (n + 1 >= q_count) return true;  // the final stand has all four feet
      FootPositions f = nominal_[n + 1];
      f[leg] = c;
      return inradius(supportTriangle(f, schedule_.swingLeg(n + 1))) >= p.stability_margin;
    };
    // A step down (judged at the nominal foothold): see StepDownRules above.
    FootholdOptions options = terrain_.footholds;
    Eigen::Vector2d aim = ideal;
    const StepDownRules& rules = terrain_.step_down;
    if (rules.enabled && nominal_[n][leg].z() - (map.height(ideal) + above) > kStepDown) {
      if (isFrontLeg(feet, leg))
        aim.x() += rules.front_reach;
      else
        options.wall_radius = std::min(options.wall_radius, rules.hind_wall_radius);
    }
    const std::optional<Eigen::Vector3d> chosen = chooseFoothold(map, aim, options, keepsMargin);
    if (!chosen) {
      std::ostringstream os;
      os << "terrain: no flat foothold that keeps the COG margin within (" << terrain_.footholds.search_forward << ", "
         << terrain_.footholds.search_sideways << ") m of leg " << leg << "'s nominal foothold (" << ideal.x() << ", "
         << ideal.y() << ") in quarter " << n;
      throw InvalidArgument(os.str());
    }
    nominal_[n + 1][leg] = Eigen::Vector3d(chosen->x(), chosen->y(), chosen->z() + above);
  }
  // Posture holds: index n + 1 is the swing of quarter n, planned from the stance after it.
  const double z0 = meanHeight(nominal_[0]), slope0 = foreAftSlope(nominal_[0]);
  for (int k = 1; k <= q_count + 1; ++k) {
    const FootPositions& f = nominal_[std::min(k, q_count)];
    height_[k] = meanHeight(f) - z0;
    // Nose up (a negative rotation about +y) as the feet climb ahead.
    pitch_[k] = std::clamp(-std::atan(foreAftSlope(f)) + std::atan(slope0), -terrain_.max_pitch, terrain_.max_pitch);
    if (k > q_count) continue;
    const int leg = schedule_.swingLeg(k - 1);
    if (terrain_.step_down.enabled && isFrontLeg(feet, leg) && nominal_[k - 1][leg].z() - f[leg].z() > kStepDown)
      pitch_[k] = std::max(pitch_[k], terrain_.step_down.front_pitch);
  }
}

void CrawlGait::planApexes(int from, int until) {
  for (int n = std::max(from, 0); n < std::min(until, schedule_.quarterCount()); ++n) {
    const int leg = schedule_.swingLeg(n);
    SwingClearance swing = terrain_.swing;
    swing.timing = defaultTiming(terrain_, feet_[n][leg], feet_[n + 1][leg]);
    const StepOverPlan plan = planStepOver(terrain_.map, feet_[n][leg], feet_[n + 1][leg], schedule_.swingDuration(), swing);
    apex_[n] = plan.apex;
    timing_[n] = plan.timing;
  }
}

double CrawlGait::posture(const std::vector<double>& holds, double t) const {
  // The shortest time a posture change takes. A short shift would make a change violent: at
  // 1.2 s cycles the shift is 0.09 s, and a 1.5 cm drop of the COG height by σ over it asks
  // (10/√3) · 0.015 / 0.09² = 10.7 m/s², a free fall (measured: method 1 on the barrier, all
  // three stance feet unloaded for 80 ms while the body dropped 6.6 cm). Over 0.3 s: 0.96 m/s².
  constexpr double kMinPostureMove = 0.3;  // s
  const double shift = schedule_.shiftDuration(), quarter = schedule_.quarterDuration();
  const double move = std::max(shift, std::min(quarter, kMinPostureMove));
  if (move > shift && !std::isnan(t)) {
    // Centred on the shift of quarter k (k = Q: the final shift), at most a quarter long, so
    // the moves never overlap; before the first and after the last, the ends' holds.
    const int q_count = schedule_.quarterCount();
    const int k = std::clamp(static_cast<int>(std::floor((t - 0.5 * shift) / quarter + 0.5)), 0, q_count);
    const double s = (t - (schedule_.shiftStart(k) + 0.5 * shift)) / move + 0.5;
    if (s <= 0.0) return holds[k];
    if (s >= 1.0) return holds[k + 1];
    return holds[k] + minimumJerk(s).value * (holds[k + 1] - holds[k]);
  }
  const GaitPhase ph = schedule_.phaseAt(t);
  switch (ph.kind) {
    case PhaseKind::Stand:
      return ph.index < 0 ? holds.front() : holds.back();
    case PhaseKind::Swing:
      return holds[ph.quarter + 1];
    case PhaseKind::Shift:
      break;
  }
  return holds[ph.quarter] + minimumJerk(ph.progress).value * (holds[ph.quarter + 1] - holds[ph.quarter]);
}

void CrawlGait::predictFrom(int from) {
  for (int n = from; n < schedule_.quarterCount(); ++n) {
    const int leg = schedule_.swingLeg(n);
    scratch_[n + 1] = scratch_[n];
    scratch_[n + 1][leg] = nominal_[n + 1][leg];
  }
}

void CrawlGait::replan(double t, const FootPositions& measured_feet) {
  for (const Eigen::Vector3d& f : measured_feet) {
    if (!f.allFinite()) {
      ++degradation_.rejected_measurements;
      return;
    }
  }
  const GaitPhase ph = schedule_.phaseAt(t);
  const int q_count = schedule_.quarterCount();
  if (ph.quarter > q_count) return;  // standing after the walk: nothing left to plan
  int from = 0;
  scratch_ = feet_;  // same sizes: copies without allocating
  if (ph.kind == PhaseKind::Swing) {
    from = ph.quarter + 1;
    const int swing = ph.swing_leg;
    scratch_[from] = measured_feet;
    scratch_[from][swing] = feet_[from][swing];  // the planned target, not the airborne foot
  } else {
    from = ph.quarter < 0 ? 0 : ph.quarter;
    scratch_[from] = measured_feet;
  }
  predictFrom(from);
  const double margin = cog_.plan(from, scratch_, t);
  if (margin < schedule_.parameters().stability_margin) {
    ++degradation_.reduced_margins;
    degradation_.smallest_margin = std::min(degradation_.smallest_margin, margin);
  }
  std::swap(feet_, scratch_);
  // Each leg's first swing from quarter `from` on starts at its measured foot; every later one
  // goes from nominal foothold to nominal foothold, as planned at construction. The swing order
  // is a permutation: the next four quarters hold each leg's first swing.
  if (on_terrain_) planApexes(from, from + 4);
}

bool CrawlGait::update(double t, const FootPositions& measured_feet) {
  const int index = schedule_.phaseAt(t).index;
  if (index == last_phase_) return false;
  replan(t, measured_feet);
  last_phase_ = index;
  return true;
}

SplinePoint3d CrawlGait::foot(int leg, double t) const {
  const GaitPhase ph = schedule_.phaseAt(t);
  if (ph.kind == PhaseKind::Swing && ph.swing_leg == leg) return swing(ph.quarter).evaluate(t);
  const int q_count = schedule_.quarterCount();
  const int n = ph.quarter < 0 ? 0 : (ph.quarter > q_count ? q_count : ph.quarter);
  SplinePoint3d out;
  out.position = feet_[n][leg];
  return out;
}

SwingTrajectory CrawlGait::swing(int quarter) const {
  const int leg = schedule_.swingLeg(quarter);
  if (on_terrain_)
    return SwingTrajectory::stepOver(feet_[quarter][leg], feet_[quarter + 1][leg], apex_[quarter],
                                     schedule_.liftOffTime(quarter), schedule_.swingDuration(), timing_[quarter]);
  return SwingTrajectory(feet_[quarter][leg], feet_[quarter + 1][leg], schedule_.parameters().lift_height,
                         schedule_.liftOffTime(quarter), schedule_.swingDuration());
}

}  // namespace legik
