// Rigid-body dynamics of the floating-base tree (legik/model/dynamics.hpp): inverse dynamics
// (RNEA), h, g, the mass matrix (CRBA), drifts J̇v and the centroidal momentum, NumPy in and out.
// Velocities and accelerations are (nv,) = [q̇_r (n); ṗ_b (3); ω_b (3)] (base: world), τ dual to
// them (the base entries: force and moment about the base origin, world).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "checks.hpp"
#include "legik/model/dynamics.hpp"
#include "numpy_views.hpp"

namespace legik::python {

namespace {

using Vector = Eigen::Ref<const Eigen::VectorXd>;

void checkState(const Model& model, const Data& data, const Configuration& q) {
  checkData(model, data);
  checkConfiguration(model, q);
}
void checkVelocity(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& v, const char* what) {
  checkSize(v.size(), model.velocityCount(), what);
}

}  // namespace

void bindDynamics(py::module_& m) {
  m.attr("gravity") = kGravity;
  m.def("inverse_dynamics",
        [](const Model& model, Data& data, const Configuration& q, const Vector& v, const Vector& a) {
          checkState(model, data, q);
          checkVelocity(model, v, "v");
          checkVelocity(model, a, "a");
          Eigen::VectorXd tau(model.velocityCount());
          inverseDynamics(model, data, q, v, a, tau);
          return tau;
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"),
        "tau = M(q) a + h(q, v) (nv,) by the recursive Newton-Euler algorithm; runs forward_kinematics and fills "
        "the body velocities, accelerations, forces and moments of data");
  m.def("nonlinear_effects",
        [](const Model& model, Data& data, const Configuration& q, const Vector& v) {
          checkState(model, data, q);
          checkVelocity(model, v, "v");
          Eigen::VectorXd h(model.velocityCount());
          nonlinearEffects(model, data, q, v, h);
          return h;
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
        "h(q, v) = C(q, v) v + g(q) (nv,): inverse_dynamics at a = 0");
  m.def("gravity_forces",
        [](const Model& model, Data& data, const Configuration& q) {
          checkState(model, data, q);
          Eigen::VectorXd g(model.velocityCount());
          gravityForces(model, data, q, g);
          return g;
        },
        py::arg("model"), py::arg("data"), py::arg("q"),
        "g(q) (nv,), the generalized gravity force (gravity (0, 0, -9.81)), in closed form from the subtrees' "
        "masses and COMs; runs forward_kinematics and center_of_gravity");
  m.def("mass_matrix",
        [](const Model& model, Data& data, const Configuration& q, const py::object& out) {
          checkState(model, data, q);
          const int nv = model.velocityCount();
          py::object result = out;
          if (out.is_none()) result = py::array_t<double, py::array::f_style>({nv, nv});
          Eigen::Map<Eigen::MatrixXd> M = outputMatrix<Eigen::Dynamic>(result, nv, nv);
          massMatrix(model, data, q, M);
          return result;
        },
        py::arg("model"), py::arg("data"), py::arg("q"), py::arg("out") = py::none(),
        "M(q) (nv, nv), symmetric positive definite, by the composite-rigid-body algorithm (Fortran order; out= a "
        "Fortran-ordered (nv, nv) float64 array to write into); runs forward_kinematics and center_of_gravity");
  m.def("body_velocities",
        [](const Model& model, Data& data, const Vector& v) {
          checkData(model, data);
          checkVelocity(model, v, "v");
          bodyVelocities(model, data, v);
        },
        py::arg("model"), py::arg("data"), py::arg("v"),
        "Stage (after forward_kinematics): the bodies' velocities and drifts for v, for the *_drift functions and "
        "centroidal_momentum");
  m.def("point_drift",
        [](const Data& data, int body, const Eigen::Vector3d& p) {
          checkIndex(body, static_cast<int>(data.body_position.size()), "body");
          return pointDrift(data, body, p);
        },
        py::arg("data"), py::arg("body"), py::arg("point"),
        "J̇v (3,) of the world point `point` fixed to `body` (after body_velocities): its acceleration at a = 0");
  m.def("frame_drift",
        [](const Model& model, const Data& data, int frame) {
          checkData(model, data);
          checkIndex(frame, model.frameCount(), "frame");
          return frameDrift(model, data, frame);
        },
        py::arg("model"), py::arg("data"), py::arg("frame"), "J̇v (3,) of a frame's origin (after body_velocities)");
  m.def("cog_drift",
        [](const Model& model, const Data& data) {
          checkData(model, data);
          return cogDrift(model, data);
        },
        py::arg("model"), py::arg("data"), "J̇v (3,) of the COG (after center_of_gravity and body_velocities)");
  m.def("centroidal_momentum",
        [](const Model& model, const Data& data) {
          checkData(model, data);
          return Eigen::VectorXd(centroidalMomentum(model, data));
        },
        py::arg("model"), py::arg("data"),
        "(6,) [linear momentum; angular momentum about the COG], world (after center_of_gravity and "
        "body_velocities)");
}

}  // namespace legik::python
