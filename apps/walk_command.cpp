// `legik walk`: one walk (default: LittleDog, method 3, λ = 0.05), its results table, CSV,
// JSON summary and figures; optionally a video.
#include <cmath>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "legik/error.hpp"
#include "legik/sim/walk_output.hpp"
#include "legik/sim/walk_video.hpp"
#include "walk_options.hpp"

namespace legik::cli {

void addWalkCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("walk", "Walk a legged robot in MuJoCo with one controller and report the results");
  auto o = std::make_shared<WalkOptions>();
  auto video = std::make_shared<std::string>();
  addWalkOptions(*cmd, *o, true);
  cmd->add_option("--video", *video, "Also render the walk to this MP4 file (and a still PNG beside it)");
  cmd->callback([o, video] {
    const RobotDescription robot = loadRobot(o->robot);
    const BalanceMethod method = parseMethod(o->controller);
    const sim::WalkSettings settings = makeSettings(robot, *o, method);
    std::filesystem::create_directories(o->out);
    std::cout << "legik walk: " << robot.name << ", " << toString(method) << ", " << toString(settings.control)
              << " control, " << describeWalk(settings);
    if (!o->terrain.empty()) std::cout << ", terrain " << o->terrain << (o->map_error > 0 ? ", map error " + std::to_string(o->map_error) + " m" : "");
    if (settings.floor_friction >= 0) std::cout << ", ground friction " << settings.floor_friction;
    std::cout << "\n";
    const sim::WalkMetrics m = runAndSave(robot, settings, *o, toString(method));
    sim::writeSummaryJson(o->out + "/summary.json", {m});
    sim::printTable(std::cout, {m});
    if (!video->empty()) {
      const sim::VideoReport r = sim::renderWalkVideo(robot, settings, *video);
      std::cout << "wrote " << *video << " (" << r.frames << " frames, " << std::lround(r.video_seconds * 1000) / 1000.0
                << " s) and " << r.still << " in " << std::lround(r.wall_time * 10) / 10.0 << " s [" << r.backend << "]\n";
    }
    if (o->figures) plotFigures(o->out);
    if (o->figures && !o->terrain.empty()) plotFigures(o->out, "plot_terrain.py");
    std::cout << "wrote " << o->out << "/" << toString(method) << ".csv, " << o->out << "/summary.json\n";
    if (m.fell) throw InvalidArgument("the robot fell");
  });
}

}  // namespace legik::cli
