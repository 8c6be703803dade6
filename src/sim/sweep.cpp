#include "legik/sim/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "legik/error.hpp"
#include "legik/locomotion/gait_pattern.hpp"
#include "legik/sim/parallel_for.hpp"

namespace legik::sim {

namespace {

void runPoint(const RobotDescription& robot, const WalkOptions& base, SweepPoint& p) {
  WalkOptions o = base;
  o.period = p.period;
  o.stride = p.stride;
  o.control = p.control;
  o.gait = p.gait;
  try {
    WalkSettings settings = makeSettings(robot, o, parseMethod(p.controller));
    p.gait = settings.pattern.name;  // "auto" resolved: the robot's crawl or wave
    p.cog_plan = toString(settings.cog_plan);
    settings.distortion_every = 0;  // a diagnostic the sweep does not report
    WalkSimulation walk(robot, settings);
    p.metrics = walk.run();
    p.end_time = walk.time();
  } catch (const InvalidArgument& e) {
    p.status = "refused";
    p.reason = e.what();
    return;
  }
  if (p.metrics.fell) {
    p.status = "falls";
    p.reason = p.metrics.end;
  } else {
    p.status = p.distanceRatio() >= kSweepMinDistanceRatio ? "walks" : "short";
  }
}

nlohmann::json toJson(const SweepPoint& p) {
  const WalkMetrics& m = p.metrics;
  nlohmann::json j = {{"gait", p.gait},             {"control", p.control},
                      {"controller", p.controller}, {"period_s", p.period},
                      {"stride_m", p.stride},       {"cog_plan", p.cog_plan},     {"planned_speed_cm_s", 100 * p.plannedSpeed()},
                      {"status", p.status},         {"reason", p.reason}};
  if (p.status == "refused") return j;
  j.update({{"speed_cm_s", 100 * m.distance / (m.planned_distance / p.stride * p.period)},
            {"distance_ratio", p.distanceRatio()},
            {"cog_rms_mm", 1e3 * m.cog_rms},
            {"cog_max_mm", 1e3 * m.cog_max},
            {"swing_z_rms_mm", 1e3 * m.lf_swing_z_rms},
            {"stance_slip_max_mm", 1e3 * m.stance_slip_max},
            {"switch_jump_max_rad_s", m.switch_jump_max},
            {"min_stability_margin_mm", 1e3 * m.min_stability_margin},
            {"saturated_share", m.saturated_share},
            {"duration_s", m.duration}});
  return j;
}

}  // namespace

void SweepGrid::validate() const {
  if (periods.empty() || strides.empty() || controllers.empty() || controls.empty())
    throw InvalidArgument("sweep: --periods, --strides, --controllers and --controls need at least one value each");
  if (threads < 0) throw InvalidArgument("sweep: --threads must be >= 0, got " + std::to_string(threads));
  for (const std::string& c : controllers) parseMethod(c);  // a typo fails before any walk
  for (const std::string& c : controls) parseControlMode(c);
  const std::vector<std::string>& known = gaitPresetNames();
  for (const std::string& g : gaits)
    if (g != "auto" && g != "custom" && std::find(known.begin(), known.end(), g) == known.end())
      throw InvalidArgument("sweep: unknown gait '" + g + "' in --gaits (auto, custom or a preset: " + [&] {
        std::string all;
        for (const std::string& n : known) all += (all.empty() ? "" : ", ") + n;
        return all;
      }() + ")");
}

std::vector<SweepPoint> runSweep(const RobotDescription& robot, const WalkOptions& base, const SweepGrid& grid) {
  grid.validate();
  std::vector<SweepPoint> points;
  const std::vector<std::string> gaits = grid.gaits.empty() ? std::vector<std::string>{base.gait} : grid.gaits;
  for (const std::string& gait : gaits)
  for (const std::string& control : grid.controls)
    for (const std::string& controller : grid.controllers)
      for (double period : grid.periods)
        for (double stride : grid.strides) {
          SweepPoint p;
          p.gait = gait;
          p.control = control;
          p.controller = controller;
          p.period = period;
          p.stride = stride;
          points.push_back(p);
        }
  // Walks are independent: a pool of workers takes the next grid point until none is left.
  parallelFor(static_cast<int>(points.size()), grid.threads, [&](int i) { runPoint(robot, base, points[i]); });
  return points;
}

std::string sweepJson(const std::vector<SweepPoint>& points) {
  nlohmann::json all = nlohmann::json::array();
  for (const SweepPoint& p : points) all.push_back(toJson(p));
  return all.dump(2);
}

void writeSweepCsv(const std::string& path, const std::vector<SweepPoint>& points) {
  std::ofstream out(path);
  if (!out) throw InvalidArgument("cannot write '" + path + "'");
  out << "gait,control,controller,period_s,stride_m,cog_plan,planned_speed_cm_s,status,speed_cm_s,distance_ratio,cog_rms_mm,"
         "cog_max_mm,swing_z_rms_mm,stance_slip_max_mm,switch_jump_max_rad_s,min_stability_margin_mm,"
         "saturated_share\n";
  char line[512];
  for (const SweepPoint& p : points) {
    const nlohmann::json j = toJson(p);
    auto num = [&](const char* key) { return j.contains(key) ? j[key].get<double>() : std::nan(""); };
    std::snprintf(line, sizeof line, "%s,%s,%s,%g,%g,%s,%.4g,%s,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g\n",
                  p.gait.c_str(), p.control.c_str(), p.controller.c_str(), p.period, p.stride, p.cog_plan.c_str(), 100 * p.plannedSpeed(),
                  p.status.c_str(), num("speed_cm_s"), num("distance_ratio"), num("cog_rms_mm"), num("cog_max_mm"),
                  num("swing_z_rms_mm"), num("stance_slip_max_mm"), num("switch_jump_max_rad_s"),
                  num("min_stability_margin_mm"), num("saturated_share"));
    out << line;
  }
}

}  // namespace legik::sim
