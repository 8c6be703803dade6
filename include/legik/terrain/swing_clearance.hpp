// Swing feet over a height map: how far a foot sphere is above the ground, and the apex of a
// step-over swing (SwingTrajectory::stepOver) that keeps a clearance all the way between its
// footholds.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

#include "legik/terrain/height_map.hpp"

namespace legik {

// Vertical clearance of a foot sphere of `radius` centred at p: p.z − radius − the highest
// ground within `radius` of p's xy. ≥ c means every point of the sphere's lower half is at least
// c above the ground straight below it.
double footClearance(const HeightMap& map, const Eigen::Vector3d& p, double radius);

struct SwingClearance {
  double clearance = 0.01;        // m, required between the footholds
  double min_lift = 0.025;        // m, apex above the higher foothold at least
  double foot_radius = 0.0;       // m
  // Within this xy distance of a foothold the clearance is not asked for: the foot is leaving
  // or reaching the ground there (the foothold chooser keeps that ground flat).
  double endpoint_radius = 0.01;  // m
  double rise = 0.3;              // the step-over's rise fraction
};

// The smallest apex (world z) ≥ max(start.z, target.z) + min_lift at which the step-over swing
// from start to target has footClearance ≥ clearance at every one of 200 samples farther than
// endpoint_radius from both footholds. The ground is taken within foot_radius + 1 mm, and 1 mm
// is added to the clearance, so that the path between samples (≤ 1/200 of the swing apart)
// keeps it too. Allocation-free.
double stepOverApex(const HeightMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                    const SwingClearance& options);

}  // namespace legik
