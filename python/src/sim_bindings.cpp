// The MuJoCo walk (legik/sim/): legik.walk(robot, controller, cycles, **options) -> metrics dict, with
// the options of `legik walk` (walk_arguments.hpp).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "legik/error.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/walk_simulation.hpp"
#include "legik/terrain/boards.hpp"
#include "legik/urdf/terrain_file.hpp"
#include "legik/sim/walk_options.hpp"
#include "legik/sim/walk_output.hpp"
#include "legik/sim/walk_video.hpp"
#include "walk_arguments.hpp"
#include "walk_fields.hpp"

namespace legik::python {

namespace {

std::vector<std::vector<double>> commandRows(const CommandTimeline& timeline) {
  std::vector<std::vector<double>> rows;
  for (const TimedCommand& c : timeline.entries()) rows.push_back({c.time, c.command.vx, c.command.vy, c.command.wz});
  return rows;
}

// The settings a walk uses, by the keywords that set them (walk options and WalkSettings fields),
// plus the program-level options of `args` (robot, out, figures, physics_floor, video).
py::dict settingsDict(const RobotDescription& robot, const sim::WalkSettings& s, const WalkArguments& args) {
  py::dict d;
  d["robot"] = robot.name;
  d["controller"] = toString(s.controller.method);
  d["cycles"] = s.gait.cycles;
  d["control"] = sim::toString(s.control);
  d["terrain"] = s.terrain ? py::cast(*s.terrain) : py::none();
  for (const SettingField& f : settingFields()) d[f.name.c_str()] = f.get(s);
  d["commands"] = commandRows(s.commands);
  std::vector<std::vector<double>> goal, pushes;
  for (const PlanarPose& g : s.goal) goal.push_back({g.position.x(), g.position.y(), g.yaw});
  for (const sim::Push& p : s.pushes) pushes.push_back({p.start, p.force.x(), p.force.y(), p.duration});
  d["goal"] = goal;
  d["pushes"] = pushes;
  d["footholds"] = s.gait.footsteps.anchor == FootholdAnchor::CycleEnd ? "cycle_end" : "mid_stance";
  d["step_feedback"] = s.gait.footsteps.velocity_feedback;
  d["method2_swing"] = s.controller.method2_swing == SwingInverse::FloatingBase ? "floating_base" : "joint_columns";
  d["posture"] = s.controller.posture_tracking == PostureTracking::Compensated ? "compensated" : "literal";
  d["out"] = args.options.out.empty() ? py::none() : py::cast(args.options.out);
  d["figures"] = args.options.figures;
  d["physics_floor"] = args.options.physics_floor;
  d["video"] = args.video.empty() ? py::none() : py::cast(args.video);
  return d;
}

WalkArguments walkArguments(const py::object& controller, const py::object& cycles, const py::kwargs& kwargs) {
  WalkArguments args = pythonDefaults();
  setArgument(args, "controller", controller, true, true);
  setArgument(args, "cycles", cycles, true, true);
  setArguments(args, kwargs, true, true);
  return args;
}

// Every step the walk landed (for plots): its index, cycle, leg, times, target, the footprint's
// nominal foothold and (terrain) its step-over apex.
py::dict footholds(const Gait& gait) {
  const std::vector<PlannedStep>& steps = gait.landed();
  const int n = static_cast<int>(steps.size());
  Eigen::VectorXi step(n), cycle(n), leg(n);
  Eigen::MatrixXd position(n, 3), nominal(n, 3);
  Eigen::VectorXd apex(n), lift_off(n), touch_down(n);
  for (int k = 0; k < n; ++k) {
    step(k) = k;
    cycle(k) = static_cast<int>(steps[k].cycle);
    leg(k) = steps[k].leg;
    position.row(k) = steps[k].target.transpose();
    nominal.row(k) = steps[k].nominal.transpose();
    apex(k) = gait.onTerrain() ? steps[k].apex : std::nan("");
    lift_off(k) = steps[k].lift_off;
    touch_down(k) = steps[k].touch_down;
  }
  py::dict d;
  d["step"] = step;
  d["cycle"] = cycle;
  d["leg"] = leg;
  d["position"] = position;
  d["nominal"] = nominal;
  d["apex"] = apex;
  d["lift_off"] = lift_off;
  d["touch_down"] = touch_down;
  return d;
}

// Runs scripts/<script> on `out` with this interpreter, as the command line's figures; a warning
// (not an error) without matplotlib or the script, as there.
void plotFigures(const std::string& out, const std::string& script_name) {
  const py::module_ warnings = py::module_::import("warnings");
  const std::string script = dataDirectory() + "/scripts/" + script_name;
  const py::module_ subprocess = py::module_::import("subprocess");
  const py::object python = py::module_::import("sys").attr("executable");
  if (!py::module_::import("os.path").attr("exists")(script).cast<bool>() ||
      subprocess.attr("run")(py::make_tuple(python, "-c", "import matplotlib"), py::arg("capture_output") = true)
              .attr("returncode")
              .cast<int>() != 0) {
    warnings.attr("warn")("legik: figures skipped (needs matplotlib for " + python.cast<std::string>() + " and " + script + ")");
    return;
  }
  const py::object done = subprocess.attr("run")(py::make_tuple(python, script, out));
  if (done.attr("returncode").cast<int>() != 0) warnings.attr("warn")("legik: plotting failed: " + script + " " + out);
}

py::dict walk(const py::object& robot_arg, const py::object& controller, const py::object& cycles, const py::kwargs& kwargs) {
  const RobotDescription robot = robotArgument(robot_arg);
  const WalkArguments args = walkArguments(controller, cycles, kwargs);
  const sim::WalkSettings settings = settingsOf(robot, args);
  const std::string name = toString(settings.controller.method);
  std::unique_ptr<sim::WalkSimulation> simulation;
  sim::WalkMetrics metrics;
  {
    // The walk touches no Python object: other Python threads run meanwhile.
    py::gil_scoped_release release;
    metrics = sim::runWalk(robot, settings, args.options, name, &simulation);
    if (!args.options.out.empty()) sim::writeSummaryJson(args.options.out + "/summary.json", {metrics});
  }
  if (!args.video.empty()) {
    py::gil_scoped_release release;
    sim::renderWalkVideo(robot, settings, args.video);
  }
  if (args.options.figures) {
    if (args.options.out.empty()) throw InvalidArgument("walk: figures=True needs out= (the folder the figures go to)");
    plotFigures(args.options.out, "plot_walk.py");
    if (settings.terrain) plotFigures(args.options.out, "plot_terrain.py");
  }
  py::dict out;
  for (const MetricField& f : metricFields()) out[f.name.c_str()] = f.get(metrics);
  py::dict log;
  for (const SampleField& f : sampleFields()) log[f.name.c_str()] = f.stack(simulation->log(), simulation->legCount());
  out["log"] = log;
  std::vector<std::string> joints;
  for (int j = 0; j < simulation->model().jointCount(); ++j) joints.push_back(simulation->model().jointName(j));
  out["joint_names"] = joints;
  out["settings"] = settingsDict(robot, settings, args);
  out["footholds"] = footholds(simulation->gait());
  return out;
}

}  // namespace

void bindSim(py::module_& m) {
  m.def("walk", &walk, py::arg("robot"), py::arg("controller") = "method3", py::arg("cycles") = py::none(),
        "Walk the robot in MuJoCo as `legik walk` does and return a dict: the WalkMetrics fields (summary.json's), "
        "'log' (the time series as numpy arrays, first axis the 500 Hz tick), 'joint_names', 'settings' and "
        "'footholds'. robot: a RobotDescription or a *.robot.json path. controller: method1 | method2 | method3 | "
        "adaptive (or a BalanceMethod). Every option of `legik walk` is a keyword of the same name with underscores "
        "(walk_option_names(): control='torque', push=(t, fx, fy, duration), command=[(t, vx, vy, wz), ...], "
        "goal=(x, y, yaw), path=..., terrain=..., out=..., video=..., ...); the WalkSettings fields the command line "
        "does not reach are keywords too (walk_settings(robot) lists them). Python's defaults: cycles None (1 on the "
        "flat floor, the cycles that cross a terrain), out None (no files), figures and physics_floor False. "
        "Releases the GIL while it runs.");
  m.def("walk_settings",
        [](const py::object& robot_arg, const py::object& controller, const py::object& cycles, const py::kwargs& kwargs) {
          const RobotDescription robot = robotArgument(robot_arg);
          const WalkArguments args = walkArguments(controller, cycles, kwargs);
          return settingsDict(robot, settingsOf(robot, args), args);
        },
        py::arg("robot"), py::arg("controller") = "method3", py::arg("cycles") = py::none(),
        "the settings walk() would use with these arguments, as a dict of its keyword names (nothing is walked)");
  m.def("walk_option_names", [] { return walkOptionNames(true); },
        "the keywords of walk() that are `legik walk` options, in its --help order (--load-ramp is load_ramp, "
        "--no-figures is figures=False)");
  m.def("data_directory", &dataDirectory, "the folder holding robots/ and scripts/ (an installation's share/legik, "
                                          "else the source tree)");
  m.def("default_robot_path", [] { return dataDirectory() + "/robots/littledog/littledog.robot.json"; },
        "LittleDog's description, the command line's default --robot");
  m.def("standing_height", &sim::standingHeight, py::arg("model"), py::arg("robot"), py::arg("joints"),
        "base height at which the lowest foot sphere touches the floor, base level, joints at `joints`");
  m.def("generate_mjcf",
        [](const Model& model, const RobotDescription& robot) { return sim::generateMjcf(model, robot); },
        py::arg("model"), py::arg("robot"), "the MuJoCo scene (MJCF XML) generated from the model and description");
}

}  // namespace legik::python
