// The legik Python module (_legik), one bind function per layer of the C++ library. Each lives
// in its own file and adds its classes and functions to the module; module.cpp calls them in
// dependency order (a layer's types must be registered before the layers that use them).
#pragma once

#include <pybind11/pybind11.h>

namespace legik::python {

namespace py = pybind11;

void bindModel(pybind11::module_& m);        // model_bindings.cpp: Model, Data, Configuration, kinematics
void bindIk(pybind11::module_& m);           // ik_bindings.cpp: pseudo-inverse, tasks, resolvers, balance
void bindLocomotion(pybind11::module_& m);   // locomotion_bindings.cpp: gait parameters, quadruped tick
void bindTerrain(pybind11::module_& m);      // terrain_bindings.cpp: height maps, the built-in boards
void bindUrdf(pybind11::module_& m);         // urdf_bindings.cpp: URDF models, robot descriptions, terrain files
void bindDynamics(pybind11::module_& m);     // dynamics_bindings.cpp: RNEA, CRBA, h, g, drifts, momentum
void bindControl(pybind11::module_& m);      // control_bindings.cpp: contact-consistent torques, the torque controller
void bindDescribe(pybind11::module_& m);     // describe_bindings.cpp: `legik describe`
void bindSim(pybind11::module_& m);          // sim_bindings.cpp: the MuJoCo walk and its options
void bindStudies(pybind11::module_& m);      // study_bindings.cpp: `legik robustness` and `legik sweep`

}  // namespace legik::python
