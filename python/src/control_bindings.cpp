// Torque control (legik/control/, legik/locomotion/locomotion_torque_controller.hpp): the
// contact-consistent inverse dynamics (the torques and contact forces realizing an acceleration,
// M a + h = S^T tau + J_c^T f) and the locomotion torque controller, one tick at a time.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "checks.hpp"
#include "legik/control/contact_consistent_torques.hpp"
#include "legik/locomotion/locomotion_torque_controller.hpp"

namespace legik::python {

namespace {

using Matrix = Eigen::Ref<const Eigen::MatrixXd>;
using Vector = Eigen::Ref<const Eigen::VectorXd>;

// The contact rows Jc (3k x nv) must fit the solver: k <= K, nv = n + 6.
void checkSolve(const ContactConsistentTorques& c, const Matrix& M, const Vector& h, const Matrix& Jc, const Vector& a) {
  const int nv = c.jointCount() + 6;
  if (M.rows() != nv || M.cols() != nv)
    throw InvalidArgument("M must be (" + std::to_string(nv) + ", " + std::to_string(nv) + "), got (" +
                          std::to_string(M.rows()) + ", " + std::to_string(M.cols()) + ")");
  checkSize(h.size(), nv, "h");
  checkSize(a.size(), nv, "a");
  if (Jc.cols() != nv || Jc.rows() % 3 != 0 || Jc.rows() > 3 * c.maxContacts())
    throw InvalidArgument("Jc must be (3k, " + std::to_string(nv) + ") with k <= " + std::to_string(c.maxContacts()) +
                          ", got (" + std::to_string(Jc.rows()) + ", " + std::to_string(Jc.cols()) + ")");
}

}  // namespace

void bindControl(py::module_& m) {
  py::class_<FeedbackGains>(m, "FeedbackGains", "PD gains of one task at the acceleration level: kp (1/s^2), kd (1/s)")
      .def(py::init([](double kp, double kd) { return FeedbackGains{kp, kd}; }), py::arg("kp") = 0.0, py::arg("kd") = 0.0)
      .def_readwrite("kp", &FeedbackGains::kp)
      .def_readwrite("kd", &FeedbackGains::kd);
  py::class_<AccelerationGains>(m, "AccelerationGains", "the PD law of the tasks at the acceleration level")
      .def(py::init<>())
      .def_readwrite("cog_xy", &AccelerationGains::cog_xy)
      .def_readwrite("swing", &AccelerationGains::swing)
      .def_readwrite("cog_height", &AccelerationGains::cog_height)
      .def_readwrite("orientation", &AccelerationGains::orientation)
      .def_readwrite("stance_damping", &AccelerationGains::stance_damping, "1/s");

  py::class_<ContactForceCheck>(m, "ContactForceCheck", "one contact force against unilaterality and Coulomb friction")
      .def_readonly("normal", &ContactForceCheck::normal)
      .def_readonly("tangential", &ContactForceCheck::tangential)
      .def_readonly("pushing", &ContactForceCheck::pushing)
      .def_readonly("in_cone", &ContactForceCheck::in_cone);
  py::class_<ContactTorques>(m, "ContactTorques", "the torques and contact forces of one solve (a copy)")
      .def_readonly("contact_count", &ContactTorques::contact_count)
      .def_readonly("tau", &ContactTorques::tau, "(n,) the torques satisfying the equation of motion (unclamped)")
      .def_readonly("tau_command", &ContactTorques::tau_command, "(n,) tau clamped into the torque limits")
      .def_property_readonly("forces",
                             [](const ContactTorques& t) { return Eigen::VectorXd(t.forces.head(3 * t.contact_count)); },
                             "(3k,) the contact forces, world, contact by contact")
      .def_property_readonly("contacts",
                             [](const ContactTorques& t) {
                               return std::vector<ContactForceCheck>(t.contacts.begin(), t.contacts.begin() + t.contact_count);
                             })
      .def_readonly("saturated", &ContactTorques::saturated)
      .def_readonly("saturated_count", &ContactTorques::saturated_count)
      .def_readonly("all_pushing", &ContactTorques::all_pushing)
      .def_readonly("all_in_cone", &ContactTorques::all_in_cone)
      .def_readonly("residual", &ContactTorques::residual, "|M a + h - S^T tau - Jc^T f|")
      .def_readonly("status", &ContactTorques::status);

  using C = ContactConsistentTorques;
  py::class_<C>(m, "ContactConsistentTorques",
                "Contact-consistent inverse dynamics without a QP (Mistry et al. 2010, Righetti et al. 2013): the "
                "minimum-norm torques tau and forces f with M a + h = S^T tau + Jc^T f, S = [I_n 0]")
      .def(py::init<int, int>(), py::arg("joint_count"), py::arg("max_contacts"))
      .def("set_friction", &C::setFriction, py::arg("mu"))
      .def("set_torque_limits",
           [](C& c, const Vector& limits) {
             checkSize(limits.size(), c.jointCount(), "limits");
             c.setTorqueLimits(limits);
           },
           py::arg("limits"))
      .def("solve",
           [](C& c, const Matrix& M, const Vector& h, const Matrix& Jc, const Vector& a) {
             checkSolve(c, M, h, Jc, a);
             return c.solve(M, h, Jc, a);
           },
           py::arg("M"), py::arg("h"), py::arg("Jc"), py::arg("a"),
           "the minimum-norm torques: M (nv, nv), h (nv,), Jc (3k, nv) the stacked contact Jacobians, a (nv,) -> "
           "ContactTorques")
      .def("solve_distributed",
           [](C& c, const Matrix& M, const Vector& h, const Matrix& Jc, const Vector& a, const Vector& shares) {
             checkSolve(c, M, h, Jc, a);
             checkSize(shares.size(), Jc.rows() / 3, "shares");
             return c.solveDistributed(M, h, Jc, a, shares);
           },
           py::arg("M"), py::arg("h"), py::arg("Jc"), py::arg("a"), py::arg("shares"),
           "the forces from the base rows by the weighted, pushing distribution (shares: k values in [0, 1]), "
           "then tau from the joint rows")
      .def_property_readonly("result", &C::result, py::return_value_policy::copy)
      .def_property_readonly("joint_count", &C::jointCount)
      .def_property_readonly("max_contacts", &C::maxContacts);

  py::class_<TorqueControlSettings>(m, "TorqueControlSettings", "legik/locomotion/locomotion_torque_controller.hpp")
      .def(py::init<>())
      .def_readwrite("controller", &TorqueControlSettings::controller, "BalanceConfig: the method and lambda")
      .def_readwrite("posture_damping", &TorqueControlSettings::posture_damping)
      .def_readwrite("gains", &TorqueControlSettings::gains, "AccelerationGains")
      .def_readwrite("friction", &TorqueControlSettings::friction)
      .def_readwrite("joint_armature", &TorqueControlSettings::joint_armature, "kg m^2 added to M's joint diagonal")
      .def_readwrite("torque_limits", &TorqueControlSettings::torque_limits, "(n,) N m; empty: unlimited");

  using T = LocomotionTorqueController;
  py::class_<T>(m, "LocomotionTorqueController",
                "The paper's controllers as joint torques: the tasks at the acceleration level (J a = x''* - J'v by "
                "method 1, 2, 3 or adaptive 3), then contact-consistent inverse dynamics with the stance feet as point "
                "contacts. Keeps its model alive.")
      .def(py::init([](const Model& model, const std::vector<int>& feet, const TorqueControlSettings& settings) {
             for (int f : feet) checkIndex(f, model.frameCount(), "foot frame");
             if (settings.torque_limits.size() != 0) checkSize(settings.torque_limits.size(), model.jointCount(), "torque_limits");
             return std::make_unique<T>(model, feet, settings);
           }),
           py::arg("model"), py::arg("foot_frames"), py::arg("settings") = TorqueControlSettings{}, py::keep_alive<1, 2>())
      .def("set_state",
           [](T& c, const Configuration& q, const Vector& v) {
             checkSize(q.joints.size(), c.tasks().data().body_position.size() - 1, "Configuration.joints");
             checkSize(v.size(), q.joints.size() + 6, "v");
             c.setState(q, v);
           },
           py::arg("q"), py::arg("v"), "stage 1: the measured state: kinematics, drifts, M (with the armature), h")
      .def("solve",
           [](T& c, const LocomotionReferences& refs, const py::object& shares) {
             if (shares.is_none()) return c.solve(refs);
             const std::vector<double> s = shares.cast<std::vector<double>>();
             checkSize(static_cast<long>(s.size()), c.tasks().legCount(), "shares");
             return c.solve(refs, s);
           },
           py::arg("refs"), py::arg("shares") = py::none(),
           "stage 2: the acceleration, then the torques and forces (ContactTorques, a copy); shares: per leg in [0, 1] "
           "for the load-ramped force distribution, None for the minimum-norm torques")
      .def_property("config", [](const T& c) { return c.tasks().config(); }, &T::setConfig)
      .def_property_readonly("acceleration", &T::acceleration, "(nv,) a of the last solve")
      .def_property_readonly("torques", &T::torques, py::return_value_policy::copy)
      .def_property_readonly("mass_matrix", &T::massMatrix, "(nv, nv) M(q) with the armature, of the last set_state")
      .def_property_readonly("nonlinear_effects", &T::nonlinearEffects, "(nv,) h(q, v) of the last set_state")
      .def_property_readonly("stance_jacobian", [](const T& c) { return Eigen::MatrixXd(c.tasks().stanceJacobian()); },
                             "(3k, nv) the constrained feet's contact Jacobians of the last solve, leg order")
      .def_property_readonly("data", [](const T& c) -> const Data& { return c.tasks().data(); },
                             py::return_value_policy::reference_internal, "kinematics of the last set_state")
      .def_property_readonly("cog", [](const T& c) { return Eigen::Vector3d(c.tasks().cog()); })
      .def("foot_position", [](const T& c, int leg) {
             checkIndex(leg, c.tasks().legCount(), "leg");
             return Eigen::Vector3d(c.tasks().footPosition(leg));
           }, py::arg("leg"));
}

}  // namespace legik::python
