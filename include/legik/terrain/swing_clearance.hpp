// Swing feet over a height map: how far a foot sphere is above the ground, the apex of a
// step-over swing (SwingTrajectory::stepOver) that keeps a clearance all the way between its
// footholds, and the step-over's timing for a short swing.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

#include "legik/locomotion/swing_trajectory.hpp"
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
  StepOverTiming timing;          // the step-over's rise fraction and horizontal lead
  // m/s², the peak planned acceleration up to which `timing` is kept (planStepOver). 40: on flat
  // ground a 1.2 s cycle's swing (2.5 cm lift, 9 cm stride in 0.21 s) asks 36 m/s² with the
  // default timing and walks with both methods (re-timing it made method 3 fall on the gap
  // board), while a 3 cm step-up asks 80 m/s² and saturates the knee; every terrain swing at
  // the 6 s default pace asks below 9 m/s² and keeps its timing.
  double max_acceleration = 40.0;
};

// The smallest apex (world z) ≥ max(start.z, target.z) + min_lift at which the step-over swing
// from start to target with options.timing has footClearance ≥ clearance at every one of 200
// samples farther than endpoint_radius from both footholds. The ground is taken within
// foot_radius + 1 mm, and 1 mm is added to the clearance, so that the path between samples
// (≤ 1/200 of the swing apart) keeps it too. Allocation-free.
double stepOverApex(const HeightMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                    const SwingClearance& options);

// The largest acceleration a step-over of `duration` s asks for: its pieces are minimum-jerk
// moves, whose peak acceleration is (10/√3) · distance / time² (at u = (3 − √3)/6), so it is the
// larger of the vertical one, (10/√3) max(apex − start.z, apex − target.z) / (rise · T)², and the
// horizontal one, (10/√3) |target − start|_xy / ((1 − 2 lead) · T)².
double stepOverPeakAcceleration(const Eigen::Vector3d& start, const Eigen::Vector3d& target, double apex,
                                double duration, const StepOverTiming& timing);

struct StepOverPlan {
  StepOverTiming timing;
  double apex = 0.0;
};

// The step-over for a swing of `duration` s: options.timing and its apex if its peak acceleration
// is within options.max_acceleration; otherwise, of the timings rise ∈ {0.3, 0.35, …, 0.5} ×
// lead ∈ {0.05, 0.1, …, 0.25} (each with its own stepOverApex), the one of least peak
// acceleration. A short swing over a step is limited by the servos' torque: at 1.2 s cycles
// (0.21 s swings) LittleDog's knee saturated from the first tick of a 3 cm step-up whose foot
// rose 5.5 cm in the 63 ms of the default rise, and the reaction lifted the body off its feet.
// Allocation-free.
StepOverPlan planStepOver(const HeightMap& map, const Eigen::Vector3d& start, const Eigen::Vector3d& target,
                          double duration, const SwingClearance& options);

}  // namespace legik
