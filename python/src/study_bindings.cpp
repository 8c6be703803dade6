// `legik robustness` and `legik sweep` from Python: the same library functions, the walk options
// as keywords (walk_arguments.hpp), and their JSON (robustness.json, sweep.json) as lists of dicts.
#include <pybind11/stl.h>

#include <filesystem>
#include <fstream>

#include "bindings.hpp"
#include "legik/error.hpp"
#include "legik/sim/robustness.hpp"
#include "legik/sim/sweep.hpp"
#include "walk_arguments.hpp"

namespace legik::python {

namespace {

py::object parsedJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

void writeText(const std::string& folder, const std::string& file, const std::string& text) {
  std::filesystem::create_directories(folder);
  std::ofstream out(folder + "/" + file);
  out << text << "\n";
  if (!out) throw InvalidArgument("cannot write '" + folder + "/" + file + "'");
}

py::object robustness(const py::object& robot_arg, const std::vector<std::string>& controllers, double push_duration,
                      double max_dv, int iterations, const std::vector<double>& directions, int threads,
                      const py::kwargs& kwargs) {
  const RobotDescription robot = robotArgument(robot_arg);
  WalkArguments args = pythonDefaults();
  setArguments(args, kwargs, false, false);
  sim::RobustnessSettings study;
  study.push_duration = push_duration;
  study.max_dv = max_dv;
  study.iterations = iterations;
  study.directions_deg = directions;
  study.threads = threads;
  study.validate();
  std::vector<BalanceMethod> methods;
  for (const std::string& c : controllers) methods.push_back(sim::parseMethod(c));
  std::vector<sim::RobustnessReport> reports;
  {
    py::gil_scoped_release release;
    for (BalanceMethod method : methods) reports.push_back(sim::measureRobustness(robot, args.options, method, study));
  }
  const std::string text = sim::robustnessJson(reports);
  if (!args.options.out.empty()) writeText(args.options.out, "robustness.json", text);
  return parsedJson(text);
}

py::object sweep(const py::object& robot_arg, const std::vector<double>& periods, const std::vector<double>& strides,
                 const std::vector<std::string>& controllers, const std::vector<std::string>& controls, int threads,
                 const py::object& cycles, const std::vector<std::string>& gaits, const py::kwargs& kwargs) {
  const RobotDescription robot = robotArgument(robot_arg);
  WalkArguments args = pythonDefaults();
  args.options.cycles = 5;  // as `legik sweep`: the speed targets' length
  if (!cycles.is_none()) setArgument(args, "cycles", cycles, false, false);
  setArguments(args, kwargs, false, false);
  sim::SweepGrid grid;
  grid.periods = periods;
  grid.strides = strides;
  grid.controllers = controllers;
  grid.controls = controls;
  grid.gaits = gaits;
  grid.threads = threads;
  std::vector<sim::SweepPoint> points;
  {
    py::gil_scoped_release release;
    points = sim::runSweep(robot, args.options, grid);
  }
  const std::string text = sim::sweepJson(points);
  if (!args.options.out.empty()) {
    writeText(args.options.out, "sweep.json", text);
    sim::writeSweepCsv(args.options.out + "/sweep.csv", points);
  }
  return parsedJson(text);
}

}  // namespace

void bindStudies(py::module_& m) {
  const sim::RobustnessSettings study;
  m.def("robustness", &robustness, py::arg("robot"), py::arg("controllers") = std::vector<std::string>{"method1", "method3"},
        py::arg("push_duration") = study.push_duration, py::arg("max_dv") = study.max_dv,
        py::arg("iterations") = study.iterations, py::arg("directions") = study.directions_deg,
        py::arg("threads") = study.threads,
        "`legik robustness`: per controller, the largest push the walk survives as the velocity change of the robot's "
        "centre of mass over push_duration s (bisection over `iterations` steps up to max_dv m/s, per direction in "
        "degrees, 0 = forward, and gait phase; the force and impulse too) and the lowest "
        "floor friction it walks on. Returns robustness.json's list (one dict per controller); the walk options of "
        "`legik walk` are keywords (walk_option_names(), but not controller; out= also writes robustness.json). "
        "Walks in parallel (threads 0: all cores) with the GIL released.");
  const sim::SweepGrid grid;
  m.def("sweep", &sweep, py::arg("robot"), py::arg("periods") = grid.periods, py::arg("strides") = grid.strides,
        py::arg("controllers") = grid.controllers, py::arg("controls") = grid.controls, py::arg("threads") = grid.threads,
        py::arg("cycles") = py::none(), py::arg("gaits") = grid.gaits,
        "`legik sweep`: walks every gait x period x stride x controller x control mode (cycles: 5 unless given; gaits: "
        "empty for the gait= keyword's one) and returns "
        "sweep.json's list (one dict per walk: status walks | falls | short | refused, speed_cm_s, distance_ratio, "
        "cog_rms_mm, ...); the walk options are keywords as for robustness() (out= also writes sweep.json and "
        "sweep.csv). Walks in parallel with the GIL released.");
}

}  // namespace legik::python
