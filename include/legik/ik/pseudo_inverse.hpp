// Pseudo-inverses and null-space projectors of one matrix, with a preallocated workspace
// (SPEC §3). Pure linear algebra: a Jacobian here is any k × c matrix (c = nv = n + 6).
//
//   J#     = Jᵀ (J Jᵀ)⁻¹             Moore–Penrose, full row rank (fast path: LLT of J Jᵀ)
//   J#     = V Σ⁺ Uᵀ                 Moore–Penrose in general (SVD; σ < tolerance dropped)
//   J^{#λ} = Jᵀ (J Jᵀ + λ² I)⁻¹      damped least squares (the unnumbered equation after (12))
//   N      = I − J# J,  N^λ = I − J^{#λ} J     (both symmetric)
//
// Use in three stages, so that one factorization serves every product and nothing is
// decomposed twice:
//   pinv.setMatrix(J);           // copy J into the workspace and form the Gram matrix J Jᵀ
//   pinv.analyze();              // optional: rank, σ_min, condition, manipulability
//                                //   (analyze(Analysis::SigmaMin): rank, σ_min, manipulability,
//                                //   cheaply, from the Cholesky factor that factorize(0) reuses)
//   pinv.factorize(lambda);      // LLT of J Jᵀ + λ² I, or the SVD when that is singular
//   pinv.solve(b, x);            // x = J# b, without forming J#
//   pinv.projectNullSpace(y, x); // x = N y = y − J# (J y), without forming N
// (`compute(J, lambda)` runs the three stages.) A workspace can also take the leading rows of
// another one's matrix, with its J Jᵀ and undamped Cholesky factor (setLeadingRows), and J can
// be written in place (beginMatrix / endMatrix) instead of copied.
//
// Allocation: the constructor / reserve(max_rows, max_cols) allocate everything; afterwards
// every call with rows ≤ max_rows and cols ≤ max_cols allocates nothing. The workspace holds
// matrices at capacity and works on their top-left blocks; the eigen solver and the SVD run on
// zero-padded capacity-sized copies ([J 0; 0 0]# = [J# 0; 0 0]), because Eigen's decompositions
// reallocate whenever the matrix size changes.
//
// Inputs are Eigen::Ref: pass contiguous column-major vectors and matrices (VectorXd segments,
// MatrixXd blocks); any other expression would make Eigen copy it into a heap temporary.
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

namespace legik {

// Outcome of a factorization. Singular: J is numerically not of full row rank (σ_min below the
// tolerance) and was inverted without damping; the result is then the truncated-SVD
// Moore–Penrose pseudo-inverse, finite, but a task or constraint is no longer met exactly.
enum class SolveStatus { Ok, Singular };

// The worse of two statuses.
inline SolveStatus worst(SolveStatus a, SolveStatus b) {
  return (a == SolveStatus::Singular || b == SolveStatus::Singular) ? SolveStatus::Singular
                                                                    : SolveStatus::Ok;
}

// What analyze() computes. Full: all of MatrixDiagnostics, from the eigenvalues of J Jᵀ.
// SigmaMin: rank, σ_min and manipulability only (sigma_max and condition are NaN), from the
// Cholesky factor of J Jᵀ — manipulability = Π L_ii, σ_min² = the smallest eigenvalue by
// inverse iteration with shifts certified by Cholesky (λ_min ∈ (shift, Rayleigh quotient],
// to ~1e-11 relative plus round-off), warm-started from the previous call's vector — which
// factorize(0) then reuses. Falls back to Full when J is not of full row rank numerically
// (Cholesky fails or σ_min < tolerance) or the iteration does not converge.
enum class Analysis { Full, SigmaMin };

// How to factorize. Cholesky: the fast full-row-rank path, falling back to the SVD when J is
// found singular (undamped only). Svd: always the SVD (rank-revealing, slower).
enum class PinvMethod { Cholesky, Svd };

// Conditioning of J (k × c) with respect to its rows: the singular values σ_1 ≥ … ≥ σ_k of
// J (σ_i = 0 for i > c), from the eigenvalues of J Jᵀ (or from the SVD when it ran).
// Eigenvalues of J Jᵀ resolve σ only down to about 1e-8·σ_max: keep the tolerance above that.
struct MatrixDiagnostics {
  int rank = 0;                 // number of σ_i ≥ tolerance
  double sigma_min = 0.0;       // σ_k (0 if k > c)
  double sigma_max = 0.0;       // σ_1
  double condition = 0.0;       // σ_max / σ_min; +infinity when σ_min = 0
  double manipulability = 0.0;  // sqrt(det(J Jᵀ)) = Π σ_i (Yoshikawa)
};

class PseudoInverse {
 public:
  static constexpr double kDefaultTolerance = 1e-6;

  PseudoInverse() = default;
  PseudoInverse(int max_rows, int max_cols) { reserve(max_rows, max_cols); }
  // Allocates the workspace for matrices up to max_rows × max_cols.
  void reserve(int max_rows, int max_cols);

  int maxRows() const { return max_rows_; }
  int maxCols() const { return max_cols_; }

  // Singular values below this (absolute) tolerance count as zero.
  void setTolerance(double tolerance) { tolerance_ = tolerance; }
  double tolerance() const { return tolerance_; }

  // Stage 1: copy J (rows ≤ maxRows, cols ≤ maxCols; any Eigen expression) and form J Jᵀ.
  template <class Derived>
  void setMatrix(const Eigen::MatrixBase<Derived>& J) {
    checkSize(static_cast<int>(J.rows()), static_cast<int>(J.cols()));
    rows_ = static_cast<int>(J.rows());
    cols_ = static_cast<int>(J.cols());
    J_.topLeftCorner(rows_, cols_) = J;
    formGram();
  }
  // Stage 1 alternative: write J in place. Returns the rows × cols block to fill (its previous
  // contents are unspecified); endMatrix() then forms J Jᵀ. Nothing else in between.
  Eigen::Block<Eigen::MatrixXd> beginMatrix(int rows, int cols) {
    checkSize(rows, cols);
    rows_ = rows;
    cols_ = cols;
    return J_.topLeftCorner(rows_, cols_);
  }
  void endMatrix() { formGram(); }
  // Sets column `col` of the stored J to zero and re-forms J Jᵀ: a variable held fixed (a joint
  // at its limit, BalanceController), which every J# then leaves at 0. Stage 2 and 3 follow.
  void zeroColumn(int col);
  // Stage 1 alternative: J = the first `rows` rows of other's matrix. J Jᵀ is their leading
  // block, and so is the Cholesky factor (adopted if other holds the undamped one, e.g. after
  // other.analyze(Analysis::SigmaMin)): nothing is recomputed.
  void setLeadingRows(const PseudoInverse& other, int rows);
  // Stage 2 (optional): diagnostics (see Analysis). Also makes factorize(0) decide singularity
  // from σ_min (otherwise from the Cholesky pivots, which can miss near-singularity).
  const MatrixDiagnostics& analyze(Analysis what = Analysis::Full);
  // Stage 2 alternative: adopt the diagnostics of this same matrix, already computed in another
  // workspace (J_A = J_B in four-leg stance), instead of decomposing it again.
  void setDiagnostics(const MatrixDiagnostics& diagnostics) {
    diagnostics_ = diagnostics;
    analyzed_ = true;
  }
  // Stage 3: factorize for J# (lambda = 0) or J^{#λ} (lambda > 0).
  SolveStatus factorize(double lambda = 0.0, PinvMethod method = PinvMethod::Cholesky);

  // The three stages at once.
  template <class Derived>
  SolveStatus compute(const Eigen::MatrixBase<Derived>& J, double lambda = 0.0,
                      PinvMethod method = PinvMethod::Cholesky) {
    setMatrix(J);
    analyze();
    return factorize(lambda, method);
  }

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double damping() const { return lambda_; }
  SolveStatus status() const { return status_; }
  bool usedSvd() const { return path_ == Path::Svd; }
  const MatrixDiagnostics& diagnostics() const { return diagnostics_; }
  // The stored J (rows × cols).
  Eigen::Block<const Eigen::MatrixXd> matrix() const {
    return J_.topLeftCorner(rows_, cols_);
  }

  // After factorize. `J#` below means J# or J^{#λ}, and N means N or N^λ, per the damping.
  // x = J# b.  b: rows, x: cols.
  void solve(const Eigen::Ref<const Eigen::VectorXd>& b, Eigen::Ref<Eigen::VectorXd> x);
  // x = N y = y − J# (J y).  y, x: cols; x may be y.
  void projectNullSpace(const Eigen::Ref<const Eigen::VectorXd>& y,
                        Eigen::Ref<Eigen::VectorXd> x);
  // X = J# B.  B: rows × m, X: cols × m, m ≤ max(maxRows, maxCols).
  void solveMatrix(const Eigen::Ref<const Eigen::MatrixXd>& B, Eigen::Ref<Eigen::MatrixXd> X);
  // X = N M.  M, X: cols × m; X may be M.
  void projectNullSpaceLeft(const Eigen::Ref<const Eigen::MatrixXd>& M,
                            Eigen::Ref<Eigen::MatrixXd> X);
  // X = M N (N is symmetric, so M N = (N Mᵀ)ᵀ).  M, X: m × cols; X may be M.
  void projectNullSpaceRight(const Eigen::Ref<const Eigen::MatrixXd>& M,
                             Eigen::Ref<Eigen::MatrixXd> X);
  // Forms J# (cols × rows) and N (cols × cols): for analysis and tests, not the hot path.
  void pseudoInverse(Eigen::Ref<Eigen::MatrixXd> out);
  void nullSpaceProjector(Eigen::Ref<Eigen::MatrixXd> out);

 private:
  enum class Path { None, Cholesky, Svd };

  void checkSize(int rows, int cols) const;
  void formGram();
  void analyzeFull();
  bool analyzeSigmaMin();
  // λ_min(J Jᵀ) from the undamped factor in L_; false if not converged.
  bool smallestEigenvalue(double& lambda_min);
  // L_ = Cholesky factor of J Jᵀ + λ² I, reused if it is already there.
  bool factorizeCholesky();
  void factorizeSvd();
  // Y = J# B with B already in Bwork_ (rows × m), result in Xwork_ (cols × m).
  void applyPinvToWork(int m);

  int max_rows_ = 0, max_cols_ = 0, max_rhs_ = 0;
  int rows_ = 0, cols_ = 0;
  double tolerance_ = kDefaultTolerance;
  double lambda_ = 0.0;
  bool analyzed_ = false;
  Path path_ = Path::None;
  SolveStatus status_ = SolveStatus::Ok;
  MatrixDiagnostics diagnostics_;

  Eigen::MatrixXd J_;     // max_rows × max_cols, J in the top-left block
  Eigen::MatrixXd G_;     // max_rows × max_rows, J Jᵀ zero-padded
  Eigen::MatrixXd L_;     // max_rows × max_rows, Cholesky factor of J Jᵀ + λ² I
  bool factor_valid_ = false;   // L_ holds the factor for factor_lambda_ (or its failure)
  bool factor_ok_ = false;
  double factor_lambda_ = 0.0;
  Eigen::MatrixXd Ls_, Lt_;     // max_rows × max_rows: Cholesky factors of J Jᵀ − s I (current, trial)
  Eigen::VectorXd vmin_;        // eigenvector estimate of λ_min (warm start), max_rows
  int vmin_rows_ = -1;          // its size, −1 if none
  Eigen::VectorXd iter_work_;   // max_rows
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig_;
  Eigen::MatrixXd Jpad_;  // max_rows × max_cols, J zero-padded for the SVD
  Eigen::JacobiSVD<Eigen::MatrixXd> svd_;
  Eigen::VectorXd svd_weight_;  // 1/σ_i (σ_i ≥ tol) or σ_i/(σ_i² + λ²); 0 otherwise
  int svd_count_ = 0;           // number of leading σ_i with a nonzero weight

  Eigen::VectorXd row_work_, row_work2_, col_work_, rank_work_;
  Eigen::MatrixXd Bwork_;   // max_rows × max_rhs
  Eigen::MatrixXd Xwork_;   // max_cols × max_rhs
  Eigen::MatrixXd Rwork_;   // min(max_rows, max_cols) × max_rhs
};

}  // namespace legik
