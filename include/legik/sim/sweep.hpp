// A grid of walks (`legik sweep`, Python's legik.sweep): gaits × control modes × controllers ×
// gait periods × strides, every walk on its own thread, each point's outcome and metrics as the
// command's sweep.json and sweep.csv report them.
#pragma once

#include <string>
#include <vector>

#include "legik/sim/walk_options.hpp"

namespace legik::sim {

struct SweepGrid {
  std::vector<double> periods = {4.0, 3.0, 2.5, 2.0, 1.5, 1.2};  // s
  std::vector<double> strides = {0.08, 0.1, 0.12};               // m
  std::vector<std::string> controllers = {"method1", "method3", "adaptive"};
  std::vector<std::string> controls = {"servo"};
  // Gait names as --gait takes them (trot, crawl, ...); empty: the walk options' own gait, one.
  std::vector<std::string> gaits;
  int threads = 0;  // parallel walks; 0: all cores
  // InvalidArgument on an empty axis, negative threads or an unknown controller, control mode
  // or gait (before any walk; "custom" takes its phases from the walk options).
  void validate() const;
};

// The targets' success: no fall and at least this share of the planned distance.
inline constexpr double kSweepMinDistanceRatio = 0.9;

// One grid point and what its walk did.
struct SweepPoint {
  std::string gait;  // the gait walked ("auto" resolved to the robot's crawl or wave)
  std::string control, controller;
  double period = 0.0, stride = 0.0;
  std::string cog_plan;  // the COG plan walked (static | zmp; auto resolves per period)
  std::string status;    // walks | falls | short (distance < 90 % of planned) | refused
  std::string reason;    // why refused, or where it fell
  double end_time = 0.0; // s, gait time at the end of the walk (of the fall, if it fell)
  WalkMetrics metrics;
  double plannedSpeed() const { return stride / period; }  // m/s
  double distanceRatio() const { return metrics.planned_distance > 0 ? metrics.distance / metrics.planned_distance : 0.0; }
};

// Walks every point of `grid` (gait, control, controller, period, stride, in that nesting), each with
// `base`'s other options; a point whose settings are refused is reported "refused" with why.
std::vector<SweepPoint> runSweep(const RobotDescription& robot, const WalkOptions& base, const SweepGrid& grid);

// sweep.json's text: an array with one object per point.
std::string sweepJson(const std::vector<SweepPoint>& points);
// sweep.csv. InvalidArgument if `path` cannot be written.
void writeSweepCsv(const std::string& path, const std::vector<SweepPoint>& points);

}  // namespace legik::sim
