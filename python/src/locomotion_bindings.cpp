// Gait parameters, task gains, references and the quadruped controller tick (legik/locomotion/).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "checks.hpp"
#include "legik/locomotion/gait_parameters.hpp"
#include "legik/locomotion/quadruped_controller.hpp"

namespace legik::python {

namespace {

template <int N>
void bindSplinePoint(py::module_& m, const char* name) {
  using P = SplinePoint<N>;
  using V = Eigen::Matrix<double, N, 1>;
  py::class_<P>(m, name, "position, velocity and acceleration of a trajectory at one instant")
      .def(py::init([](const V& p, const V& v, const V& a) { return P{p, v, a}; }), py::arg("position") = V::Zero(),
           py::arg("velocity") = V::Zero(), py::arg("acceleration") = V::Zero())
      .def_readwrite("position", &P::position)
      .def_readwrite("velocity", &P::velocity)
      .def_readwrite("acceleration", &P::acceleration);
}

void checkReferences(const QuadrupedReferences& refs) {
  if (refs.swing_leg < -1 || refs.swing_leg > 3)
    throw InvalidArgument("QuadrupedReferences.swing_leg must be -1 (none) or 0..3, got " + std::to_string(refs.swing_leg));
}

}  // namespace

void bindLocomotion(py::module_& m) {
  py::class_<GaitParameters>(m, "GaitParameters", "a static crawl on flat ground (legik/locomotion/gait_parameters.hpp)")
      .def(py::init<>())
      .def_readwrite("period", &GaitParameters::period)
      .def_readwrite("swing_order", &GaitParameters::swing_order)
      .def_readwrite("stride", &GaitParameters::stride)
      .def_readwrite("lift_height", &GaitParameters::lift_height)
      .def_readwrite("swing_fraction", &GaitParameters::swing_fraction)
      .def_readwrite("stability_margin", &GaitParameters::stability_margin)
      .def_readwrite("cog_centering", &GaitParameters::cog_centering)
      .def_readwrite("zmp_height", &GaitParameters::zmp_height)
      .def_readwrite("cycles", &GaitParameters::cycles)
      .def("validate", [](const GaitParameters& g) { validate(g); });

  py::class_<TaskGains>(m, "TaskGains", "K_p of law (24) per task, 1/s")
      .def(py::init([](double cog_xy, double swing, double cog_height, double orientation) {
             return TaskGains{cog_xy, swing, cog_height, orientation};
           }),
           py::arg("cog_xy") = TaskGains{}.cog_xy, py::arg("swing") = TaskGains{}.swing,
           py::arg("cog_height") = TaskGains{}.cog_height, py::arg("orientation") = TaskGains{}.orientation)
      .def_readwrite("cog_xy", &TaskGains::cog_xy)
      .def_readwrite("swing", &TaskGains::swing)
      .def_readwrite("cog_height", &TaskGains::cog_height)
      .def_readwrite("orientation", &TaskGains::orientation);

  bindSplinePoint<2>(m, "SplinePoint2d");
  bindSplinePoint<3>(m, "SplinePoint3d");

  // stance is a list copy: assign the whole list (refs.stance = [True, True, False, True]).
  py::class_<QuadrupedReferences>(m, "QuadrupedReferences", "what the gait asks for on one tick")
      .def(py::init<>())
      .def_readwrite("stance", &QuadrupedReferences::stance, "legs in contact (a list of 4 bools, assign it whole)")
      .def_readwrite("swing_leg", &QuadrupedReferences::swing_leg, "the leg tracking `swing`, or -1")
      .def_readwrite("swing", &QuadrupedReferences::swing, "desired swing foot position and velocity, world")
      .def_readwrite("cog", &QuadrupedReferences::cog, "desired COG xy position and velocity, world")
      .def_readwrite("cog_height", &QuadrupedReferences::cog_height)
      .def_readwrite("base_orientation", &QuadrupedReferences::base_orientation, "desired R_b (3x3)");

  py::class_<SwingDistortionResult>(m, "SwingDistortionResult", "equation (25)")
      .def_readonly("E2", &SwingDistortionResult::E2)
      .def_readonly("E3", &SwingDistortionResult::E3)
      .def_readonly("norm_E2", &SwingDistortionResult::norm_E2)
      .def_readonly("norm_E3", &SwingDistortionResult::norm_E3)
      .def_readonly("status", &SwingDistortionResult::status);

  using C = QuadrupedController;
  py::class_<C>(m, "QuadrupedController",
                "The paper's tick for a quadruped: kinematics at the measured q, the tasks of SPEC section 5, law "
                "(24) and one of the prioritized controllers. Keeps its model alive.")
      .def(py::init([](const Model& model, const std::array<int, 4>& feet, const BalanceConfig& config, const TaskGains& gains) {
             for (int f : feet) checkIndex(f, model.frameCount(), "foot frame");
             return std::make_unique<C>(model, feet, config, gains);
           }),
           py::arg("model"), py::arg("foot_frames"), py::arg("config") = BalanceConfig{}, py::arg("gains") = TaskGains{},
           py::keep_alive<1, 2>())
      .def_property("config", &C::config, &C::setConfig)
      .def("set_compute_distortion", &C::setComputeDistortion, py::arg("on"))
      .def("set_configuration",
           [](C& c, const Configuration& q) {
             checkSize(q.joints.size(), c.data().body_position.size() - 1, "Configuration.joints");
             c.setConfiguration(q);
           },
           py::arg("q"), "stage 1: the kinematics at the measured configuration")
      .def("solve",
           [](C& c, const QuadrupedReferences& refs) {
             checkReferences(refs);
             return c.solve(refs);  // a copy: the controller's own result changes on the next tick
           },
           py::arg("refs"), "stage 2: tasks, law (24), solve; returns a BalanceResult (a copy)")
      .def("update",
           [](C& c, const Configuration& q, const QuadrupedReferences& refs) {
             checkSize(q.joints.size(), c.data().body_position.size() - 1, "Configuration.joints");
             checkReferences(refs);
             return c.update(q, refs);
           },
           py::arg("q"), py::arg("refs"), "both stages: update(q, refs) -> BalanceResult (a copy)")
      .def_property_readonly("data", &C::data, py::return_value_policy::reference_internal, "kinematics of the last update")
      .def("foot_position", [](const C& c, int leg) {
             checkIndex(leg, 4, "leg");
             return Eigen::Vector3d(c.footPosition(leg));
           }, py::arg("leg"))
      .def_property_readonly("cog", [](const C& c) { return Eigen::Vector3d(c.cog()); })
      .def_property_readonly("result", &C::result, py::return_value_policy::copy)
      .def_property_readonly("distortion", &C::distortion, py::return_value_policy::copy)
      .def_property_readonly("distortion_computed", &C::distortionComputed);
}

}  // namespace legik::python
