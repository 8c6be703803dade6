// Tests of the pseudo-inverse workspace (SPEC §3): Penrose's conditions, fast path == SVD path,
// projector properties, damped → plain as λ → 0, diagnostics, singular status, no allocation.
#include "legik/ik/pseudo_inverse.hpp"

#include <gtest/gtest.h>

#include "support/random_matrix.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "support/allocation_counter.hpp"

namespace legik {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

using testing::randomMatrix;

VectorXd randomVector(std::mt19937& rng, int size) { return randomMatrix(rng, size, 1); }

// A rows × cols matrix of rank exactly `rank` (product of two random factors).
MatrixXd randomRankDeficient(std::mt19937& rng, int rows, int cols, int rank) {
  return randomMatrix(rng, rows, rank) * randomMatrix(rng, rank, cols);
}

MatrixXd formPinv(PseudoInverse& p) {
  MatrixXd out(p.cols(), p.rows());
  p.pseudoInverse(out);
  return out;
}

MatrixXd formProjector(PseudoInverse& p) {
  MatrixXd out(p.cols(), p.cols());
  p.nullSpaceProjector(out);
  return out;
}

void expectPenrose(const MatrixXd& J, const MatrixXd& X, double tol) {
  EXPECT_LT((J * X * J - J).norm(), tol) << "J X J = J";
  EXPECT_LT((X * J * X - X).norm(), tol) << "X J X = X";
  EXPECT_LT((J * X - (J * X).transpose()).norm(), tol) << "(J X)ᵀ = J X";
  EXPECT_LT((X * J - (X * J).transpose()).norm(), tol) << "(X J)ᵀ = X J";
}

TEST(PseudoInverse, SvdPathSatisfiesPenroseConditionsOnFullRankMatrices) {
  std::mt19937 rng(1);
  PseudoInverse p(20, 20);
  for (int trial = 0; trial < 30; ++trial) {
    const int rows = 1 + static_cast<int>(rng() % 20), cols = 1 + static_cast<int>(rng() % 20);
    const MatrixXd J = randomMatrix(rng, rows, cols);
    p.compute(J, 0.0, PinvMethod::Svd);
    EXPECT_TRUE(p.usedSvd());
    expectPenrose(J, formPinv(p), 1e-9);
  }
}

TEST(PseudoInverse, SvdPathSatisfiesPenroseConditionsOnRankDeficientMatrices) {
  std::mt19937 rng(2);
  PseudoInverse p(20, 20);
  for (int trial = 0; trial < 30; ++trial) {
    const int rows = 2 + static_cast<int>(rng() % 19), cols = 2 + static_cast<int>(rng() % 19);
    const int rank = 1 + static_cast<int>(rng() % (std::min(rows, cols) - 1));
    const MatrixXd J = randomRankDeficient(rng, rows, cols, rank);
    const SolveStatus s = p.compute(J, 0.0, PinvMethod::Svd);
    EXPECT_EQ(p.diagnostics().rank, rank);
    EXPECT_EQ(s, rank < rows ? SolveStatus::Singular : SolveStatus::Ok);
    expectPenrose(J, formPinv(p), 1e-8);
  }
}

TEST(PseudoInverse, CholeskyPathEqualsSvdPathOnFullRowRank) {
  std::mt19937 rng(3);
  PseudoInverse fast(18, 30), svd(18, 30);
  for (int trial = 0; trial < 30; ++trial) {
    const int cols = 5 + static_cast<int>(rng() % 26);
    const int rows = 1 + static_cast<int>(rng() % std::min(18, cols - 1));
    const MatrixXd J = randomMatrix(rng, rows, cols);
    EXPECT_EQ(fast.compute(J), SolveStatus::Ok);
    EXPECT_FALSE(fast.usedSvd());
    svd.compute(J, 0.0, PinvMethod::Svd);
    EXPECT_LT((formPinv(fast) - formPinv(svd)).norm(), 1e-9);
    EXPECT_LT((J * formPinv(fast) - MatrixXd::Identity(rows, rows)).norm(), 1e-9);
  }
}

TEST(PseudoInverse, ProjectorIsIdempotentSymmetricAndAnnihilatedByJ) {
  std::mt19937 rng(4);
  PseudoInverse p(15, 18);
  for (PinvMethod method : {PinvMethod::Cholesky, PinvMethod::Svd}) {
    for (int trial = 0; trial < 20; ++trial) {
      const int rows = 1 + static_cast<int>(rng() % 15);
      // Every other trial rank-deficient (the Cholesky path then falls back to the SVD).
      const MatrixXd J = trial % 2 == 0 ? randomMatrix(rng, rows, 18)
                                        : randomRankDeficient(rng, rows, 18, (rows + 1) / 2);
      p.compute(J, 0.0, method);
      const MatrixXd N = formProjector(p);
      EXPECT_LT((N * N - N).norm(), 1e-9);
      EXPECT_LT((N - N.transpose()).norm(), 1e-12);
      EXPECT_LT((J * N).norm(), 1e-9 * std::max(1.0, J.norm()));
    }
  }
}

TEST(PseudoInverse, ApplyingEqualsMultiplyingByTheFormedMatrices) {
  std::mt19937 rng(5);
  PseudoInverse p(12, 18);
  for (PinvMethod method : {PinvMethod::Cholesky, PinvMethod::Svd}) {
    for (double lambda : {0.0, 0.05}) {
      const MatrixXd J = randomMatrix(rng, 12, 18);
      p.compute(J, lambda, method);
      const MatrixXd X = formPinv(p), N = formProjector(p);
      const VectorXd b = randomVector(rng, 12), y = randomVector(rng, 18);
      VectorXd x(18), z(18);
      p.solve(b, x);
      EXPECT_LT((x - X * b).norm(), 1e-10);
      p.projectNullSpace(y, z);
      EXPECT_LT((z - N * y).norm(), 1e-10);
      z = y;
      p.projectNullSpace(z, z);  // in place
      EXPECT_LT((z - N * y).norm(), 1e-10);
      const MatrixXd M = randomMatrix(rng, 18, 5), R = randomMatrix(rng, 7, 18),
                     B = randomMatrix(rng, 12, 4);
      MatrixXd NM(18, 5), RN(7, 18), XB(18, 4);
      p.projectNullSpaceLeft(M, NM);
      p.projectNullSpaceRight(R, RN);
      p.solveMatrix(B, XB);
      EXPECT_LT((NM - N * M).norm(), 1e-10);
      EXPECT_LT((RN - R * N).norm(), 1e-10);
      EXPECT_LT((XB - X * B).norm(), 1e-10);
    }
  }
}

TEST(PseudoInverse, DampedMatchesItsDefinitionOnBothPaths) {
  std::mt19937 rng(6);
  PseudoInverse p(9, 18);
  const MatrixXd J = randomMatrix(rng, 9, 18);
  const double lambda = 0.3;
  const MatrixXd expected =
      J.transpose() * (J * J.transpose() + lambda * lambda * MatrixXd::Identity(9, 9)).inverse();
  for (PinvMethod method : {PinvMethod::Cholesky, PinvMethod::Svd}) {
    EXPECT_EQ(p.compute(J, lambda, method), SolveStatus::Ok);
    EXPECT_LT((formPinv(p) - expected).norm(), 1e-10);
    EXPECT_LT((formProjector(p) - (MatrixXd::Identity(18, 18) - expected * J)).norm(), 1e-10);
  }
}

TEST(PseudoInverse, DampedTendsToPlainAsLambdaShrinks) {
  std::mt19937 rng(7);
  PseudoInverse plain(12, 18), damped(12, 18);
  const MatrixXd J = randomMatrix(rng, 12, 18);
  plain.compute(J);
  const MatrixXd X = formPinv(plain), N = formProjector(plain);
  double previous = INFINITY, previous_n = INFINITY;
  for (double lambda : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5}) {
    damped.compute(J, lambda);
    const double error = (formPinv(damped) - X).norm();
    const double error_n = (formProjector(damped) - N).norm();
    EXPECT_LT(error, previous);
    EXPECT_LT(error_n, previous_n);
    previous = error;
    previous_n = error_n;
  }
  EXPECT_LT(previous, 1e-6);
  EXPECT_LT(previous_n, 1e-6);
}

TEST(PseudoInverse, DiagnosticsMatchTheSingularValues) {
  std::mt19937 rng(8);
  PseudoInverse p(14, 18);
  for (int trial = 0; trial < 10; ++trial) {
    const int rows = 1 + static_cast<int>(rng() % 14);
    const MatrixXd J = randomMatrix(rng, rows, 18);
    p.setMatrix(J);
    const MatrixDiagnostics d = p.analyze();
    const Eigen::JacobiSVD<MatrixXd> svd(J);
    const VectorXd s = svd.singularValues();
    EXPECT_EQ(d.rank, rows);
    EXPECT_NEAR(d.sigma_min, s(rows - 1), 1e-9);
    EXPECT_NEAR(d.sigma_max, s(0), 1e-9);
    EXPECT_NEAR(d.condition, s(0) / s(rows - 1), 1e-6 * d.condition);
    const double manip = std::sqrt((J * J.transpose()).determinant());
    EXPECT_NEAR(d.manipulability, manip, 1e-9 * manip);
  }
}

TEST(PseudoInverse, SingularMatrixOnTheFastPathReportsSingularAndStaysFinite) {
  std::mt19937 rng(9);
  PseudoInverse p(12, 18), svd(12, 18);
  MatrixXd J = randomMatrix(rng, 12, 18);
  J.row(11) = J.row(3) - 2.0 * J.row(7);  // exactly dependent rows
  for (bool analyzed : {true, false}) {
    p.setMatrix(J);
    if (analyzed) p.analyze();
    EXPECT_EQ(p.factorize(0.0), SolveStatus::Singular);
    EXPECT_TRUE(p.usedSvd());
    const MatrixXd X = formPinv(p);
    EXPECT_TRUE(X.allFinite());
    svd.compute(J, 0.0, PinvMethod::Svd);
    EXPECT_LT((X - formPinv(svd)).norm(), 1e-8);
    expectPenrose(J, X, 1e-8);
  }
  // Damping makes the same matrix regular.
  EXPECT_EQ(p.compute(J, 0.05), SolveStatus::Ok);
  EXPECT_FALSE(p.usedSvd());
  EXPECT_LT(formPinv(p).norm(), 12.0 / (2 * 0.05));  // ‖J^{#λ}‖₂ ≤ 1/(2λ) per singular value
}

TEST(PseudoInverse, NoRowsGivesZeroInverseAndIdentityProjector) {
  PseudoInverse p(3, 6);
  p.compute(MatrixXd(0, 6));
  VectorXd y = VectorXd::LinSpaced(6, 1.0, 6.0), x(6);
  p.projectNullSpace(y, x);
  EXPECT_EQ(x, y);
  p.solve(VectorXd(0), x);
  EXPECT_EQ(x, VectorXd::Zero(6));
}

TEST(PseudoInverse, CapacityExceededThrows) {
  PseudoInverse p(3, 6);
  EXPECT_THROW(p.setMatrix(MatrixXd::Zero(4, 6)), std::invalid_argument);
  EXPECT_THROW(p.setMatrix(MatrixXd::Zero(3, 7)), std::invalid_argument);
  p.setMatrix(MatrixXd::Identity(3, 6));
  EXPECT_THROW(p.factorize(-1.0), std::invalid_argument);
}

TEST(PseudoInverse, NoHeapAllocationAfterReserveAtAnySizeWithinCapacity) {
  std::mt19937 rng(10);
  PseudoInverse p(14, 18);
  // Inputs and outputs prepared before counting.
  std::vector<MatrixXd> Js;
  for (int rows : {14, 9, 12, 3, 11, 14, 1})
    Js.push_back(rows == 11 ? randomRankDeficient(rng, rows, 18, 6) : randomMatrix(rng, rows, 18));
  Js.push_back(randomMatrix(rng, 7, 10));  // fewer columns
  VectorXd b = randomVector(rng, 14), y = randomVector(rng, 18), x(18);
  MatrixXd M = randomMatrix(rng, 18, 18), out = MatrixXd::Zero(18, 18);
  legik::testing::AllocationScope scope;
  for (const MatrixXd& J : Js) {
    const int r = static_cast<int>(J.rows()), c = static_cast<int>(J.cols());
    for (PinvMethod method : {PinvMethod::Cholesky, PinvMethod::Svd}) {
      for (double lambda : {0.0, 0.1}) {
        p.setMatrix(J);
        p.analyze();
        p.factorize(lambda, method);
        p.solve(b.head(r), x.head(c));
        p.projectNullSpace(y.head(c), x.head(c));
        p.projectNullSpaceLeft(M.topLeftCorner(c, 5), out.topLeftCorner(c, 5));
        p.projectNullSpaceRight(M.topLeftCorner(6, c), out.topLeftCorner(6, c));
        p.solveMatrix(M.topLeftCorner(r, 4), out.topLeftCorner(c, 4));
        p.pseudoInverse(out.topLeftCorner(c, r));
        p.nullSpaceProjector(out.topLeftCorner(c, c));
      }
    }
  }
  EXPECT_EQ(scope.count(), 0u);
}

}  // namespace
}  // namespace legik
