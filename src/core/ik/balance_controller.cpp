#include "legik/ik/balance_controller.hpp"

#include <limits>

#include <algorithm>
#include <cmath>
#include <string>

#include "legik/error.hpp"

namespace legik {

const char* toString(BalanceMethod method) {
  switch (method) {
    case BalanceMethod::Method1: return "method1";
    case BalanceMethod::Method2: return "method2";
    case BalanceMethod::Method3: return "method3";
    case BalanceMethod::AdaptiveMethod3: return "adaptive_method3";
  }
  return "unknown";
}

const char* toString(PostureTracking tracking) {
  return tracking == PostureTracking::Literal ? "literal" : "compensated";
}

const char* toString(SwingInverse reading) {
  return reading == SwingInverse::FloatingBase ? "floating_base" : "joint_columns";
}

namespace {

// A joint counts as outside its bound beyond this, relative to 1 + |q̇_j| (round-off of a solve).
constexpr double kBoundTolerance = 1e-12;

void requireNonNegative(const char* name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    throw InvalidArgument(std::string("BalanceConfig: ") + name + " = " + std::to_string(value) +
                          " must be finite and >= 0");
  }
}

void requireShape(const char* name, Eigen::Index rows, Eigen::Index cols, int max_rows, int nv) {
  if (rows > max_rows || (rows > 0 && cols != nv)) {
    throw InvalidArgument(std::string("BalanceController::solve: ") + name + " is " +
                          std::to_string(rows) + " x " + std::to_string(cols) + ", expected at most " +
                          std::to_string(max_rows) + " rows of nv = " + std::to_string(nv) +
                          " columns");
  }
}

void requireSize(const char* name, Eigen::Index size, Eigen::Index rows) {
  if (size != rows) {
    throw InvalidArgument(std::string("BalanceController::solve: ") + name + " has size " +
                          std::to_string(size) + ", its Jacobian has " + std::to_string(rows) +
                          " rows");
  }
}

}  // namespace

BalanceController::BalanceController(const BalanceCapacity& capacity, const BalanceConfig& config)
    : capacity_(capacity) {
  if (capacity.nv < 6 || capacity.max_stance_rows < 0 || capacity.max_swing_rows < 0 ||
      capacity.max_cogxy_rows < 0 || capacity.max_posture_rows < 0) {
    throw InvalidArgument("BalanceController: invalid capacity (nv " + std::to_string(capacity.nv) +
                          " must be >= 6, row counts >= 0)");
  }
  const int nv = capacity.nv;
  const int rows_B = capacity.max_stance_rows + capacity.max_cogxy_rows;
  const int rows_A = rows_B + capacity.max_swing_rows;
  xA_.setZero(rows_A);
  xP_.setZero(capacity.max_posture_rows);
  A_.reserve(rows_A, nv);
  B_.reserve(rows_B, nv);
  swing_.reserve(capacity.max_swing_rows, nv);
  P_.reserve(capacity.max_posture_rows, nv);
  term_.setZero(nv);
  term2_.setZero(nv);
  const int rows_P = capacity.max_posture_rows;
  posture_gain_.reserve(rows_P, rows_P);
  posture_basis_.setZero(nv, rows_P);
  identity_P_ = Eigen::MatrixXd::Identity(rows_P, rows_P);
  posture_input_.setZero(rows_P);
  rows_work_.setZero(std::max(rows_A, capacity.max_posture_rows));
  held_.setZero(nv - 6);
  setConfig(config);
}

void BalanceController::setConfig(const BalanceConfig& config) {
  requireNonNegative("lambda", config.lambda);
  requireNonNegative("lambda_max", config.lambda_max);
  requireNonNegative("rank_tolerance", config.rank_tolerance);
  requireNonNegative("epsilon", config.epsilon);
  requireNonNegative("posture_damping", config.posture_damping);
  if (config.epsilon == 0.0) throw InvalidArgument("BalanceConfig: epsilon must be > 0");
  config_ = config;
  for (PseudoInverse* p : {&A_, &B_, &swing_, &P_}) p->setTolerance(config.rank_tolerance);
}

double BalanceController::adaptiveDamping(double sigma_min, double epsilon, double lambda_max) {
  if (sigma_min >= epsilon) return 0.0;
  const double ratio = sigma_min / epsilon;
  return lambda_max * std::sqrt(1.0 - ratio * ratio);
}

void BalanceController::load(const BalanceTasks& t) {
  const int nv = capacity_.nv;
  requireShape("J_stance", t.stance.rows(), t.stance.cols(), capacity_.max_stance_rows, nv);
  requireShape("J_swing", t.swing.rows(), t.swing.cols(), capacity_.max_swing_rows, nv);
  requireShape("J_cogxy", t.cogxy.rows(), t.cogxy.cols(), capacity_.max_cogxy_rows, nv);
  requireShape("J_P", t.posture.rows(), t.posture.cols(), capacity_.max_posture_rows, nv);
  requireSize("swing_velocity", t.swing_velocity.size(), t.swing.rows());
  requireSize("cogxy_velocity", t.cogxy_velocity.size(), t.cogxy.rows());
  requireSize("posture_velocity", t.posture_velocity.size(), t.posture.rows());
  if (t.stance_velocity.size() != 0) requireSize("stance_velocity", t.stance_velocity.size(), t.stance.rows());
  if (t.joint_lower.size() != t.joint_upper.size() || (t.joint_lower.size() != 0 && t.joint_lower.size() != nv - 6))
    throw InvalidArgument("BalanceController::solve: joint bounds have sizes " + std::to_string(t.joint_lower.size()) +
                          " and " + std::to_string(t.joint_upper.size()) + ", expected 0 or n = " + std::to_string(nv - 6));
  stance_rows_ = static_cast<int>(t.stance.rows());
  cogxy_rows_ = static_cast<int>(t.cogxy.rows());
  swing_rows_ = static_cast<int>(t.swing.rows());
  posture_rows_ = static_cast<int>(t.posture.rows());
  const int rows_B = stance_rows_ + cogxy_rows_, rows_A = rows_B + swing_rows_;

  // J_A is written straight into A's workspace; J_B = its top rows, with J_B J_Bᵀ and the
  // undamped Cholesky factor the leading blocks of J_A's: nothing is formed twice.
  auto JA = A_.beginMatrix(rows_A, nv);
  JA.topRows(stance_rows_) = t.stance;
  JA.middleRows(stance_rows_, cogxy_rows_) = t.cogxy;
  JA.middleRows(rows_B, swing_rows_) = t.swing;
  A_.endMatrix();
  if (t.stance_velocity.size() == 0) {
    xA_.head(stance_rows_).setZero();  // stance feet do not move
  } else {
    xA_.head(stance_rows_) = t.stance_velocity;
  }
  xA_.segment(stance_rows_, cogxy_rows_) = t.cogxy_velocity;
  xA_.segment(rows_B, swing_rows_) = t.swing_velocity;
  xP_.head(posture_rows_) = t.posture_velocity;

  P_.setMatrix(t.posture);
  analyzeStack();
}

void BalanceController::analyzeStack() {
  // σ_min of J_A and J_B: diagnostics, singularity test of the undamped inversions, adaptive λ.
  // From the undamped Cholesky factors (which factorize(0) then reuses) by inverse iteration.
  const bool diagnostics = config_.sigma_min_diagnostics;
  if (diagnostics || config_.method == BalanceMethod::AdaptiveMethod3) A_.analyze(Analysis::SigmaMin);
  B_.setLeadingRows(A_, stance_rows_ + cogxy_rows_);
  if (!diagnostics) return;
  if (swing_rows_ == 0) {
    B_.setDiagnostics(A_.diagnostics());  // J_B = J_A: do not analyze it twice
  } else {
    B_.analyze(Analysis::SigmaMin);
  }
}

void BalanceController::addPosture(bool through_B, Eigen::Ref<Eigen::VectorXd> qdot) {
  const int rows = posture_rows_;
  if (rows == 0) return;
  if (config_.posture_tracking == PostureTracking::Literal) {
    P_.solve(xP(), term_);                            // J_P# ẋ_P
    A_.projectNullSpace(term_, term_);                // N_A J_P# ẋ_P
    if (through_B) B_.projectNullSpace(term_, term_); // N_B N_A^λ J_P# ẋ_P
    qdot += term_;
    return;
  }
  // Compensated: the columns of N J_P#, then y from (J_P N J_P#) y = ẋ_P − J_P q̇_upper.
  auto basis = posture_basis_.leftCols(rows);
  P_.solveMatrix(identity_P_.topLeftCorner(rows, rows), basis);  // J_P#
  A_.projectNullSpaceLeft(basis, basis);                          // N_A^λ J_P#
  if (through_B) B_.projectNullSpaceLeft(basis, basis);           // N_B N_A^λ J_P#
  auto gain = posture_gain_.beginMatrix(rows, rows);
  gain.noalias() = P_.matrix() * basis;
  posture_gain_.endMatrix();
  posture_gain_.factorize(config_.posture_damping);
  auto residual = rows_work_.head(rows);
  residual = xP();
  residual.noalias() -= P_.matrix() * qdot;
  posture_gain_.solve(residual, posture_input_.head(rows));
  qdot.noalias() += basis * posture_input_.head(rows);
}

// Method 1, equation (17):  q̇ = J_A# ẋ_A + N_A J_P# ẋ_P.
SolveStatus BalanceController::method1(Eigen::Ref<Eigen::VectorXd> qdot) {
  const SolveStatus status = worst(A_.factorize(0.0), P_.factorize(0.0));
  A_.solve(xA(), qdot);                 // J_A# ẋ_A
  addPosture(false, qdot);              // + N_A J_P# ẋ_P
  return status;
}

// Method 2, equation (19):  q̇ = J_B# ẋ_B + N_B J_swing# ẋ_swing + N_B N_A^λ J_P# ẋ_P.
SolveStatus BalanceController::method2(double lambda, Eigen::Ref<Eigen::VectorXd> qdot) {
  SolveStatus status = worst(B_.factorize(0.0), worst(A_.factorize(lambda), P_.factorize(0.0)));
  B_.solve(xB(), qdot);                 // J_B# ẋ_B
  if (swing_rows_ > 0) {
    auto Js = swing_.beginMatrix(swing_rows_, capacity_.nv);
    Js = A_.matrix().middleRows(B_.rows(), swing_rows_);
    if (config_.method2_swing == SwingInverse::JointColumns) Js.rightCols<6>().setZero();
    swing_.endMatrix();
    swing_.analyze(Analysis::SigmaMin);
    status = worst(status, swing_.factorize(0.0));
    swing_.solve(xSwing(), term2_);     // J_swing# ẋ_swing
    B_.projectNullSpace(term2_, term2_);  // N_B J_swing# ẋ_swing
    qdot += term2_;
  }
  addPosture(true, qdot);               // + N_B N_A^λ J_P# ẋ_P
  return status;
}

// Method 3, equation (23):  q̇ = J_B# ẋ_B + N_B J_A^{#λ} ẋ_A + N_B N_A^λ J_P# ẋ_P.
SolveStatus BalanceController::method3(double lambda, Eigen::Ref<Eigen::VectorXd> qdot) {
  const SolveStatus status =
      worst(B_.factorize(0.0), worst(A_.factorize(lambda), P_.factorize(0.0)));
  B_.solve(xB(), qdot);                 // J_B# ẋ_B
  A_.solve(xA(), term2_);               // J_A^{#λ} ẋ_A
  B_.projectNullSpace(term2_, term2_);  // N_B J_A^{#λ} ẋ_A
  qdot += term2_;
  addPosture(true, qdot);               // + N_B N_A^λ J_P# ẋ_P
  return status;
}

void BalanceController::solve(const BalanceTasks& tasks, BalanceResult& result) {
  if (result.qdot.size() != capacity_.nv || result.joint_qdot.size() != capacity_.nv - 6) {
    throw InvalidArgument("BalanceController::solve: result sized for nv = " +
                          std::to_string(result.qdot.size()) + ", controller has nv = " +
                          std::to_string(capacity_.nv));
  }
  load(tasks);
  double lambda = 0.0;
  result.status = runMethod(lambda, result.qdot);
  result.joint_at_bound.setZero();
  result.saturated_joints = 0;
  const int n = capacity_.nv - 6;
  if (tasks.joint_lower.size() > 0) {
    // SNS: hold the joint furthest outside its bound, solve again, until the free ones are inside.
    held_.setZero();
    for (;;) {
      int worst = -1;
      double worst_excess = 0.0;
      for (int j = 0; j < n; ++j) {
        if (result.joint_at_bound[j] != 0) continue;
        const double q = result.qdot[j], lo = tasks.joint_lower[j], hi = tasks.joint_upper[j];
        const double excess = std::max(q - hi, lo - q);
        if (excess > kBoundTolerance * (1.0 + std::abs(q)) && excess > worst_excess) {
          worst = j;
          worst_excess = excess;
        }
      }
      if (worst < 0) break;
      const double q = result.qdot[worst], hi = tasks.joint_upper[worst];
      const bool upper = q > hi;
      result.joint_at_bound[worst] = upper ? 1 : -1;
      ++result.saturated_joints;
      // The bound crossed (lower ≤ upper expected; if not, the upper one wins: defined, finite).
      const double value = upper ? hi : std::min(tasks.joint_lower[worst], hi);
      held_[worst] = value;
      holdJoint(worst, value);
      analyzeStack();
      result.status = runMethod(lambda, result.qdot);
    }
  }
  result.method = config_.method;
  result.lambda = lambda;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const bool have_A = config_.sigma_min_diagnostics || config_.method == BalanceMethod::AdaptiveMethod3;
  result.sigma_min_A = have_A ? A_.diagnostics().sigma_min : nan;  // from the SVD if it ran
  result.sigma_min_B = config_.sigma_min_diagnostics ? B_.diagnostics().sigma_min : nan;
  // The errors of the stack as solved (the held joints' shares are in its targets), then the
  // held joints' values: q̇ = q̇_free + Σ e_j q̇_j (q̇_free is 0 there up to round-off).
  evaluate(result);
  if (result.saturated_joints > 0)
    for (int j = 0; j < n; ++j)
      if (result.joint_at_bound[j] != 0) result.qdot[j] = held_[j];
  result.joint_qdot = result.qdot.head(n);
}

SolveStatus BalanceController::runMethod(double& lambda, Eigen::Ref<Eigen::VectorXd> qdot) {
  lambda = 0.0;
  switch (config_.method) {
    case BalanceMethod::Method1:
      return method1(qdot);
    case BalanceMethod::Method2:
      lambda = config_.lambda;
      return method2(lambda, qdot);
    case BalanceMethod::Method3:
      lambda = config_.lambda;
      return method3(lambda, qdot);
    case BalanceMethod::AdaptiveMethod3:
      lambda = adaptiveDamping(A_.diagnostics().sigma_min, config_.epsilon, config_.lambda_max);
      return method3(lambda, qdot);
  }
  return SolveStatus::Singular;  // unreachable
}

void BalanceController::holdJoint(int j, double value) {
  // J x = b with x_j = value fixed reads J' x' = b − J_j value (J' = J with column j zeroed):
  // every J'# and N' then leave x_j at 0, so no level moves it; x_j is added back at the end.
  xA().noalias() -= value * A_.matrix().col(j);
  xP().noalias() -= value * P_.matrix().col(j);
  A_.zeroColumn(j);
  P_.zeroColumn(j);
}

void BalanceController::evaluate(BalanceResult& result) {
  const int rows_B = B_.rows(), rows_A = A_.rows();
  auto JAq = rows_work_.head(rows_A);
  JAq.noalias() = A_.matrix() * result.qdot;
  result.constraint_residual = (JAq.head(stance_rows_) - xA_.head(stance_rows_)).norm();
  result.cogxy_error = (JAq.segment(stance_rows_, cogxy_rows_) -
                        xA_.segment(stance_rows_, cogxy_rows_)).norm();
  result.swing_error = (JAq.segment(rows_B, swing_rows_) - xA_.segment(rows_B, swing_rows_)).norm();
  auto JPq = rows_work_.head(posture_rows_);
  JPq.noalias() = P_.matrix() * result.qdot;
  result.posture_error = (JPq - xP_.head(posture_rows_)).norm();
}

}  // namespace legik
