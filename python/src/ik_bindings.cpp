// Pseudo-inverses and null-space tools, tasks and their stack, the priority resolvers
// (12)/(14)/(16) and the balance controllers (17)/(19)/(23) (legik/ik/).
//
// Matrices in: Eigen::Ref<const MatrixXd>, so a float64 Fortran-ordered array is read in place
// and anything else (C order, other dtypes) is converted into a temporary copy first.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

#include "bindings.hpp"
#include "checks.hpp"
#include "legik/ik/balance_controller.hpp"
#include "legik/ik/prioritization.hpp"
#include "legik/ik/pseudo_inverse.hpp"
#include "legik/ik/task_stack.hpp"

namespace legik::python {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using ConstMatrixRef = Eigen::Ref<const MatrixXd>;
using ConstVectorRef = Eigen::Ref<const VectorXd>;

// PseudoInverse asserts (in debug builds only) that factorize() ran before a solve; from Python
// that precondition is checked, so the wrapper remembers whether the current matrix is factorized.
struct PyPseudoInverse {
  PseudoInverse pinv;
  bool factorized = false;

  void requireFactorized() const {
    if (!factorized) throw InvalidArgument("PseudoInverse: call factorize() (or compute()) after set_matrix() first");
  }
};

// An optional matrix argument read like a required one (in place when the layout allows): the
// caster owns the converted copy, if any, for as long as the Ref is used.
template <class Ref>
struct OptionalRef {
  py::detail::make_caster<Ref> caster;
  std::optional<Ref> ref;
  OptionalRef(const py::object& obj, const char* what) {
    if (obj.is_none()) return;
    if (!caster.load(obj, true))
      throw InvalidArgument(std::string(what) + " must be a float64-convertible array");
    ref.emplace(py::detail::cast_op<Ref>(caster));
  }
};

void bindEnums(py::module_& m) {
  py::enum_<SolveStatus>(m, "SolveStatus")
      .value("ok", SolveStatus::Ok)
      .value("singular", SolveStatus::Singular);
  py::enum_<Analysis>(m, "Analysis").value("full", Analysis::Full).value("sigma_min", Analysis::SigmaMin);
  py::enum_<PinvMethod>(m, "PinvMethod").value("cholesky", PinvMethod::Cholesky).value("svd", PinvMethod::Svd);
  py::enum_<Prioritization>(m, "Prioritization")
      .value("augmented", Prioritization::Augmented)
      .value("recursive", Prioritization::Recursive)
      .value("singularity_robust", Prioritization::SingularityRobust);
  py::enum_<BalanceMethod>(m, "BalanceMethod")
      .value("method1", BalanceMethod::Method1)
      .value("method2", BalanceMethod::Method2)
      .value("method3", BalanceMethod::Method3)
      .value("adaptive_method3", BalanceMethod::AdaptiveMethod3);
}

void bindPseudoInverse(py::module_& m) {
  py::class_<MatrixDiagnostics>(m, "MatrixDiagnostics")
      .def_readonly("rank", &MatrixDiagnostics::rank)
      .def_readonly("sigma_min", &MatrixDiagnostics::sigma_min)
      .def_readonly("sigma_max", &MatrixDiagnostics::sigma_max)
      .def_readonly("condition", &MatrixDiagnostics::condition)
      .def_readonly("manipulability", &MatrixDiagnostics::manipulability);

  using P = PyPseudoInverse;
  py::class_<P>(m, "PseudoInverse",
                "J# (Moore-Penrose) or J^{#lambda} = J^T (J J^T + lambda^2 I)^-1 of one matrix, and its null-space "
                "projector N = I - J# J, with a preallocated workspace: set_matrix, [analyze], factorize, then "
                "solve / project_null_space (or compute = all three).")
      .def(py::init([](int max_rows, int max_cols) {
             auto p = std::make_unique<P>();
             p->pinv.reserve(max_rows, max_cols);
             return p;
           }),
           py::arg("max_rows"), py::arg("max_cols"))
      .def_property("tolerance", [](const P& p) { return p.pinv.tolerance(); },
                    [](P& p, double t) { p.pinv.setTolerance(t); }, "singular values below it count as zero")
      .def_property_readonly("max_rows", [](const P& p) { return p.pinv.maxRows(); })
      .def_property_readonly("max_cols", [](const P& p) { return p.pinv.maxCols(); })
      .def_property_readonly("rows", [](const P& p) { return p.pinv.rows(); })
      .def_property_readonly("cols", [](const P& p) { return p.pinv.cols(); })
      .def_property_readonly("damping", [](const P& p) { return p.pinv.damping(); })
      .def_property_readonly("status", [](const P& p) { return p.pinv.status(); })
      .def_property_readonly("used_svd", [](const P& p) { return p.pinv.usedSvd(); })
      .def_property_readonly("diagnostics", [](const P& p) { return p.pinv.diagnostics(); })
      .def_property_readonly("matrix", [](const P& p) { return MatrixXd(p.pinv.matrix()); }, "the stored J (a copy)")
      .def("set_matrix", [](P& p, const ConstMatrixRef& J) {
             p.pinv.setMatrix(J);
             p.factorized = false;
           }, py::arg("J"))
      .def("analyze", [](P& p, Analysis what) { return p.pinv.analyze(what); }, py::arg("what") = Analysis::Full)
      .def("factorize", [](P& p, double lambda, PinvMethod method) {
             const SolveStatus s = p.pinv.factorize(lambda, method);
             p.factorized = true;
             return s;
           }, py::arg("lambda_") = 0.0, py::arg("method") = PinvMethod::Cholesky)
      .def("compute", [](P& p, const ConstMatrixRef& J, double lambda, PinvMethod method) {
             p.factorized = false;
             const SolveStatus s = p.pinv.compute(J, lambda, method);
             p.factorized = true;
             return s;
           }, py::arg("J"), py::arg("lambda_") = 0.0, py::arg("method") = PinvMethod::Cholesky)
      .def("solve", [](P& p, const ConstVectorRef& b) {
             p.requireFactorized();
             checkSize(b.size(), p.pinv.rows(), "b");
             VectorXd x(p.pinv.cols());
             p.pinv.solve(b, x);
             return x;
           }, py::arg("b"), "x = J# b")
      .def("project_null_space", [](P& p, const ConstVectorRef& y) {
             p.requireFactorized();
             checkSize(y.size(), p.pinv.cols(), "y");
             VectorXd x(p.pinv.cols());
             p.pinv.projectNullSpace(y, x);
             return x;
           }, py::arg("y"), "x = N y = y - J# (J y), without forming N")
      .def("solve_matrix", [](P& p, const ConstMatrixRef& B) {
             p.requireFactorized();
             checkSize(B.rows(), p.pinv.rows(), "B's rows");
             if (B.cols() > std::max(p.pinv.maxRows(), p.pinv.maxCols()))
               throw InvalidArgument("B has " + std::to_string(B.cols()) + " columns, at most max(max_rows, max_cols)");
             MatrixXd X(p.pinv.cols(), B.cols());
             p.pinv.solveMatrix(B, X);
             return X;
           }, py::arg("B"), "X = J# B")
      .def("project_null_space_left", [](P& p, const ConstMatrixRef& M) {
             p.requireFactorized();
             checkSize(M.rows(), p.pinv.cols(), "M's rows");
             if (M.cols() > std::max(p.pinv.maxRows(), p.pinv.maxCols()))
               throw InvalidArgument("M has " + std::to_string(M.cols()) + " columns, at most max(max_rows, max_cols)");
             MatrixXd X(M.rows(), M.cols());
             p.pinv.projectNullSpaceLeft(M, X);
             return X;
           }, py::arg("M"), "X = N M")
      .def("project_null_space_right", [](P& p, const ConstMatrixRef& M) {
             p.requireFactorized();
             checkSize(M.cols(), p.pinv.cols(), "M's columns");
             if (M.rows() > std::max(p.pinv.maxRows(), p.pinv.maxCols()))
               throw InvalidArgument("M has " + std::to_string(M.rows()) + " rows, at most max(max_rows, max_cols)");
             MatrixXd X(M.rows(), M.cols());
             p.pinv.projectNullSpaceRight(M, X);
             return X;
           }, py::arg("M"), "X = M N")
      .def("pseudo_inverse", [](P& p) {
             p.requireFactorized();
             MatrixXd out(p.pinv.cols(), p.pinv.rows());
             p.pinv.pseudoInverse(out);
             return out;
           }, "J# formed (cols x rows)")
      .def("null_space_projector", [](P& p) {
             p.requireFactorized();
             MatrixXd out(p.pinv.cols(), p.pinv.cols());
             p.pinv.nullSpaceProjector(out);
             return out;
           }, "N formed (cols x cols)");

  // One-shot conveniences over a workspace of J's size.
  auto oneShot = [](const ConstMatrixRef& J, double lambda, double tolerance, bool projector) {
    PseudoInverse p(static_cast<int>(J.rows()), static_cast<int>(J.cols()));
    p.setTolerance(tolerance);
    p.compute(J, lambda);
    MatrixXd out(J.cols(), projector ? J.cols() : J.rows());
    if (projector) p.nullSpaceProjector(out); else p.pseudoInverse(out);
    return out;
  };
  m.def("pseudo_inverse", [oneShot](const ConstMatrixRef& J, double lambda, double tolerance) {
          return oneShot(J, lambda, tolerance, false);
        }, py::arg("J"), py::arg("lambda_") = 0.0, py::arg("tolerance") = PseudoInverse::kDefaultTolerance,
        "J# (lambda_ = 0) or J^{#lambda} of a matrix");
  m.def("null_space_projector", [oneShot](const ConstMatrixRef& J, double lambda, double tolerance) {
          return oneShot(J, lambda, tolerance, true);
        }, py::arg("J"), py::arg("lambda_") = 0.0, py::arg("tolerance") = PseudoInverse::kDefaultTolerance,
        "N = I - J# J (or N^lambda) of a matrix");
}

// A view of a task's rows inside its capacity-sized storage (rows × nv, column stride = capacity).
using TaskMatrixMap = Eigen::Map<MatrixXd, 0, Eigen::OuterStride<>>;

void bindTasks(py::module_& m) {
  m.def("feedback_velocity",
        [](const ConstVectorRef& xdot_d, const ConstVectorRef& x_d, const ConstVectorRef& x, const ConstVectorRef& gains) {
          checkSize(x_d.size(), xdot_d.size(), "x_desired");
          checkSize(x.size(), xdot_d.size(), "x_measured");
          checkSize(gains.size(), xdot_d.size(), "gains");
          VectorXd out(xdot_d.size());
          feedbackVelocity(xdot_d, x_d, x, gains, out);
          return out;
        },
        py::arg("xdot_desired"), py::arg("x_desired"), py::arg("x_measured"), py::arg("gains"),
        "law (24): xdot = xdot_d + K_p (x_d - x), K_p = diag(gains)");

  py::class_<Task>(m, "Task", "A task of a TaskStack: jacobian (rows x nv), velocity and gains are writable views.")
      .def_property_readonly("name", &Task::name)
      .def_property_readonly("level", &Task::level)
      .def_property_readonly("rows", &Task::rows)
      .def_property_readonly("max_rows", &Task::maxRows)
      .def_property_readonly("enabled", &Task::enabled)
      .def_property(
          "jacobian",
          [](Task& t) {
            auto J = t.jacobian();
            return TaskMatrixMap(J.data(), J.rows(), J.cols(), Eigen::OuterStride<>(J.outerStride()));
          },
          [](Task& t, const ConstMatrixRef& J) {
            checkSize(J.rows(), t.rows(), "jacobian's rows");
            checkSize(J.cols(), t.jacobian().cols(), "jacobian's columns");
            t.jacobian() = J;
          },
          py::return_value_policy::reference_internal)
      .def_property(
          "velocity", [](Task& t) { return Eigen::Map<VectorXd>(t.velocity().data(), t.rows()); },
          [](Task& t, const ConstVectorRef& v) {
            checkSize(v.size(), t.rows(), "velocity");
            t.velocity() = v;
          },
          py::return_value_policy::reference_internal)
      .def_property(
          "gains", [](Task& t) { return Eigen::Map<VectorXd>(t.gains().data(), t.rows()); },
          [](Task& t, const ConstVectorRef& g) {
            checkSize(g.size(), t.rows(), "gains");
            t.gains() = g;
          },
          py::return_value_policy::reference_internal)
      .def("set_feedback_velocity",
           [](Task& t, const ConstVectorRef& xdot_d, const ConstVectorRef& x_d, const ConstVectorRef& x) {
             checkSize(xdot_d.size(), t.rows(), "xdot_desired");
             checkSize(x_d.size(), t.rows(), "x_desired");
             checkSize(x.size(), t.rows(), "x_measured");
             t.setFeedbackVelocity(xdot_d, x_d, x);
           },
           py::arg("xdot_desired"), py::arg("x_desired"), py::arg("x_measured"))
      .def("set_feedback_velocity_from_error",
           [](Task& t, const ConstVectorRef& xdot_d, const ConstVectorRef& e) {
             checkSize(xdot_d.size(), t.rows(), "xdot_desired");
             checkSize(e.size(), t.rows(), "error");
             t.setFeedbackVelocityFromError(xdot_d, e);
           },
           py::arg("xdot_desired"), py::arg("error"));

  auto checkLevel = [](const TaskStack& s, int level) { checkIndex(level, s.maxLevels(), "level"); };
  py::class_<TaskStack>(m, "TaskStack", "Tasks in priority levels (level 0 highest), all slots preallocated.")
      .def(py::init<int, int, int, int>(), py::arg("nv"), py::arg("max_levels"), py::arg("max_tasks"),
           py::arg("max_task_rows"))
      .def("add_task", &TaskStack::addTask, py::arg("name"), py::arg("level"), py::arg("rows"), "returns the task id")
      .def("remove_task", &TaskStack::removeTask, py::arg("id"))
      .def("set_enabled", &TaskStack::setEnabled, py::arg("id"), py::arg("enabled"))
      .def("set_rows", &TaskStack::setRows, py::arg("id"), py::arg("rows"))
      .def("task", py::overload_cast<int>(&TaskStack::task), py::arg("id"), py::return_value_policy::reference_internal)
      .def("find_task", &TaskStack::findTask, py::arg("name"), "the id, or -1")
      .def_property_readonly("nv", &TaskStack::nv)
      .def_property_readonly("max_levels", &TaskStack::maxLevels)
      .def_property_readonly("max_tasks", &TaskStack::maxTasks)
      .def_property_readonly("max_task_rows", &TaskStack::maxTaskRows)
      .def_property_readonly("max_total_rows", &TaskStack::maxTotalRows)
      .def_property_readonly("total_rows", &TaskStack::totalRows)
      .def("level_rows", [checkLevel](const TaskStack& s, int level) {
             checkLevel(s, level);
             return s.levelRows(level);
           }, py::arg("level"))
      .def("gather_level", [checkLevel](const TaskStack& s, int level) {
             checkLevel(s, level);
             MatrixXd J(s.levelRows(level), s.nv());
             VectorXd x(s.levelRows(level));
             s.gatherLevel(level, J, x);
             return py::make_tuple(J, x);
           }, py::arg("level"), "(J, xdot) of the enabled tasks of one level");

  using R = PriorityResolver;
  auto solver = [](SolveStatus (R::*f)(const TaskStack&, Eigen::Ref<VectorXd>)) {
    return [f](R& r, const TaskStack& s) {
      VectorXd qdot(s.nv());
      const SolveStatus status = (r.*f)(s, qdot);
      return py::make_tuple(qdot, status);
    };
  };
  py::class_<R>(m, "PriorityResolver",
                "Solves a TaskStack: augmented (12), recursive (14) or singularity-robust (16). Each solve returns "
                "(qdot, SolveStatus).")
      .def(py::init<const TaskStack&>(), py::arg("stack"))
      .def("set_damping", &R::setDamping, py::arg("level"), py::arg("lambda_"))
      .def("damping", &R::damping, py::arg("level"))
      .def("set_tolerance", &R::setTolerance, py::arg("tolerance"))
      .def("solve", [](R& r, const TaskStack& s, Prioritization method) {
             VectorXd qdot(s.nv());
             const SolveStatus status = r.solve(s, method, qdot);
             return py::make_tuple(qdot, status);
           }, py::arg("stack"), py::arg("method"))
      .def("solve_augmented", solver(&R::solveAugmented), py::arg("stack"))
      .def("solve_recursive", solver(&R::solveRecursive), py::arg("stack"))
      .def("solve_singularity_robust", solver(&R::solveSingularityRobust), py::arg("stack"));
}

void bindBalance(py::module_& m) {
  py::enum_<PostureTracking>(m, "PostureTracking", "How the posture level enters (17)/(19)/(23) (balance_controller.hpp)")
      .value("literal", PostureTracking::Literal)
      .value("compensated", PostureTracking::Compensated);
  py::enum_<SwingInverse>(m, "SwingInverse", "Method 2's reading of J_swing# (balance_controller.hpp)")
      .value("floating_base", SwingInverse::FloatingBase)
      .value("joint_columns", SwingInverse::JointColumns);
  py::class_<BalanceConfig>(m, "BalanceConfig")
      .def(py::init([](BalanceMethod method, double lambda, double epsilon, double lambda_max, double rank_tolerance,
                       bool sigma_min_diagnostics, PostureTracking posture_tracking, double posture_damping,
                       SwingInverse method2_swing) {
             BalanceConfig c;
             c.method = method;
             c.lambda = lambda;
             c.epsilon = epsilon;
             c.lambda_max = lambda_max;
             c.rank_tolerance = rank_tolerance;
             c.sigma_min_diagnostics = sigma_min_diagnostics;
             c.posture_tracking = posture_tracking;
             c.posture_damping = posture_damping;
             c.method2_swing = method2_swing;
             return c;
           }),
           py::arg("method") = BalanceMethod::Method3, py::arg("lambda_") = BalanceConfig{}.lambda,
           py::arg("epsilon") = BalanceConfig{}.epsilon, py::arg("lambda_max") = BalanceConfig{}.lambda_max,
           py::arg("rank_tolerance") = BalanceConfig{}.rank_tolerance,
           py::arg("sigma_min_diagnostics") = BalanceConfig{}.sigma_min_diagnostics,
           py::arg("posture_tracking") = BalanceConfig{}.posture_tracking,
           py::arg("posture_damping") = BalanceConfig{}.posture_damping,
           py::arg("method2_swing") = BalanceConfig{}.method2_swing)
      .def_readwrite("method", &BalanceConfig::method)
      .def_readwrite("lambda_", &BalanceConfig::lambda)
      .def_readwrite("epsilon", &BalanceConfig::epsilon)
      .def_readwrite("lambda_max", &BalanceConfig::lambda_max)
      .def_readwrite("rank_tolerance", &BalanceConfig::rank_tolerance)
      .def_readwrite("sigma_min_diagnostics", &BalanceConfig::sigma_min_diagnostics)
      .def_readwrite("posture_tracking", &BalanceConfig::posture_tracking)
      .def_readwrite("posture_damping", &BalanceConfig::posture_damping)
      .def_readwrite("method2_swing", &BalanceConfig::method2_swing);

  py::class_<BalanceCapacity>(m, "BalanceCapacity")
      .def(py::init([](int nv, int stance, int swing, int cogxy, int posture) {
             return BalanceCapacity{nv, stance, swing, cogxy, posture};
           }),
           py::arg("nv") = 18, py::arg("max_stance_rows") = 12, py::arg("max_swing_rows") = 3,
           py::arg("max_cogxy_rows") = 2, py::arg("max_posture_rows") = 4)
      .def_readwrite("nv", &BalanceCapacity::nv)
      .def_readwrite("max_stance_rows", &BalanceCapacity::max_stance_rows)
      .def_readwrite("max_swing_rows", &BalanceCapacity::max_swing_rows)
      .def_readwrite("max_cogxy_rows", &BalanceCapacity::max_cogxy_rows)
      .def_readwrite("max_posture_rows", &BalanceCapacity::max_posture_rows);

  py::class_<BalanceResult>(m, "BalanceResult", "A controller tick's solution; qdot and joint_qdot are read-only views.")
      .def(py::init<int>(), py::arg("nv"))
      .def_readonly("qdot", &BalanceResult::qdot, "nv: [qdot_r; pdot_b; omega_b]")
      .def_readonly("joint_qdot", &BalanceResult::joint_qdot, "n: qdot_r, the command sent on")
      .def_readonly("status", &BalanceResult::status)
      .def_readonly("method", &BalanceResult::method)
      .def_readonly("lambda_", &BalanceResult::lambda)
      .def_readonly("sigma_min_A", &BalanceResult::sigma_min_A)
      .def_readonly("sigma_min_B", &BalanceResult::sigma_min_B)
      .def_readonly("constraint_residual", &BalanceResult::constraint_residual)
      .def_readonly("swing_error", &BalanceResult::swing_error)
      .def_readonly("cogxy_error", &BalanceResult::cogxy_error)
      .def_readonly("posture_error", &BalanceResult::posture_error)
      .def("copy", [](const BalanceResult& r) { return r; });

  py::class_<BalanceController>(m, "BalanceController",
                                "Methods 1 (17), 2 (19), 3 (23) and adaptive 3 on plain task matrices.")
      .def(py::init<const BalanceCapacity&, const BalanceConfig&>(), py::arg("capacity") = BalanceCapacity{},
           py::arg("config") = BalanceConfig{})
      .def_property("config", &BalanceController::config, &BalanceController::setConfig)
      .def("set_config", &BalanceController::setConfig, py::arg("config"))
      .def("set_method", &BalanceController::setMethod, py::arg("method"))
      .def_static("adaptive_damping", &BalanceController::adaptiveDamping, py::arg("sigma_min"), py::arg("epsilon"),
                  py::arg("lambda_max"))
      .def("solve",
           [](BalanceController& c, const ConstMatrixRef& stance, const ConstMatrixRef& cogxy, const ConstMatrixRef& posture,
              const ConstVectorRef& cogxy_velocity, const ConstVectorRef& posture_velocity, const py::object& swing,
              const py::object& swing_velocity) {
             const OptionalRef<ConstMatrixRef> J_swing(swing, "swing");
             const OptionalRef<ConstVectorRef> x_swing(swing_velocity, "swing_velocity");
             if (J_swing.ref.has_value() != x_swing.ref.has_value())
               throw InvalidArgument("BalanceController.solve: give swing and swing_velocity together (or neither)");
             // No swing block in four-leg stance: 0 rows, as BalanceTasks' defaults.
             const ConstMatrixRef swing_rows =
                 J_swing.ref ? ConstMatrixRef(*J_swing.ref) : ConstMatrixRef(Eigen::Map<const MatrixXd>(nullptr, 0, 0));
             const ConstVectorRef swing_target =
                 x_swing.ref ? ConstVectorRef(*x_swing.ref) : ConstVectorRef(Eigen::Map<const VectorXd>(nullptr, 0));
             const BalanceTasks tasks{stance, cogxy, posture, cogxy_velocity, posture_velocity, swing_rows, swing_target};
             if (stance.cols() < 6) throw InvalidArgument("BalanceController.solve: Jacobians need nv >= 6 columns, got " + std::to_string(stance.cols()));
             BalanceResult out(static_cast<int>(stance.cols()));
             c.solve(tasks, out);
             return out;
           },
           py::arg("stance"), py::arg("cogxy"), py::arg("posture"), py::arg("cogxy_velocity"),
           py::arg("posture_velocity"), py::arg("swing") = py::none(), py::arg("swing_velocity") = py::none(),
           "one tick; returns a new BalanceResult");
}

}  // namespace

void bindIk(py::module_& m) {
  bindEnums(m);
  bindPseudoInverse(m);
  bindTasks(m);
  bindBalance(m);
}

}  // namespace legik::python
