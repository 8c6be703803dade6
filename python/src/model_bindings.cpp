// Model, Data, Configuration and the kinematics stages (legik/model/).
//
// NumPy conventions (docs/python.md): Jacobians come back as new (rows, nv) float64 arrays in
// Fortran (column-major) order, Eigen's own layout, moved out of C++ without a copy; indexing is
// the usual J[i, j]. Pass out= (a Fortran-ordered float64 array) to have C++ write into your
// array instead. Data's per-body and per-frame results are read-only views of Data's memory,
// updated by the next stage call: copy them (numpy.array(...)) to keep a snapshot.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.hpp"
#include "checks.hpp"
#include "legik/model/kinematics.hpp"
#include "numpy_views.hpp"

namespace legik::python {

namespace {

// An orientation given as a quaternion (w, x, y, z) or as a 3×3 rotation matrix.
Eigen::Quaterniond orientationFrom(const py::array_t<double>& a) {
  if (a.ndim() == 1 && a.shape(0) == 4) {
    const Eigen::Quaterniond q(a.at(0), a.at(1), a.at(2), a.at(3));
    const double norm = q.norm();
    if (!std::isfinite(norm) || norm < 1e-9)
      throw InvalidArgument("base_orientation: quaternion (w, x, y, z) must be finite and non-zero, norm " +
                            std::to_string(norm));
    return q.normalized();
  }
  if (a.ndim() == 2 && a.shape(0) == 3 && a.shape(1) == 3) {
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = a.at(i, j);
    // A rotation to well within float precision: RᵀR = I and det R = +1.
    const double error = (R.transpose() * R - Eigen::Matrix3d::Identity()).norm();
    if (!(error < 1e-6) || !(R.determinant() > 0))
      throw InvalidArgument("base_orientation: 3x3 matrix is not a rotation (|R^T R - I| = " +
                            std::to_string(error) + ", det " + std::to_string(R.determinant()) + ")");
    return Eigen::Quaterniond(R).normalized();
  }
  throw InvalidArgument("base_orientation must be a quaternion (w, x, y, z) of shape (4,) or a 3x3 rotation matrix");
}

py::array_t<double> wxyz(const Eigen::Quaterniond& q) {
  py::array_t<double> a(4);
  auto w = a.mutable_unchecked<1>();
  w(0) = q.w(), w(1) = q.x(), w(2) = q.y(), w(3) = q.z();
  return a;
}

std::vector<std::string> bodyNames(const Model& model) {
  std::vector<std::string> names;
  for (const Body& b : model.bodies()) names.push_back(b.name);
  return names;
}

// A per-joint array of a Body field (joint j is body j + 1).
template <class F>
Eigen::VectorXd perJoint(const Model& model, F field) {
  Eigen::VectorXd v(model.jointCount());
  for (int j = 0; j < model.jointCount(); ++j) v[j] = field(model.body(Model::bodyOfJoint(j)));
  return v;
}

void bindModelClass(py::module_& m) {
  py::class_<Model>(m, "Model",
                    "The immutable robot model: bodies joined by 1-DOF joints on a floating base, plus named "
                    "frames. Body 0 is the base; body b > 0 carries joint b - 1. Velocities are "
                    "[qdot_r (n); pdot_b (3); omega_b (3)], base velocities in world coordinates.")
      .def_property_readonly("name", &Model::name)
      .def_property_readonly("joint_count", &Model::jointCount, "n, the number of actuated joints")
      .def_property_readonly("velocity_count", &Model::velocityCount, "nv = n + 6, the Jacobians' columns")
      .def_property_readonly("body_count", &Model::bodyCount)
      .def_property_readonly("frame_count", &Model::frameCount)
      .def_property_readonly("base_linear_index", &Model::baseLinearIndex, "column of pdot_b in a Jacobian (n)")
      .def_property_readonly("base_angular_index", &Model::baseAngularIndex, "column of omega_b (n + 3)")
      .def_property_readonly("total_mass", &Model::totalMass)
      .def_property_readonly("joint_names",
                             [](const Model& model) {
                               std::vector<std::string> names;
                               for (int j = 0; j < model.jointCount(); ++j) names.push_back(model.jointName(j));
                               return names;
                             })
      .def_property_readonly("body_names", &bodyNames)
      .def_property_readonly("frame_names",
                             [](const Model& model) {
                               std::vector<std::string> names;
                               for (const Frame& f : model.frames()) names.push_back(f.name);
                               return names;
                             })
      .def_property_readonly("frame_bodies",
                             [](const Model& model) {
                               std::vector<int> bodies;
                               for (const Frame& f : model.frames()) bodies.push_back(f.body);
                               return bodies;
                             }, "the body each frame is fixed to")
      .def_property_readonly("body_parents",
                             [](const Model& model) {
                               std::vector<int> parents;
                               for (const Body& b : model.bodies()) parents.push_back(b.parent);
                               return parents;
                             }, "parent body of each body (-1 for the base)")
      .def_property_readonly("masses",
                             [](const Model& model) {
                               Eigen::VectorXd v(model.bodyCount());
                               for (int b = 0; b < model.bodyCount(); ++b) v[b] = model.body(b).mass;
                               return v;
                             }, "mass of each body [kg] (fixed-joint links merged in)")
      .def_property_readonly("body_coms_local",
                             [](const Model& model) {
                               Eigen::MatrixXd c(model.bodyCount(), 3);
                               for (int b = 0; b < model.bodyCount(); ++b) c.row(b) = model.body(b).com.transpose();
                               return c;
                             }, "(bodies, 3): each body's centre of mass in its own frame [m]")
      .def_property_readonly("inertias",
                             [](const Model& model) {
                               py::array_t<double> I({model.bodyCount(), 3, 3});
                               auto w = I.mutable_unchecked<3>();
                               for (int b = 0; b < model.bodyCount(); ++b)
                                 for (int i = 0; i < 3; ++i)
                                   for (int j = 0; j < 3; ++j) w(b, i, j) = model.body(b).inertia(i, j);
                               return I;
                             }, "(bodies, 3, 3): each body's inertia about its centre of mass, in its own frame [kg m^2]")
      .def_property_readonly("lower_limits", [](const Model& m) { return perJoint(m, [](const Body& b) { return b.lower_limit; }); })
      .def_property_readonly("upper_limits", [](const Model& m) { return perJoint(m, [](const Body& b) { return b.upper_limit; }); })
      .def_property_readonly("velocity_limits", [](const Model& m) { return perJoint(m, [](const Body& b) { return b.velocity_limit; }); })
      .def_property_readonly("effort_limits", [](const Model& m) { return perJoint(m, [](const Body& b) { return b.effort_limit; }); })
      .def_property_readonly("joint_types",
                             [](const Model& model) {
                               std::vector<std::string> types;
                               for (int j = 0; j < model.jointCount(); ++j)
                                 types.push_back(model.body(Model::bodyOfJoint(j)).joint_type == JointType::Revolute
                                                     ? "revolute" : "prismatic");
                               return types;
                             })
      .def("subtree_mass", [](const Model& model, int b) {
             checkIndex(b, model.bodyCount(), "body");
             return model.subtreeMass(b);
           }, py::arg("body"))
      .def("joint_index", &Model::jointIndex, py::arg("joint_name"), "raises ModelError for an unknown name")
      .def("body_index", &Model::bodyIndex, py::arg("body_name"))
      .def("frame_index", &Model::frameIndex, py::arg("frame_name"))
      .def("has_frame", &Model::hasFrame, py::arg("frame_name"))
      .def("__repr__", [](const Model& model) {
        return "<legik.Model '" + model.name() + "': " + std::to_string(model.jointCount()) + " joints, " +
               std::to_string(model.frameCount()) + " frames, " + std::to_string(model.totalMass()) + " kg>";
      });
}

void bindConfiguration(py::module_& m) {
  py::class_<Configuration>(m, "Configuration",
                            "A floating-base configuration: joints q_r (n), base_position p_b (world) and "
                            "base_orientation R_b. joints and base_position are writable views of the C++ "
                            "vectors; base_orientation is a copy as (w, x, y, z) (Eigen stores x, y, z, w).")
      .def(py::init([](const Eigen::VectorXd& joints, const Eigen::Vector3d& position, const py::object& orientation) {
             Configuration q;
             q.joints = joints;
             q.base_position = position;
             if (!orientation.is_none()) q.base_orientation = orientationFrom(orientation.cast<py::array_t<double>>());
             return q;
           }),
           py::arg("joints"), py::arg("base_position") = Eigen::Vector3d::Zero(), py::arg("base_orientation") = py::none())
      .def_static("neutral", &Configuration::neutral, py::arg("model"),
                  "joints at zero (clamped into their limits), base at the origin, unrotated")
      .def_property(
          "joints", [](Configuration& q) -> Eigen::VectorXd& { return q.joints; },
          [](Configuration& q, const Eigen::VectorXd& joints) {
            // Same size only (an empty one may be sized once): a resize would free the memory that
            // earlier views of `joints` read; an equal-size assignment writes in place.
            if (q.joints.size() != 0) checkSize(joints.size(), q.joints.size(), "joints");
            q.joints = joints;
          },
          py::return_value_policy::reference_internal)
      .def_property(
          "base_position", [](Configuration& q) -> Eigen::Vector3d& { return q.base_position; },
          [](Configuration& q, const Eigen::Vector3d& p) { q.base_position = p; },
          py::return_value_policy::reference_internal)
      .def_property(
          "base_orientation", [](const Configuration& q) { return wxyz(q.base_orientation); },
          [](Configuration& q, const py::array_t<double>& a) { q.base_orientation = orientationFrom(a); },
          "unit quaternion (w, x, y, z), a copy; set from (w, x, y, z) or a 3x3 rotation")
      .def_property(
          "base_rotation", [](const Configuration& q) { return Eigen::Matrix3d(q.base_orientation.toRotationMatrix()); },
          [](Configuration& q, const py::array_t<double>& a) { q.base_orientation = orientationFrom(a); },
          "R_b as a 3x3 matrix (a copy)")
      .def("copy", [](const Configuration& q) { return q; })
      .def("__copy__", [](const Configuration& q) { return q; })
      .def("__deepcopy__", [](const Configuration& q, py::dict) { return q; }, py::arg("memo"));

  m.def("integrate",
        [](const Model& model, const Configuration& q, const Eigen::Ref<const Eigen::VectorXd>& v, double dt) {
          checkConfiguration(model, q);
          checkSize(v.size(), model.velocityCount(), "v");
          Configuration out = q;
          integrate(model, out, v, dt);
          return out;
        },
        py::arg("model"), py::arg("q"), py::arg("v"), py::arg("dt"),
        "q (+) v dt as a new Configuration: joints and position Euler-integrated, R_b <- exp([omega dt]x) R_b");
  m.def("rotation_log", &rotationLog, py::arg("R"), "the rotation vector theta*u of a 3x3 rotation (SO(3) log)");
}

void bindData(py::module_& m) {
  py::class_<Data>(m, "Data",
                   "The kinematics workspace of one model (one per thread). Its arrays are read-only views "
                   "of the C++ memory, refreshed by each stage call; it keeps its model alive.")
      .def(py::init<const Model&>(), py::arg("model"), py::keep_alive<1, 2>())
      .def_property_readonly("body_positions", [](py::object self) { return pointsView(self.cast<Data&>().body_position, self); },
                             "(bodies, 3) world origin of each body frame (forward_kinematics)")
      .def_property_readonly("body_rotations", [](py::object self) { return rotationsView(self.cast<Data&>().body_rotation, self); },
                             "(bodies, 3, 3) world rotation of each body frame")
      .def_property_readonly("joint_axes", [](py::object self) { return pointsView(self.cast<Data&>().joint_axis, self); },
                             "(bodies, 3) world axis of each body's joint (row 0, the base, unused)")
      .def_property_readonly("frame_positions", [](py::object self) { return pointsView(self.cast<Data&>().frame_position, self); },
                             "(frames, 3) world position of each frame")
      .def_property_readonly("frame_rotations", [](py::object self) { return rotationsView(self.cast<Data&>().frame_rotation, self); },
                             "(frames, 3, 3) world rotation of each frame")
      .def_property_readonly("body_coms", [](py::object self) { return pointsView(self.cast<Data&>().body_com, self); },
                             "(bodies, 3) world COM of each body (center_of_gravity)")
      .def_property_readonly("subtree_coms", [](py::object self) { return pointsView(self.cast<Data&>().subtree_com, self); },
                             "(bodies, 3) mass-weighted COM of each body's subtree")
      .def_property_readonly("cog", [](py::object self) {
        Data& d = self.cast<Data&>();
        py::array a(py::dtype::of<double>(), {py::ssize_t{3}}, {py::ssize_t{sizeof(double)}}, d.cog.data(), self);
        a.attr("setflags")(py::arg("write") = false);
        return a;
      }, "(3,) p_cog = sum m_k c_k / M, world (center_of_gravity), equation (6)");
}

// Returns a new (Rows, nv) Jacobian, or writes the caller's Fortran-ordered `out` and returns it.
template <int Rows, class Fill>
py::object jacobian(const Model& model, const py::object& out, Fill fill) {
  using Matrix = Eigen::Matrix<double, Rows, Eigen::Dynamic>;
  if (out.is_none()) {
    Matrix J(Rows, model.velocityCount());
    fill(Eigen::Ref<Matrix>(J));
    return py::cast(std::move(J));
  }
  Eigen::Map<Matrix> J = outputMatrix<Rows>(out, Rows, model.velocityCount());
  fill(Eigen::Ref<Matrix>(J));
  return out;
}

void bindKinematics(py::module_& m) {
  m.def("forward_kinematics",
        [](const Model& model, Data& data, const Configuration& q) {
          checkData(model, data);
          checkConfiguration(model, q);
          forwardKinematics(model, data, q);
        },
        py::arg("model"), py::arg("data"), py::arg("q"),
        "Stage 1: placements of all bodies and frames at q (fills data.body_*, joint_axes, frame_*)");
  m.def("center_of_gravity",
        [](const Model& model, Data& data) {
          checkData(model, data);
          centerOfGravity(model, data);
        },
        py::arg("model"), py::arg("data"), "Stage 2 (after forward_kinematics): body and subtree COMs, data.cog (6)");
  m.def("point_position",
        [](const Data& data, int body, const Eigen::Vector3d& offset) {
          checkIndex(body, static_cast<int>(data.body_position.size()), "body");
          return pointPosition(data, body, offset);
        },
        py::arg("data"), py::arg("body"), py::arg("offset"), "world position of a point given in a body's frame");
  m.def("point_jacobian",
        [](const Model& model, const Data& data, int body, const Eigen::Vector3d& p, const py::object& out) {
          checkData(model, data);
          checkIndex(body, model.bodyCount(), "body");
          return jacobian<3>(model, out, [&](Eigen::Ref<Matrix3X> J) { pointJacobian(model, data, body, p, J); });
        },
        py::arg("model"), py::arg("data"), py::arg("body"), py::arg("point"), py::arg("out") = py::none(),
        "(3, nv) Jacobian of a world point rigidly attached to `body`, equation (4) (after forward_kinematics)");
  m.def("frame_position_jacobian",
        [](const Model& model, const Data& data, int frame, const py::object& out) {
          checkData(model, data);
          checkIndex(frame, model.frameCount(), "frame");
          return jacobian<3>(model, out, [&](Eigen::Ref<Matrix3X> J) { framePositionJacobian(model, data, frame, J); });
        },
        py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("out") = py::none(),
        "(3, nv) Jacobian of a frame's origin (after forward_kinematics): the feet's Jacobians");
  m.def("frame_jacobian",
        [](const Model& model, const Data& data, int frame, const py::object& out) {
          checkData(model, data);
          checkIndex(frame, model.frameCount(), "frame");
          return jacobian<6>(model, out, [&](Eigen::Ref<Matrix6X> J) { frameJacobian(model, data, frame, J); });
        },
        py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("out") = py::none(),
        "(6, nv) Jacobian of a frame: rows [linear velocity of its origin; angular velocity], world");
  m.def("base_jacobian",
        [](const Model& model, const py::object& out) {
          return jacobian<6>(model, out, [&](Eigen::Ref<Matrix6X> J) { baseJacobian(model, J); });
        },
        py::arg("model"), py::arg("out") = py::none(), "(6, nv) base Jacobian (5): [0 I_6]");
  m.def("cog_jacobian",
        [](const Model& model, const Data& data, const py::object& out) {
          checkData(model, data);
          return jacobian<3>(model, out, [&](Eigen::Ref<Matrix3X> J) { cogJacobian(model, data, J); });
        },
        py::arg("model"), py::arg("data"), py::arg("out") = py::none(),
        "(3, nv) COG Jacobian (7)-(8) (after center_of_gravity)");
}

}  // namespace

void bindModel(py::module_& m) {
  bindModelClass(m);
  bindConfiguration(m);
  bindData(m);
  bindKinematics(m);
}

}  // namespace legik::python
