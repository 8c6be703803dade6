// The compiled part of the `legik` Python package (legik._legik; python/legik/__init__.py
// re-exports it). C++ exceptions arrive with their one-line message: legik::InvalidArgument as
// legik.InvalidArgument (a ValueError), legik::ModelError as legik.ModelError (a RuntimeError).
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "legik/error.hpp"

PYBIND11_MODULE(_legik, m) {
  m.doc() = "Prioritized floating-base inverse kinematics for legged robots (C++ bindings)";
  pybind11::register_exception<legik::InvalidArgument>(m, "InvalidArgument", PyExc_ValueError);
  pybind11::register_exception<legik::ModelError>(m, "ModelError", PyExc_RuntimeError);
  legik::python::bindModel(m);
  legik::python::bindIk(m);
  legik::python::bindDynamics(m);
  legik::python::bindLocomotion(m);
  legik::python::bindControl(m);
  legik::python::bindTerrain(m);
  legik::python::bindUrdf(m);
  legik::python::bindDescribe(m);
#ifdef LEGIK_PYTHON_WITH_SIM
  legik::python::bindSim(m);
  legik::python::bindStudies(m);
  m.attr("has_sim") = true;
#else
  m.attr("has_sim") = false;
#endif
}
