// How much a walk can take: the largest push on the base it survives, by bisection, for several
// horizontal directions and gait phases, and the lowest floor friction it still walks on
// (`legik robustness`). Each trial is an independent WalkSimulation, so trials run in parallel.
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
  double push_duration = 0.1;          // s
  double max_force = 80.0;             // N, the bisection's upper bound
  int force_iterations = 7;            // bisection steps: resolution max_force / 2^7 ≈ 0.6 N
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
  double largest_survived = 0.0;  // N; 0 if even the smallest push tried fell
  double smallest_failed = 0.0;   // N; +inf if max_force was survived
};

struct RobustnessReport {
  std::string controller;
  std::vector<PushResult> pushes;
  double lowest_friction = 0.0;   // the lowest friction that still walked (of those tried)
  double min_survived = 0.0;      // N, over every direction and phase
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

// robustness.json's text: an array with one object per report (controller, pushes, min_survived_N,
// lowest_friction, walks).
std::string robustnessJson(const std::vector<RobustnessReport>& reports);

}  // namespace legik::sim
