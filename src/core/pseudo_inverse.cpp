#include "legik/pseudo_inverse.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <string>

#include "legik/error.hpp"

namespace legik {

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
  path_ = Path::None;
}

const MatrixDiagnostics& PseudoInverse::analyze() {
  analyzed_ = true;
  diagnostics_ = MatrixDiagnostics{};
  if (rows_ == 0) return diagnostics_;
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
  return diagnostics_;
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
  auto Lb = L_.topLeftCorner(rows_, rows_);
  Lb = G_.topLeftCorner(rows_, rows_);
  Lb.diagonal().array() += lambda_ * lambda_;
  Eigen::Ref<Eigen::MatrixXd> L(Lb);
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(L);  // in place: L holds the factor afterwards
  path_ = Path::Cholesky;
  return llt.info() == Eigen::Success;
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
    const auto L = L_.topLeftCorner(rows_, rows_);
    L.triangularView<Eigen::Lower>().solveInPlace(y);
    L.transpose().triangularView<Eigen::Upper>().solveInPlace(y);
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
