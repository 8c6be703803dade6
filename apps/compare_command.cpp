// `legik compare`: the paper's evaluation. The same gait walked by methods 1, 2, 3 and
// adaptive method 3, side by side, with the paper's figures.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/sim/walk_output.hpp"
#include "walk_options.hpp"

namespace legik::cli {

void addCompareCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("compare", "Walk the same gait with every controller and compare (the paper's evaluation)");
  auto o = std::make_shared<WalkOptions>();
  addWalkOptions(*cmd, *o, false);
  cmd->callback([o] {
    const RobotDescription robot = RobotDescription::load(o->robot);
    std::filesystem::create_directories(o->out);
    std::vector<sim::WalkMetrics> runs;
    for (BalanceMethod method : {BalanceMethod::Method1, BalanceMethod::Method2, BalanceMethod::Method3,
                                 BalanceMethod::AdaptiveMethod3}) {
      const sim::WalkSettings settings = makeSettings(robot, *o, method);
      if (runs.empty())
        std::cout << "legik compare: " << robot.name << ", " << settings.gait.cycles << " cycles of "
                  << settings.gait.period << " s, stride " << settings.gait.stride << " m, lambda " << o->lambda << "\n";
      runs.push_back(runAndSave(robot, settings, *o, toString(method)));
    }
    sim::writeSummaryJson(o->out + "/summary.json", runs);
    sim::printTable(std::cout, runs);
    if (o->figures) plotFigures(o->out);
    std::cout << "wrote " << o->out << "/{method1,method2,method3,adaptive_method3}.csv, " << o->out << "/summary.json\n";
    for (const sim::WalkMetrics& m : runs)
      if (m.fell) throw InvalidArgument(m.controller + ": the robot fell");
  });
}

}  // namespace legik::cli
