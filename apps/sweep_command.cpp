// `legik sweep`: walks a grid of gaits × gait periods × strides × controllers × control modes, every
// walk on its own thread (they are independent), and shows where each controller stops
// walking: a terminal table, <out>/sweep.csv, <out>/sweep.json and a figure (speed against
// success, distance ratio, COG error, foot slip).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <tuple>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/sim/sweep.hpp"
#include "walk_options.hpp"

namespace legik::cli {

namespace {

using sim::SweepPoint;
constexpr double kMinDistanceRatio = sim::kSweepMinDistanceRatio;

// Per gait, control mode and controller: periods down, strides across; each cell the walk's outcome.
void printTable(std::ostream& out, const std::vector<SweepPoint>& points, const std::vector<double>& periods,
                const std::vector<double>& strides, bool name_gaits) {
  char cell[64];
  std::vector<std::tuple<std::string, std::string, std::string>> runs;
  for (const SweepPoint& p : points)
    if (std::find(runs.begin(), runs.end(), std::tuple{p.gait, p.control, p.controller}) == runs.end())
      runs.emplace_back(p.gait, p.control, p.controller);
  for (const auto& [gait, control, controller] : runs) {
    out << (name_gaits ? gait + ", " : std::string()) << controller << ", " << control
        << " control (cell: planned cm/s and outcome; walks = no fall and >= " << 100 * kMinDistanceRatio
        << " % of the planned distance)\n";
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
          if (p.gait != gait || p.control != control || p.controller != controller || p.period != period ||
              p.stride != stride)
            continue;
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
  auto grid = std::make_shared<sim::SweepGrid>();
  addWalkOptions(*cmd, *o, false);
  cmd->add_option("--periods", grid->periods, "Gait periods [s]")->capture_default_str();
  cmd->add_option("--strides", grid->strides, "Strides [m]")->capture_default_str();
  cmd->add_option("--controllers", grid->controllers, "method1 | method2 | method3 | adaptive, several")->capture_default_str();
  cmd->add_option("--controls", grid->controls, "servo | torque, several")->capture_default_str();
  cmd->add_option("--gaits", grid->gaits, "Gaits as --gait takes them (crawl, trot, walking_trot, ...), several (default: --gait's one)");
  cmd->add_option("--threads", grid->threads, "Parallel walks (0: all cores)")->capture_default_str();
  cmd->callback([o, grid] {
    const RobotDescription robot = loadRobot(o->robot);
    grid->validate();
    const std::size_t walks = std::max<std::size_t>(1, grid->gaits.size()) * grid->controls.size() *
                              grid->controllers.size() * grid->periods.size() * grid->strides.size();
    const std::string length = !o->terrain.empty() && !o->cycles_given ? "the cycles that cross the " + o->terrain + " board"
                                                                       : std::to_string(o->cycles) + " cycles";
    std::cout << "legik sweep: " << robot.name << ", " << walks << " walks of " << length << ", COG plan "
              << o->cog_plan << "\n";
    std::cout.flush();
    const std::vector<SweepPoint> points = sim::runSweep(robot, *o, *grid);

    std::filesystem::create_directories(o->out);
    std::ofstream(o->out + "/sweep.json") << sim::sweepJson(points) << "\n";
    sim::writeSweepCsv(o->out + "/sweep.csv", points);
    printTable(std::cout, points, grid->periods, grid->strides, !grid->gaits.empty());
    if (o->figures) plotFigures(o->out, "plot_sweep.py");
    std::cout << "wrote " << o->out << "/sweep.csv, " << o->out << "/sweep.json\n";
  });
}

}  // namespace legik::cli
