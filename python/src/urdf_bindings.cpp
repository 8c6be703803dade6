// URDF models and robot descriptions (legik/urdf/).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <fstream>

#include "bindings.hpp"
#include "legik/error.hpp"
#include "legik/urdf/robot_description.hpp"
#include "legik/urdf/terrain_file.hpp"
#include "legik/urdf/urdf_loader.hpp"

namespace legik::python {

void bindUrdf(py::module_& m) {
  m.def("load_urdf", [](const std::string& path) { return urdf::loadModel(path); }, py::arg("path"),
        "a Model from a URDF file (raises ModelError naming the file and the problem)");

  m.def("load_terrain", &loadBoard, py::arg("name_or_path"), py::arg("seed") = 1,
        "a built-in board by name, else a *.terrain.json file as a Board (raises ModelError 'FILE: problem')");
  m.def("save_terrain",
        [](const HeightMap& map, const std::string& path, double friction) {
          std::ofstream out(path);
          if (!out) throw ModelError(path + ": cannot write the terrain file");
          out << terrainFileText(map, friction);
        },
        py::arg("map"), py::arg("path"), py::arg("friction") = -1.0,
        "writes `map` as a *.terrain.json file (friction < 0: none given)");

  py::class_<LegDescription>(m, "LegDescription")
      .def_readwrite("name", &LegDescription::name)
      .def_readwrite("foot_link", &LegDescription::foot_link)
      .def_readwrite("foot_offset", &LegDescription::foot_offset)
      .def_readwrite("knee_joint", &LegDescription::knee_joint);
  py::class_<ServoGains>(m, "ServoGains", "one joint kind's servo: kp, kd, armature")
      .def(py::init<>())
      .def_readwrite("kp", &ServoGains::kp)
      .def_readwrite("kd", &ServoGains::kd)
      .def_readwrite("armature", &ServoGains::armature);
  py::class_<ServoSettings>(m, "ServoSettings")
      .def_readwrite("kp", &ServoSettings::kp, "N m/rad (revolute joints)")
      .def_readwrite("kd", &ServoSettings::kd, "N m s/rad (revolute joints)")
      .def_readwrite("armature", &ServoSettings::armature, "kg m^2 (revolute joints)")
      .def_readwrite("prismatic", &ServoSettings::prismatic,
                     "the prismatic joints' ServoGains (N/m, N s/m, kg) or None (they use the numbers above); "
                     "a copy: assign it whole");
  py::class_<GaitDefaults>(m, "GaitDefaults")
      .def_readwrite("period", &GaitDefaults::period)
      .def_readwrite("stride", &GaitDefaults::stride)
      .def_readwrite("lift", &GaitDefaults::lift)
      .def_readwrite("margin", &GaitDefaults::margin)
      .def_readwrite("swing_order", &GaitDefaults::swing_order);

  // List and dict fields (legs, stance, torque_limit_overrides) are copies: assign them whole.
  py::class_<RobotDescription>(m, "RobotDescription",
                               "a *.robot.json beside its URDF: feet, leg order, stance, servos, gait defaults")
      .def_static("load", &RobotDescription::load, py::arg("path"),
                  "raises ModelError 'FILE: problem' for a missing file, bad JSON, a missing or mistyped field")
      .def("build_model", &RobotDescription::buildModel, "the URDF model plus one frame per foot, '<leg>_foot'")
      .def("foot_frames", &RobotDescription::footFrames, py::arg("model"), "frame index of each foot, in leg order")
      .def("stance_joints", &RobotDescription::stanceJoints, py::arg("model"), "stance angles in the model's joint order")
      .def("torque_limits", &RobotDescription::torqueLimits, py::arg("model"), "torque limit per joint, model order")
      .def_readwrite("name", &RobotDescription::name)
      .def_readwrite("source", &RobotDescription::source)
      .def_readwrite("urdf_path", &RobotDescription::urdf_path)
      .def_readwrite("legs", &RobotDescription::legs)
      .def_readwrite("foot_radius", &RobotDescription::foot_radius)
      .def_readwrite("stance", &RobotDescription::stance, "joint name -> stance angle")
      .def_readwrite("servo", &RobotDescription::servo)
      .def_readwrite("torque_limit_overrides", &RobotDescription::torque_limits, "joint name -> limit overriding the URDF")
      .def_readwrite("friction", &RobotDescription::friction)
      .def_readwrite("gait", &RobotDescription::gait)
      .def("__repr__", [](const RobotDescription& r) {
        return "<legik.RobotDescription '" + r.name + "' from " + r.source + ">";
      });
}

}  // namespace legik::python
