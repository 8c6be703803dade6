// `legik sweep`: walks a grid of gait periods × strides × controllers × control modes, every
// walk on its own thread (they are independent), and shows where each controller stops
// walking: a terminal table, <out>/sweep.csv, <out>/sweep.json and a figure (speed against
// success, distance ratio, COG error, foot slip).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/sim/parallel_for.hpp"
#include "walk_options.hpp"

namespace legik::cli {

namespace {

// One grid point and what its walk did.
struct SweepPoint {
  std::string control, controller;
  double period = 0.0, stride = 0.0;
  std::string cog_plan;  // the COG plan walked (static | zmp; auto resolves per period)
  std::string status;  // walks | falls | short (distance < 90 % of planned) | refused
  std::string reason;  // why refused, or where it fell
  double end_time = 0.0;  // s, gait time at the end of the walk (of the fall, if it fell)
  sim::WalkMetrics metrics;
  double plannedSpeed() const { return stride / period; }  // m/s
  double distanceRatio() const {
    return metrics.planned_distance > 0 ? metrics.distance / metrics.planned_distance : 0.0;
  }
};

// The targets' success: no fall and at least this share of the planned distance.
constexpr double kMinDistanceRatio = 0.9;

void runPoint(const RobotDescription& robot, const WalkOptions& base, SweepPoint& p) {
  WalkOptions o = base;
  o.period = p.period;
  o.stride = p.stride;
  o.control = p.control;
  try {
    sim::WalkSettings settings = makeSettings(robot, o, parseMethod(p.controller));
    p.cog_plan = sim::toString(settings.cog_plan);
    settings.distortion_every = 0;  // a diagnostic the sweep does not report
    sim::WalkSimulation walk(robot, settings);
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
    p.status = p.distanceRatio() >= kMinDistanceRatio ? "walks" : "short";
  }
}

nlohmann::json toJson(const SweepPoint& p) {
  const sim::WalkMetrics& m = p.metrics;
  nlohmann::json j = {{"control", p.control},       {"controller", p.controller}, {"period_s", p.period},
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

void writeCsv(const std::string& path, const std::vector<SweepPoint>& points) {
  std::ofstream out(path);
  if (!out) throw InvalidArgument("cannot write '" + path + "'");
  out << "control,controller,period_s,stride_m,cog_plan,planned_speed_cm_s,status,speed_cm_s,distance_ratio,cog_rms_mm,"
         "cog_max_mm,swing_z_rms_mm,stance_slip_max_mm,switch_jump_max_rad_s,min_stability_margin_mm,"
         "saturated_share\n";
  char line[512];
  for (const SweepPoint& p : points) {
    const nlohmann::json j = toJson(p);
    auto num = [&](const char* key) { return j.contains(key) ? j[key].get<double>() : std::nan(""); };
    std::snprintf(line, sizeof line, "%s,%s,%g,%g,%s,%.4g,%s,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g,%.4g\n",
                  p.control.c_str(), p.controller.c_str(), p.period, p.stride, p.cog_plan.c_str(), 100 * p.plannedSpeed(), p.status.c_str(),
                  num("speed_cm_s"), num("distance_ratio"), num("cog_rms_mm"), num("cog_max_mm"), num("swing_z_rms_mm"),
                  num("stance_slip_max_mm"), num("switch_jump_max_rad_s"), num("min_stability_margin_mm"),
                  num("saturated_share"));
    out << line;
  }
}

// Per control mode and controller: periods down, strides across; each cell the walk's outcome.
void printTable(std::ostream& out, const std::vector<SweepPoint>& points, const std::vector<double>& periods,
                const std::vector<double>& strides) {
  char cell[64];
  std::vector<std::pair<std::string, std::string>> runs;
  for (const SweepPoint& p : points)
    if (std::find(runs.begin(), runs.end(), std::pair{p.control, p.controller}) == runs.end())
      runs.emplace_back(p.control, p.controller);
  for (const auto& [control, controller] : runs) {
    out << controller << ", " << control << " control (cell: planned cm/s and outcome; walks = no fall and >= "
        << 100 * kMinDistanceRatio << " % of the planned distance)\n";
    std::snprintf(cell, sizeof cell, "  %-10s", "period\\str");
    out << cell;
    for (double s : strides) {
      std::snprintf(cell, sizeof cell, "%20.3g", s);
      out << cell;
    }
    out << "\n";
    double fastest = 0.0;
    for (double period : periods) {
      std::snprintf(cell, sizeof cell, "  %-10g", period);
      out << cell;
      for (double stride : strides)
        for (const SweepPoint& p : points) {
          if (p.control != control || p.controller != controller || p.period != period || p.stride != stride) continue;
          if (p.status == "refused") std::snprintf(cell, sizeof cell, "%20s", "refused");
          else if (p.status == "falls")
            std::snprintf(cell, sizeof cell, "%9.2f fell@%5.2fs", 100 * p.plannedSpeed(), p.end_time);
          else
            std::snprintf(cell, sizeof cell, "%9.2f %-5s %4.0f%%", 100 * p.plannedSpeed(), p.status.c_str(),
                          100 * p.distanceRatio());
          out << cell;
          if (p.status == "walks") fastest = std::max(fastest, p.plannedSpeed());
        }
      out << "\n";
    }
    std::snprintf(cell, sizeof cell, "  fastest that walks: %.2f cm/s\n", 100 * fastest);
    out << cell;
  }
}

}  // namespace

void addSweepCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("sweep", "Walk a grid of periods x strides x controllers x control modes in parallel; "
                                          "show where each controller stops walking");
  auto o = std::make_shared<WalkOptions>();
  o->cycles = 5;  // the speed targets' length
  auto periods = std::make_shared<std::vector<double>>(std::vector<double>{4.0, 3.0, 2.5, 2.0, 1.5, 1.2});
  auto strides = std::make_shared<std::vector<double>>(std::vector<double>{0.08, 0.1, 0.12});
  auto controllers = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"method1", "method3", "adaptive"});
  auto controls = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"servo"});
  auto threads = std::make_shared<int>(0);
  addWalkOptions(*cmd, *o, false);
  cmd->add_option("--periods", *periods, "Gait periods [s]")->capture_default_str();
  cmd->add_option("--strides", *strides, "Strides [m]")->capture_default_str();
  cmd->add_option("--controllers", *controllers, "method1 | method2 | method3 | adaptive, several")->capture_default_str();
  cmd->add_option("--controls", *controls, "servo | torque, several")->capture_default_str();
  cmd->add_option("--threads", *threads, "Parallel walks (0: all cores)")->capture_default_str();
  cmd->callback([o, periods, strides, controllers, controls, threads] {
    const RobotDescription robot = loadRobot(o->robot);
    if (periods->empty() || strides->empty() || controllers->empty() || controls->empty())
      throw InvalidArgument("sweep: --periods, --strides, --controllers and --controls need at least one value each");
    if (*threads < 0) throw InvalidArgument("sweep: --threads must be >= 0, got " + std::to_string(*threads));
    for (const std::string& c : *controllers) parseMethod(c);  // a typo fails before any walk
    for (const std::string& c : *controls) sim::parseControlMode(c);
    std::vector<SweepPoint> points;
    for (const std::string& control : *controls)
      for (const std::string& controller : *controllers)
        for (double period : *periods)
          for (double stride : *strides) {
            SweepPoint p;
            p.control = control;
            p.controller = controller;
            p.period = period;
            p.stride = stride;
            points.push_back(p);
          }
    const std::string length = !o->terrain.empty() && !o->cycles_given ? "the cycles that cross the " + o->terrain + " board"
                                                                       : std::to_string(o->cycles) + " cycles";
    std::cout << "legik sweep: " << robot.name << ", " << points.size() << " walks of " << length << ", COG plan "
              << o->cog_plan << "\n";
    std::cout.flush();
    // Walks are independent: a pool of workers takes the next grid point until none is left.
    sim::parallelFor(static_cast<int>(points.size()), *threads, [&](int i) { runPoint(robot, *o, points[i]); });

    std::filesystem::create_directories(o->out);
    nlohmann::json all = nlohmann::json::array();
    for (const SweepPoint& p : points) all.push_back(toJson(p));
    std::ofstream(o->out + "/sweep.json") << all.dump(2) << "\n";
    writeCsv(o->out + "/sweep.csv", points);
    printTable(std::cout, points, *periods, *strides);
    if (o->figures) plotFigures(o->out, "plot_sweep.py");
    std::cout << "wrote " << o->out << "/sweep.csv, " << o->out << "/sweep.json\n";
  });
}

}  // namespace legik::cli
