#include "legik/locomotion/cog_trajectory.hpp"

#include <algorithm>
#include <sstream>

#include "legik/error.hpp"

namespace legik {

Triangle2d supportTriangle(const FootPositions& feet, int swing_leg) {
  Triangle2d tri;
  int k = 0;
  for (int leg = 0; leg < 4; ++leg) {
    if (leg != swing_leg) tri[k++] = feet[leg].head<2>();
  }
  return tri;
}

Eigen::Vector2d cogHoldPoint(const Triangle2d& support, const Eigen::Vector2d& previous, double margin,
                             double centering) {
  const Triangle2d safe = insetTriangle(support, margin);
  const Eigen::Vector2d nearest = closestPointInTriangle(safe, previous);
  return nearest + centering * (incenter(support) - nearest);
}

CogTrajectory::CogTrajectory(const GaitSchedule& schedule, const Eigen::Vector2d& start)
    : schedule_(schedule), holds_(schedule.quarterCount() + 2, start) {}

void CogTrajectory::requireMargin(int from_quarter, std::span<const FootPositions> feet_at_quarter) const {
  const GaitParameters& p = schedule_.parameters();
  for (int n = std::max(from_quarter, 0); n < schedule_.quarterCount(); ++n) {
    const int swing = schedule_.swingLeg(n);
    const double r = inradius(supportTriangle(feet_at_quarter[n], swing));
    if (r >= p.stability_margin) continue;
    std::ostringstream os;
    os << "impossible gait: support triangle of legs";
    const char* sep = " ";
    for (int leg = 0; leg < 4; ++leg) {
      if (leg != swing) {
        os << sep << leg;
        sep = ", ";
      }
    }
    os << " in quarter " << n << " has inradius " << r << " < margin " << p.stability_margin;
    throw InvalidArgument(os.str());
  }
}

double CogTrajectory::plan(int from_quarter, std::span<const FootPositions> feet_at_quarter) {
  // Below this inradius (m) a triangle is degenerate: no interior point can be trusted.
  constexpr double kDegenerate = 1e-6;
  const GaitParameters& p = schedule_.parameters();
  const int q_count = schedule_.quarterCount();
  double smallest = p.stability_margin;
  for (int n = std::max(from_quarter, 0); n < q_count; ++n) {
    const Triangle2d tri = supportTriangle(feet_at_quarter[n], schedule_.swingLeg(n));
    const double r = inradius(tri);
    if (!(r > kDegenerate)) {  // also NaN
      holds_[n + 1] = holds_[n];
      smallest = 0.0;
      continue;
    }
    const double margin = std::min(p.stability_margin, 0.5 * r);
    smallest = std::min(smallest, margin);
    holds_[n + 1] = cogHoldPoint(tri, holds_[n], margin, p.cog_centering);
  }
  // The final four-leg stand: the centroid of the feet, inside their convex hull.
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& f : feet_at_quarter[q_count]) centroid += 0.25 * f.head<2>();
  holds_[q_count + 1] = centroid;
  return smallest;
}

SplinePoint2d CogTrajectory::evaluate(double t) const {
  const GaitPhase ph = schedule_.phaseAt(t);
  SplinePoint2d out;
  switch (ph.kind) {
    case PhaseKind::Stand:
      out.position = ph.index < 0 ? holds_.front() : holds_.back();
      return out;
    case PhaseKind::Swing:
      out.position = holds_[ph.quarter + 1];
      return out;
    case PhaseKind::Shift:
      break;
  }
  // Shift of quarter n: H_{n−1} → H_n over the shift phase.
  const QuinticSpline2d shift(holds_[ph.quarter], holds_[ph.quarter + 1], ph.start,
                              schedule_.shiftDuration());
  return shift.evaluate(t);
}

}  // namespace legik
