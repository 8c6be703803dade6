// `legik describe` from Python (legik/urdf/robot_describer.hpp): a robot description inferred
// from a URDF, with what was inferred by which rule and what could not be.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "legik/urdf/robot_describer.hpp"

namespace legik::python {

void bindDescribe(py::module_& m) {
  using urdf::DescribedLeg;
  using urdf::DescribedRobot;
  using urdf::DescribedServo;
  using urdf::OtherChain;
  py::class_<DescribedLeg>(m, "DescribedLeg", "a leg as `legik describe` found it")
      .def_readonly("name", &DescribedLeg::name)
      .def_readonly("name_note", &DescribedLeg::name_note)
      .def_readonly("joints", &DescribedLeg::joints)
      .def_readonly("foot_rule", &DescribedLeg::foot_rule)
      .def_readonly("foot_guessed", &DescribedLeg::foot_guessed)
      .def_readonly("foot_radius", &DescribedLeg::foot_radius)
      .def_readonly("hip_joint", &DescribedLeg::hip_joint)
      .def_readonly("knee_joint", &DescribedLeg::knee_joint)
      .def_readonly("knee_straight", &DescribedLeg::knee_straight)
      .def_readonly("knee_bend", &DescribedLeg::knee_bend)
      .def_readonly("knee_rule", &DescribedLeg::knee_rule)
      .def_readonly("length", &DescribedLeg::length)
      .def_readonly("hip", &DescribedLeg::hip)
      .def_readonly("foot_target", &DescribedLeg::foot_target)
      .def_readonly("stance_error", &DescribedLeg::stance_error)
      .def_readonly("vertical_compliance", &DescribedLeg::vertical_compliance)
      .def_readonly("prismatic_compliance", &DescribedLeg::prismatic_compliance);
  py::class_<OtherChain>(m, "OtherChain", "a chain that is not a leg (its tip is too high)")
      .def_readonly("joints", &OtherChain::joints)
      .def_readonly("tip", &OtherChain::tip)
      .def_readonly("depth", &OtherChain::depth);
  py::class_<urdf::DescribedGains>(m, "DescribedGains", "the servo rule's numbers for one joint kind")
      .def_readonly("sag", &urdf::DescribedGains::sag)
      .def_readonly("min_inertia", &urdf::DescribedGains::min_inertia)
      .def_readonly("omega_dt", &urdf::DescribedGains::omega_dt)
      .def_readonly("zeta_min", &urdf::DescribedGains::zeta_min)
      .def_readonly("zeta_max", &urdf::DescribedGains::zeta_max);
  py::class_<DescribedServo>(m, "DescribedServo", "the servo rule's numbers")
      .def_readonly("weight_share", &DescribedServo::weight_share)
      .def_readonly("sag", &DescribedServo::sag)
      .def_readonly("min_inertia", &DescribedServo::min_inertia)
      .def_readonly("omega_dt", &DescribedServo::omega_dt)
      .def_readonly("zeta_min", &DescribedServo::zeta_min)
      .def_readonly("zeta_max", &DescribedServo::zeta_max)
      .def_readonly("prismatic_joints", &DescribedServo::prismatic_joints)
      .def_readonly("prismatic", &DescribedServo::prismatic)
      .def_readonly("leg_sag_max", &DescribedServo::leg_sag_max);
  py::class_<DescribedRobot>(m, "DescribedRobot",
                             "what `legik describe` inferred from a URDF: .description (a RobotDescription), the legs, "
                             "the rules' numbers and .unknowns; str() is the command's report")
      .def_readonly("description", &DescribedRobot::description)
      .def_readonly("joint_order", &DescribedRobot::joint_order)
      .def_readonly("base_link", &DescribedRobot::base_link)
      .def_readonly("legs", &DescribedRobot::legs)
      .def_readonly("other_chains", &DescribedRobot::other_chains)
      .def_readonly("unplaced_joints", &DescribedRobot::unplaced_joints)
      .def_readonly("mass", &DescribedRobot::mass)
      .def_readonly("leg_length", &DescribedRobot::leg_length)
      .def_readonly("foot_depth", &DescribedRobot::foot_depth)
      .def_readonly("standing_height", &DescribedRobot::standing_height)
      .def_readonly("servo", &DescribedRobot::servo)
      .def_readonly("torque_filled", &DescribedRobot::torque_filled)
      .def_readonly("torque_fill", &DescribedRobot::torque_fill)
      .def_readonly("gait_scale", &DescribedRobot::gait_scale)
      .def_readonly("unknowns", &DescribedRobot::unknowns)
      .def_readonly("urdf_warnings", &DescribedRobot::urdf_warnings)
      .def("json", &urdf::descriptionJson, py::arg("description_path"),
           "the description as the *.robot.json text, its \"urdf\" relative to the folder of description_path")
      .def("__str__", &urdf::describeReport)
      .def("__repr__", [](const DescribedRobot& r) {
        return "<legik.DescribedRobot '" + r.description.name + "', " + std::to_string(r.legs.size()) + " legs>";
      });
  m.def(
      "describe",
      [](const py::object& urdf_path, const py::object& out, bool force) {
        const py::object fspath = py::module_::import("os").attr("fspath");
        const std::string urdf = fspath(urdf_path).cast<std::string>();
        DescribedRobot robot = urdf::describeRobot(urdf);
        if (!out.is_none()) urdf::writeDescription(robot, urdf, fspath(out).cast<std::string>(), force);
        return robot;
      },
      py::arg("urdf_path"), py::arg("out") = py::none(), py::arg("force") = false,
      "`legik describe`: a robot description inferred from a URDF, as a DescribedRobot (str() is the command's "
      "report). out: also write it as a *.robot.json there (refused for fewer than three legs, or if the file exists "
      "unless force) and check it loads back as a walk will load it; legik.walk(out, ...) then walks it.");
}

}  // namespace legik::python
