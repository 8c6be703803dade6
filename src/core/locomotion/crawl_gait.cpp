#include "legik/locomotion/crawl_gait.hpp"

#include <algorithm>
#include <limits>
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

}  // namespace

CrawlGait::CrawlGait(const GaitParameters& params, const FootPositions& feet)
    : CrawlGait(params, feet, centroidXy(feet)) {}

CrawlGait::CrawlGait(const GaitParameters& params, const FootPositions& feet,
                     const Eigen::Vector2d& cog_start)
    : schedule_(params),
      nominal_(schedule_.quarterCount() + 1, feet),
      feet_(nominal_),
      scratch_(feet_),
      cog_(schedule_, cog_start) {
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
  cog_.requireMargin(0, nominal_);  // validation: the walk itself only degrades
  degradation_.smallest_margin = params.stability_margin;
  replan(-std::numeric_limits<double>::infinity(), feet);  // before the walk
  last_phase_ = -1;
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
  return SwingTrajectory(feet_[quarter][leg], feet_[quarter + 1][leg], schedule_.parameters().lift_height,
                         schedule_.liftOffTime(quarter), schedule_.swingDuration());
}

}  // namespace legik
