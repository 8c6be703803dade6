#include "legik/ik/pseudo_inverse.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "legik/error.hpp"

namespace legik {

namespace {

// y ← (L Lᵀ)⁻¹ y for a lower-triangular L (only its lower triangle is read): forward and back
// substitution, both down contiguous columns of L. For the small systems here this is several
// times faster than the general (blocked) triangular solvers.
template <class Lower, class Vector>
inline void choleskySolveInPlace(const Lower& L, Vector& y) {
  const Eigen::Index n = y.size();
  for (Eigen::Index j = 0; j < n; ++j) {  // L w = y
    const double yj = (y(j) /= L(j, j));
    y.tail(n - j - 1) -= yj * L.col(j).tail(n - j - 1);
  }
  for (Eigen::Index j = n - 1; j >= 0; --j)  // Lᵀ x = w: row j of Lᵀ is column j of L
    y(j) = (y(j) - L.col(j).tail(n - j - 1).dot(y.tail(n - j - 1))) / L(j, j);
}

}  // namespace


void PseudoInverse::reserve(int max_rows, int max_cols) {
  if (max_rows < 0 || max_cols < 0) {
    throw InvalidArgument("PseudoInverse::reserve: negative capacity " + std::to_string(max_rows) +
                          " x " + std::to_string(max_cols));
  }
  max_rows_ = max_rows;
  max_cols_ = max_cols;
  max_rhs_ = std::max(max_rows, max_cols);
  const int min_dim = std::min(max_rows, max_cols);
  J_.setZero(max_rows, max_cols);
  G_.setZero(max_rows, max_rows);
  L_.setZero(max_rows, max_rows);
  Ls_.setZero(max_rows, max_rows);
  Lt_.setZero(max_rows, max_rows);
  vmin_.setZero(max_rows);
  vmin_rows_ = -1;
  iter_work_.setZero(max_rows);
  factor_valid_ = false;
  eig_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(max_rows);
  Jpad_.setZero(max_rows, max_cols);
  svd_ = Eigen::JacobiSVD<Eigen::MatrixXd>(max_rows, max_cols,
                                           Eigen::ComputeThinU | Eigen::ComputeThinV);
  svd_weight_.setZero(min_dim);
  row_work_.setZero(max_rows);
  row_work2_.setZero(max_rows);
  col_work_.setZero(max_cols);
  rank_work_.setZero(min_dim);
  Bwork_.setZero(max_rows, max_rhs_);
  Xwork_.setZero(max_cols, max_rhs_);
  Rwork_.setZero(min_dim, max_rhs_);
  rows_ = cols_ = 0;
  path_ = Path::None;
  analyzed_ = false;
}

void PseudoInverse::checkSize(int rows, int cols) const {
  if (rows > max_rows_ || cols > max_cols_) {
    throw InvalidArgument("PseudoInverse: matrix " + std::to_string(rows) + " x " +
                          std::to_string(cols) + " exceeds the reserved capacity " +
                          std::to_string(max_rows_) + " x " + std::to_string(max_cols_));
  }
}

void PseudoInverse::formGram() {
  // Zero padding outside the top-left block keeps the padded eigenproblem equal to
  // diag(J Jᵀ, 0), whatever size the previous matrix had.
  // Only the lower triangle is formed: the eigen solver and the Cholesky factorization read
  // nothing else.
  G_.setZero();
  G_.topLeftCorner(rows_, rows_).selfadjointView<Eigen::Lower>().rankUpdate(
      J_.topLeftCorner(rows_, cols_));
  analyzed_ = false;
  factor_valid_ = false;
  path_ = Path::None;
}

void PseudoInverse::zeroColumn(int col) {
  if (col < 0 || col >= cols_)
    throw InvalidArgument("PseudoInverse::zeroColumn: column " + std::to_string(col) + " of a matrix with " +
                          std::to_string(cols_));
  J_.col(col).head(rows_).setZero();
  formGram();
}

void PseudoInverse::setLeadingRows(const PseudoInverse& other, int rows) {
  if (rows < 0 || rows > other.rows_) {
    throw InvalidArgument("PseudoInverse::setLeadingRows: " + std::to_string(rows) +
                          " rows of a matrix with " + std::to_string(other.rows_));
  }
  checkSize(rows, other.cols_);
  rows_ = rows;
  cols_ = other.cols_;
  J_.topLeftCorner(rows_, cols_) = other.J_.topLeftCorner(rows_, cols_);
  G_.setZero();  // zero padding, as in formGram
  G_.topLeftCorner(rows_, rows_).triangularView<Eigen::Lower>() =
      other.G_.topLeftCorner(rows_, rows_);
  analyzed_ = false;
  path_ = Path::None;
  // G = L Lᵀ gives G₁₁ = L₁₁ L₁₁ᵀ: the leading block of the factor is the leading block's factor.
  factor_valid_ = other.factor_valid_ && other.factor_ok_ && other.factor_lambda_ == 0.0;
  if (factor_valid_) {
    L_.topLeftCorner(rows_, rows_).triangularView<Eigen::Lower>() =
        other.L_.topLeftCorner(rows_, rows_);
    factor_ok_ = true;
    factor_lambda_ = 0.0;
  }
}

const MatrixDiagnostics& PseudoInverse::analyze(Analysis what) {
  if (what == Analysis::SigmaMin && rows_ > 0 && rows_ <= cols_ && analyzeSigmaMin())
    return diagnostics_;
  analyzeFull();
  return diagnostics_;
}

bool PseudoInverse::analyzeSigmaMin() {
  // The undamped factor, kept for factorize(0); lambda_ and path_ belong to factorize().
  const double saved_lambda = lambda_;
  const Path saved_path = path_;
  lambda_ = 0.0;
  const bool factored = factorizeCholesky();
  lambda_ = saved_lambda;
  path_ = saved_path;
  double lambda_min = 0.0;
  if (!factored || !smallestEigenvalue(lambda_min)) return false;
  const double sigma_min = std::sqrt(lambda_min);
  if (!(sigma_min >= tolerance_)) return false;  // rank-deficient: the eigenvalues count the rank
  const double nan = std::numeric_limits<double>::quiet_NaN();
  diagnostics_ = MatrixDiagnostics{};
  diagnostics_.rank = rows_;
  diagnostics_.sigma_min = sigma_min;
  diagnostics_.sigma_max = nan;
  diagnostics_.condition = nan;
  diagnostics_.manipulability = L_.topLeftCorner(rows_, rows_).diagonal().prod();  // √det(L Lᵀ)
  analyzed_ = true;
  return true;
}

bool PseudoInverse::smallestEigenvalue(double& lambda_min) {
  // Inverse iteration y = (G − sI)⁻¹ x with 0 ≤ s < λ_min: the shifted matrix's dominant
  // eigenvalue is 1/(λ_min − s), so it converges to the smallest eigenpair at the rate
  // (λ_min − s)/(λ_2 − s). The Rayleigh quotient ρ of G at y bounds λ_min from above; a shift
  // s is accepted only if G − sI has a Cholesky factor, which proves s < λ_min. So every
  // accepted shift brackets λ_min ∈ (s, ρ], and the iteration stops when the bracket is below
  // the tolerance. The next shift is ρ − margin, margin the residual r = ‖G z − ρ z‖
  // (z = y/‖y‖; Weinstein) or, once small, r²/(10⁻³ ρ) (Kato–Temple for a relative gap
  // λ_2/λ_min − 1 ≥ 10⁻³ — an assumption the Cholesky test then checks): the convergence is
  // quadratic, and one or two iterations after a warm start certify the answer.
  constexpr int kMaxIterations = 12;
  const int n = rows_;
  const auto G = G_.topLeftCorner(n, n);
  // Relative accuracy, plus what the Cholesky test can resolve (backward error ~ n ε ‖G‖).
  const double floor = 16.0 * n * std::numeric_limits<double>::epsilon() * G.diagonal().sum();
  auto x = vmin_.head(n);
  auto y = iter_work_.head(n);
  if (vmin_rows_ != n || !(x.squaredNorm() > 0.0) || !x.allFinite()) {
    // Cold start: a fixed vector with distinct entries (unlikely orthogonal to the eigenvector).
    for (int i = 0; i < n; ++i) x(i) = 1.0 + 0.5 * std::sin(1.7 * i + 0.3);
    vmin_rows_ = n;
  }
  x.normalize();
  double shift = 0.0;
  bool shifted = false;  // Ls_ holds the factor of G − shift·I (else L_ that of G)
  for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
    y = x;
    choleskySolveInPlace((shifted ? Ls_ : L_).topLeftCorner(n, n), y);
    const double xy = x.dot(y), yy = y.squaredNorm();
    if (!(xy > 0.0) || !std::isfinite(yy)) return false;
    const double mu = xy / yy;  // Rayleigh quotient of G − sI at y
    const double rho = shift + mu;
    // ‖(G − sI) z − μ z‖² = μ² (‖y‖²/(xᵀy)² − 1) for unit x: the same residual as G's at ρ.
    const double residual = mu * std::sqrt(std::max(yy / (xy * xy) - 1.0, 0.0));
    x = y / std::sqrt(yy);
    const double tolerance = 1e-11 * rho + floor;
    if (rho - shift <= tolerance) {// λ_min ∈ (shift, ρ]; shift = 0: G is positive definite
      lambda_min = rho;
      return true;
    }
    const double margin = std::min(residual, residual * residual / (1e-3 * rho)) + 0.5 * tolerance;
    const double next = rho - margin;
    if (next <= shift) continue;
    auto Lt = Lt_.topLeftCorner(n, n);
    Lt.triangularView<Eigen::Lower>() = G;
    Lt.diagonal().array() -= next;
    Eigen::Ref<Eigen::MatrixXd> Lref(Lt);
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(Lref);
    if (llt.info() != Eigen::Success) continue;  // next ≥ λ_min: keep the shift we have
    Ls_.swap(Lt_);  // no allocation: the two buffers trade places
    shift = next;
    shifted = true;
    if (rho - shift <= tolerance) {
      lambda_min = rho;
      return true;
    }
  }
  return false;
}

void PseudoInverse::analyzeFull() {
  analyzed_ = true;
  diagnostics_ = MatrixDiagnostics{};
  if (rows_ == 0) return;
  eig_.compute(G_, Eigen::EigenvaluesOnly);
  // Ascending; the padding contributes max_rows - rows zeros, below every true eigenvalue.
  const auto& ev = eig_.eigenvalues();
  const int offset = max_rows_ - rows_;
  double product = 1.0;
  for (int i = 0; i < rows_; ++i) {
    const double sigma = std::sqrt(std::max(ev(offset + i), 0.0));
    product *= sigma;
    if (sigma >= tolerance_) ++diagnostics_.rank;
  }
  diagnostics_.sigma_max = std::sqrt(std::max(ev(max_rows_ - 1), 0.0));
  diagnostics_.sigma_min = rows_ > cols_ ? 0.0 : std::sqrt(std::max(ev(offset), 0.0));
  diagnostics_.manipulability = rows_ > cols_ ? 0.0 : product;
  diagnostics_.rank = std::min(diagnostics_.rank, cols_);
  diagnostics_.condition = diagnostics_.sigma_min > 0.0
                               ? diagnostics_.sigma_max / diagnostics_.sigma_min
                               : std::numeric_limits<double>::infinity();
}

SolveStatus PseudoInverse::factorize(double lambda, PinvMethod method) {
  if (!(lambda >= 0.0) || !std::isfinite(lambda)) {
    throw InvalidArgument("PseudoInverse::factorize: damping lambda = " + std::to_string(lambda) +
                          " must be finite and >= 0");
  }
  lambda_ = lambda;
  status_ = SolveStatus::Ok;
  if (rows_ == 0) {  // no rows: J# = 0 (cols × 0), N = I
    path_ = Path::Cholesky;
    return status_;
  }
  if (method == PinvMethod::Svd) {
    factorizeSvd();
    if (lambda == 0.0 && diagnostics_.rank < rows_) status_ = SolveStatus::Singular;
    return status_;
  }
  const bool factored = factorizeCholesky();
  if (lambda > 0.0) {
    // J Jᵀ + λ² I is positive definite for any λ > 0; only round-off can break it.
    if (!factored) factorizeSvd();
    return status_;
  }
  const double sigma_min =
      analyzed_ ? diagnostics_.sigma_min
                : (factored ? L_.topLeftCorner(rows_, rows_).diagonal().minCoeff() : 0.0);
  if (!factored || sigma_min < tolerance_) {
    // Not of full row rank: the Cholesky inverse would be wrong or huge. The truncated SVD gives
    // the finite Moore–Penrose pseudo-inverse at the cost of one more decomposition.
    factorizeSvd();
    status_ = SolveStatus::Singular;
  }
  return status_;
}

bool PseudoInverse::factorizeCholesky() {
  path_ = Path::Cholesky;
  if (factor_valid_ && factor_lambda_ == lambda_) return factor_ok_;  // e.g. from analyze()
  auto Lb = L_.topLeftCorner(rows_, rows_);
  Lb.triangularView<Eigen::Lower>() = G_.topLeftCorner(rows_, rows_);  // LLT reads the lower
  Lb.diagonal().array() += lambda_ * lambda_;
  Eigen::Ref<Eigen::MatrixXd> L(Lb);
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(L);  // in place: L holds the factor afterwards
  factor_valid_ = true;
  factor_lambda_ = lambda_;
  factor_ok_ = llt.info() == Eigen::Success;
  return factor_ok_;
}

void PseudoInverse::factorizeSvd() {
  Jpad_.setZero();
  Jpad_.topLeftCorner(rows_, cols_) = J_.topLeftCorner(rows_, cols_);
  svd_.compute(Jpad_);
  const auto& sv = svd_.singularValues();  // descending; padding adds zeros at the end
  const int real = std::min(rows_, cols_);
  svd_count_ = 0;
  svd_weight_.setZero();
  for (int i = 0; i < real; ++i) {
    const double s = sv(i);
    double w = 0.0;
    if (lambda_ > 0.0) {
      w = s > 0.0 ? s / (s * s + lambda_ * lambda_) : 0.0;
    } else {
      w = s >= tolerance_ ? 1.0 / s : 0.0;  // drop σ below the tolerance
    }
    if (w == 0.0) break;
    svd_weight_(i) = w;
    ++svd_count_;
  }
  // The SVD's singular values are more accurate than the eigenvalues of J Jᵀ: report them.
  diagnostics_ = MatrixDiagnostics{};
  double product = 1.0;
  for (int i = 0; i < real; ++i) {
    product *= sv(i);
    if (sv(i) >= tolerance_) ++diagnostics_.rank;
  }
  diagnostics_.sigma_max = real > 0 ? sv(0) : 0.0;
  diagnostics_.sigma_min = rows_ > cols_ ? 0.0 : sv(rows_ - 1);
  diagnostics_.manipulability = rows_ > cols_ ? 0.0 : product;
  diagnostics_.condition = diagnostics_.sigma_min > 0.0
                               ? diagnostics_.sigma_max / diagnostics_.sigma_min
                               : std::numeric_limits<double>::infinity();
  analyzed_ = true;
  path_ = Path::Svd;
}

void PseudoInverse::solve(const Eigen::Ref<const Eigen::VectorXd>& b,
                          Eigen::Ref<Eigen::VectorXd> x) {
  assert(path_ != Path::None && "PseudoInverse: call factorize() first");
  assert(b.size() == rows_ && x.size() == cols_);
  if (rows_ == 0) {
    x.setZero();
    return;
  }
  const auto J = J_.topLeftCorner(rows_, cols_);
  if (path_ == Path::Cholesky) {
    // x = Jᵀ (L Lᵀ)⁻¹ b: two triangular solves, then one product with Jᵀ.
    auto y = row_work_.head(rows_);
    y = b;
    choleskySolveInPlace(L_.topLeftCorner(rows_, rows_), y);
    x.noalias() = J.transpose() * y;
  } else {
    // x = V_k W U_kᵀ b.
    const int k = svd_count_;
    auto t = rank_work_.head(k);
    t.noalias() = svd_.matrixU().topLeftCorner(rows_, k).transpose() * b;
    t.array() *= svd_weight_.head(k).array();
    x.noalias() = svd_.matrixV().topLeftCorner(cols_, k) * t;
  }
}

void PseudoInverse::projectNullSpace(const Eigen::Ref<const Eigen::VectorXd>& y,
                                     Eigen::Ref<Eigen::VectorXd> x) {
  assert(y.size() == cols_ && x.size() == cols_);
  if (rows_ == 0) {
    x = y;
    return;
  }
  auto Jy = row_work2_.head(rows_);
  Jy.noalias() = J_.topLeftCorner(rows_, cols_) * y;
  auto correction = col_work_.head(cols_);
  solve(Jy, correction);
  x = y - correction;  // N y = y − J# (J y); coefficient-wise, so x may be y
}

void PseudoInverse::applyPinvToWork(int m) {
  auto B = Bwork_.topLeftCorner(rows_, m);
  auto X = Xwork_.topLeftCorner(cols_, m);
  if (rows_ == 0) {
    X.setZero();
    return;
  }
  const auto J = J_.topLeftCorner(rows_, cols_);
  if (path_ == Path::Cholesky) {
    const auto L = L_.topLeftCorner(rows_, rows_);
    L.triangularView<Eigen::Lower>().solveInPlace(B);
    L.transpose().triangularView<Eigen::Upper>().solveInPlace(B);
    X.noalias() = J.transpose() * B;
  } else {
    const int k = svd_count_;
    auto R = Rwork_.topLeftCorner(k, m);
    R.noalias() = svd_.matrixU().topLeftCorner(rows_, k).transpose() * B;
    R = svd_weight_.head(k).asDiagonal() * R;
    X.noalias() = svd_.matrixV().topLeftCorner(cols_, k) * R;
  }
}

void PseudoInverse::solveMatrix(const Eigen::Ref<const Eigen::MatrixXd>& B,
                                Eigen::Ref<Eigen::MatrixXd> X) {
  assert(path_ != Path::None && "PseudoInverse: call factorize() first");
  const int m = static_cast<int>(B.cols());
  assert(B.rows() == rows_ && X.rows() == cols_ && X.cols() == m && m <= max_rhs_);
  Bwork_.topLeftCorner(rows_, m) = B;
  applyPinvToWork(m);
  X = Xwork_.topLeftCorner(cols_, m);
}

void PseudoInverse::projectNullSpaceLeft(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                         Eigen::Ref<Eigen::MatrixXd> X) {
  assert(path_ != Path::None && "PseudoInverse: call factorize() first");
  const int m = static_cast<int>(M.cols());
  assert(M.rows() == cols_ && X.rows() == cols_ && X.cols() == m && m <= max_rhs_);
  Bwork_.topLeftCorner(rows_, m).noalias() = J_.topLeftCorner(rows_, cols_) * M;
  applyPinvToWork(m);
  X = M - Xwork_.topLeftCorner(cols_, m);  // N M = M − J# (J M)
}

void PseudoInverse::projectNullSpaceRight(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                          Eigen::Ref<Eigen::MatrixXd> X) {
  assert(path_ != Path::None && "PseudoInverse: call factorize() first");
  const int m = static_cast<int>(M.rows());
  assert(M.cols() == cols_ && X.cols() == cols_ && X.rows() == m && m <= max_rhs_);
  Bwork_.topLeftCorner(rows_, m).noalias() = J_.topLeftCorner(rows_, cols_) * M.transpose();
  applyPinvToWork(m);
  X = M - Xwork_.topLeftCorner(cols_, m).transpose();  // M N = M − (J# J Mᵀ)ᵀ
}

void PseudoInverse::pseudoInverse(Eigen::Ref<Eigen::MatrixXd> out) {
  assert(path_ != Path::None && "PseudoInverse: call factorize() first");
  assert(out.rows() == cols_ && out.cols() == rows_);
  Bwork_.topLeftCorner(rows_, rows_).setIdentity();
  applyPinvToWork(rows_);
  out = Xwork_.topLeftCorner(cols_, rows_);
}

void PseudoInverse::nullSpaceProjector(Eigen::Ref<Eigen::MatrixXd> out) {
  assert(path_ != Path::None && "PseudoInverse: call factorize() first");
  assert(out.rows() == cols_ && out.cols() == cols_);
  Bwork_.topLeftCorner(rows_, cols_) = J_.topLeftCorner(rows_, cols_);
  applyPinvToWork(cols_);
  out = -Xwork_.topLeftCorner(cols_, cols_);
  out.diagonal().array() += 1.0;
}

}  // namespace legik
