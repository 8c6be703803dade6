// `legik robustness`: per controller, the largest push the walk survives, as the velocity change of
// the robot's centre of mass (bisection, several horizontal directions and gait phases), and the
// lowest floor friction it walks on.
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

void printReport(std::ostream& out, const sim::RobustnessReport& r) {
  char line[200];
  std::snprintf(line, sizeof line,
                "%s, %s control: largest velocity change survived, dv [m/s] of the %.2f kg robot's centre of mass "
                "over %g s (direction: 0 = forward, 90 = left)\n",
                r.controller.c_str(), r.control.c_str(), r.mass, r.push_duration);
  out << line;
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
        std::snprintf(line, sizeof line, "%7.3f", p.largest_dv);
        out << line;
      }
    out << "\n";
  }
  std::snprintf(line, sizeof line,
                "  smallest over all: %.3f m/s (an impulse of %.3f N s, %.1f N for %g s); lowest floor friction that "
                "walks: %.3f (%d walks)\n",
                r.min_dv, r.mass * r.min_dv, r.min_force, r.push_duration, r.lowest_friction, r.walks);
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
  cmd->add_option("--push-duration", study->push_duration, "Push duration d [s]: a push gives the robot's centre of mass dv over d (the force m dv / d on the base)")->capture_default_str();
  cmd->add_option("--max-dv", study->max_dv, "Bisection upper bound on the velocity change dv [m/s]")->capture_default_str();
  cmd->add_option("--iterations", study->iterations, "Bisection steps on dv (resolution max-dv / 2^iterations)")->capture_default_str();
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
      printReport(std::cout, reports.back());
      std::cout.flush();
    }
    const std::string path = o->out + "/robustness.json";
    std::ofstream(path) << sim::robustnessJson(reports) << "\n";
    if (o->figures) plotFigures(o->out, "plot_robustness.py");
    std::cout << "wrote " << path << "\n";
  });
}

}  // namespace legik::cli
