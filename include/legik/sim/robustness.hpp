// How much a walk can take: the largest push it survives, by bisection, for several horizontal
// directions and gait phases, and the lowest floor friction it still walks on (`legik
// robustness`). A push is measured as the field measures one (IHMC's humanoid tests, learned
// quadruped controllers' kicks): the velocity change Δv it gives the whole robot's centre of mass,
// delivered over a duration d by the force F = m Δv / d on the base (m: the robot's mass), so that
// robots of different sizes compare; the force and the impulse m Δv are reported too. Each trial
// is an independent WalkSimulation, so trials run in parallel.
#pragma once

#include <string>
#include <vector>

#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_simulation.hpp"

namespace legik::sim {

// Where in the gait a push starts: mid-swing of a step (the other legs down, the static COG held
// still) or in the middle of the all-feet-down time before it (a crawl's shift, the COG moving;
// at the lift-off itself for a gait that never has every foot down).
enum class PushPhase { MidSwing, FourLegStance };
const char* toString(PushPhase phase);

struct RobustnessSettings {
  double push_duration = 0.05;         // s, d (IHMC's tests: 0.05 s)
  double max_dv = 2.0;                 // m/s, the bisection's upper bound on Δv
  int iterations = 7;                  // bisection steps: resolution max_dv / 2^7 ≈ 0.016 m/s
  std::vector<double> directions_deg = {0, 45, 90, 135, 180, 225, 270, 315};  // 0 = +x (forward), 90 = +y (left)
  std::vector<PushPhase> phases = {PushPhase::MidSwing, PushPhase::FourLegStance};
  int push_step = 5;                   // the step (k-th lift-off of the walk) whose phase is pushed (cycle 1 of a crawl: after a full cycle)
  int cycles = 3;                      // walk length: two cycles to recover after the push
  double min_friction = 0.05, max_friction = 1.0;  // friction bisection bounds
  int friction_iterations = 6;
  int threads = 0;                     // 0: hardware concurrency
  void validate() const;               // InvalidArgument on a bad value
};

struct PushResult {
  double direction_deg = 0.0;
  PushPhase phase = PushPhase::MidSwing;
  double push_time = 0.0;     // s of gait time at which the push starts
  double largest_dv = 0.0;        // m/s survived; 0 if even the smallest push tried fell
  double smallest_failed_dv = 0.0;  // m/s that fell; +inf if max_dv was survived
  // The largest survived as the force on the base over the push's duration (N) and as the
  // impulse (N s): m Δv / d and m Δv.
  double largest_force = 0.0, largest_impulse = 0.0;
};

struct RobustnessReport {
  std::string controller;
  std::string control;            // servo | torque
  std::vector<PushResult> pushes;
  double lowest_friction = 0.0;   // the lowest friction that still walked (of those tried)
  double mass = 0.0;              // kg, the robot's
  double push_duration = 0.0;     // s
  double min_dv = 0.0;            // m/s, the smallest largest_dv over every direction and phase
  double min_force = 0.0;         // N, the same as a force
  int walks = 0;                  // simulations run
};

// The start time of a push in `phase` of the walk's step `step` (its k-th lift-off, from 0) of
// `pattern`.
double pushTime(const GaitPattern& pattern, PushPhase phase, int step);

// Whether a walk with `settings` (pushes included) ends without falling. Never throws once the
// settings validate (validation is in the WalkSimulation constructor).
bool walksWithoutFalling(const RobotDescription& robot, const WalkSettings& settings);

// The whole study for one controller (settings.controller), trials spread over threads.
RobustnessReport measureRobustness(const RobotDescription& robot, const WalkSettings& settings,
                                   const RobustnessSettings& study);

// The same for a program's options (`legik robustness`, legik.robustness): the walk of `o` for
// `method`, study.cycles long.
RobustnessReport measureRobustness(const RobotDescription& robot, const WalkOptions& o, BalanceMethod method,
                                   const RobustnessSettings& study);

// robustness.json's text: an array with one object per report (controller, mass_kg,
// push_duration_s, pushes with largest_dv_m_s, largest_impulse_N_s and largest_survived_N,
// min_dv_m_s, min_survived_N, lowest_friction, walks).
std::string robustnessJson(const std::vector<RobustnessReport>& reports);

}  // namespace legik::sim
