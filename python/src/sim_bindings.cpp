// The MuJoCo walk (legik/sim/): legik.walk(robot, controller, cycles, **settings) -> metrics dict.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "legik/error.hpp"
#include "legik/sim/mjcf.hpp"
#include "legik/sim/walk_simulation.hpp"
#include "walk_fields.hpp"

namespace legik::python {

namespace {

// The CLI's controller names (legik walk --controller), or a BalanceMethod.
BalanceMethod controllerMethod(const py::handle& controller) {
  if (py::isinstance<BalanceMethod>(controller)) return controller.cast<BalanceMethod>();
  const std::string name = py::str(controller);
  if (name == "method1" || name == "1") return BalanceMethod::Method1;
  if (name == "method2" || name == "2") return BalanceMethod::Method2;
  if (name == "method3" || name == "3") return BalanceMethod::Method3;
  if (name == "adaptive" || name == "adaptive_method3") return BalanceMethod::AdaptiveMethod3;
  throw InvalidArgument("unknown controller '" + name + "' (choose method1, method2, method3 or adaptive)");
}

std::string knownSettings() {
  std::string names;
  for (const SettingField& f : settingFields()) names += (names.empty() ? "" : ", ") + f.name;
  return names;
}

sim::WalkSettings makeSettings(const RobotDescription& robot, const py::handle& controller, int cycles,
                               const py::kwargs& overrides) {
  sim::WalkSettings s = sim::WalkSettings::forRobot(robot);
  s.controller.method = controllerMethod(controller);
  if (cycles < 1) throw InvalidArgument("cycles must be at least 1, got " + std::to_string(cycles));
  s.gait.cycles = cycles;
  for (auto [key, value] : overrides) {
    std::string name = py::str(key);
    if (name == "lambda_") name = "lambda";  // the attribute spelling (lambda is a Python keyword)
    bool found = false;
    for (const SettingField& f : settingFields())
      if (f.name == name) {
        f.set(s, value);
        found = true;
      }
    if (!found) throw InvalidArgument("walk: unknown setting '" + name + "' (known: " + knownSettings() + ")");
  }
  s.validate();
  return s;
}

py::dict settingsDict(const sim::WalkSettings& s) {
  py::dict d;
  d["controller"] = toString(s.controller.method);
  d["cycles"] = s.gait.cycles;
  for (const SettingField& f : settingFields()) d[f.name.c_str()] = f.get(s);
  return d;
}

py::dict walk(const RobotDescription& robot, const py::object& controller, int cycles, bool physics_floor,
              const py::kwargs& overrides) {
  const sim::WalkSettings settings = makeSettings(robot, controller, cycles, overrides);
  std::unique_ptr<sim::WalkSimulation> simulation;
  sim::WalkMetrics metrics;
  {
    // The walk touches no Python object: other Python threads run meanwhile.
    py::gil_scoped_release release;
    simulation = std::make_unique<sim::WalkSimulation>(robot, settings);
    metrics = simulation->run();
    if (physics_floor) {
      metrics.physics_floor_time = simulation->replayTorques();
      metrics.floor_ratio = metrics.wall_time / metrics.physics_floor_time;
    }
  }
  py::dict out;
  for (const MetricField& f : metricFields()) out[f.name.c_str()] = f.get(metrics);
  py::dict log;
  for (const SampleField& f : sampleFields()) log[f.name.c_str()] = f.stack(simulation->log());
  out["log"] = log;
  std::vector<std::string> joints;
  for (int j = 0; j < simulation->model().jointCount(); ++j) joints.push_back(simulation->model().jointName(j));
  out["joint_names"] = joints;
  out["settings"] = settingsDict(settings);
  return out;
}

}  // namespace

void bindSim(py::module_& m) {
  m.def("walk", &walk, py::arg("robot"), py::arg("controller") = "method3", py::arg("cycles") = 1, py::kw_only(),
        py::arg("physics_floor") = false,
        "Walk the robot's crawl gait in MuJoCo (as `legik walk`) and return a dict: the WalkMetrics fields, "
        "'log' (the time series as numpy arrays, first axis the 500 Hz tick), 'joint_names' and 'settings'. "
        "controller: method1 | method2 | method3 | adaptive (or a BalanceMethod). Keyword settings override the "
        "robot's defaults (see walk_settings(robot)); physics_floor=True also times MuJoCo replaying the torques "
        "alone. Releases the GIL while it runs.");
  m.def("walk_settings",
        [](const RobotDescription& robot, const py::object& controller, int cycles, const py::kwargs& overrides) {
          return settingsDict(makeSettings(robot, controller, cycles, overrides));
        },
        py::arg("robot"), py::arg("controller") = "method3", py::arg("cycles") = 1,
        "the settings walk() would use, as a dict of its keyword names");
  m.def("standing_height", &sim::standingHeight, py::arg("model"), py::arg("robot"), py::arg("joints"),
        "base height at which the lowest foot sphere touches the floor, base level, joints at `joints`");
  m.def("generate_mjcf",
        [](const Model& model, const RobotDescription& robot) { return sim::generateMjcf(model, robot); },
        py::arg("model"), py::arg("robot"), "the MuJoCo scene (MJCF XML) generated from the model and description");
}

}  // namespace legik::python
