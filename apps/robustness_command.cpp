// `legik robustness`: per controller, the largest push on the base the walk survives (bisection,
// several horizontal directions and gait phases) and the lowest floor friction it walks on.
// Prints a table, writes <out>/robustness.json and a figure.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/sim/robustness.hpp"
#include "walk_options.hpp"

namespace legik::cli {

namespace {

void printReport(std::ostream& out, const sim::RobustnessReport& r, double duration) {
  char line[160];
  out << r.controller << ": largest survivable push [N] for " << duration << " s (direction: 0 = forward, 90 = left)\n";
  std::snprintf(line, sizeof line, "  %-16s", "phase \\ dir");
  out << line;
  std::vector<double> dirs;
  for (const sim::PushResult& p : r.pushes)
    if (std::find(dirs.begin(), dirs.end(), p.direction_deg) == dirs.end()) dirs.push_back(p.direction_deg);
  for (double d : dirs) {
    std::snprintf(line, sizeof line, "%7.0f", d);
    out << line;
  }
  out << "\n";
  for (sim::PushPhase phase : {sim::PushPhase::MidSwing, sim::PushPhase::FourLegStance}) {
    bool any = false;
    for (const sim::PushResult& p : r.pushes) any = any || p.phase == phase;
    if (!any) continue;
    std::snprintf(line, sizeof line, "  %-16s", sim::toString(phase));
    out << line;
    for (const sim::PushResult& p : r.pushes)
      if (p.phase == phase) {
        std::snprintf(line, sizeof line, "%7.1f", p.largest_survived);
        out << line;
      }
    out << "\n";
  }
  std::snprintf(line, sizeof line, "  smallest over all: %.1f N; lowest floor friction that walks: %.3f (%d walks)\n",
                r.min_survived, r.lowest_friction, r.walks);
  out << line;
}

}  // namespace

void addRobustnessCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("robustness", "Largest survivable push per direction and gait phase, and the lowest floor friction, per controller");
  auto o = std::make_shared<WalkOptions>();
  auto controllers = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"method1", "method3"});
  auto study = std::make_shared<sim::RobustnessSettings>();
  addWalkOptions(*cmd, *o, false);
  cmd->add_option("--controllers", *controllers, "Controllers to study")->capture_default_str();
  cmd->add_option("--push-duration", study->push_duration, "Push duration [s]")->capture_default_str();
  cmd->add_option("--max-force", study->max_force, "Bisection upper bound [N]")->capture_default_str();
  cmd->add_option("--iterations", study->force_iterations, "Bisection steps on the force")->capture_default_str();
  cmd->add_option("--directions", study->directions_deg, "Push directions [deg], 0 = forward, 90 = left")->capture_default_str();
  cmd->add_option("--threads", study->threads, "Parallel walks (0: all cores)")->capture_default_str();
  cmd->callback([o, controllers, study] {
    const RobotDescription robot = RobotDescription::load(o->robot);
    study->validate();
    std::vector<BalanceMethod> methods;
    for (const std::string& c : *controllers) methods.push_back(parseMethod(c));
    std::filesystem::create_directories(o->out);
    std::vector<sim::RobustnessReport> reports;
    for (BalanceMethod method : methods) {
      reports.push_back(sim::measureRobustness(robot, *o, method, *study));
      printReport(std::cout, reports.back(), study->push_duration);
      std::cout.flush();
    }
    const std::string path = o->out + "/robustness.json";
    std::ofstream(path) << sim::robustnessJson(reports) << "\n";
    if (o->figures) plotFigures(o->out, "plot_robustness.py");
    std::cout << "wrote " << path << "\n";
  });
}

}  // namespace legik::cli
