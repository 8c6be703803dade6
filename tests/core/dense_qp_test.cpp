// The dual active-set QP solver against an independent oracle: brute force over active sets
// (every subset of the inequalities held with equality, each KKT system solved by full-pivot LU,
// the feasible solution of least cost kept; none feasible = the problem is infeasible), on
// hundreds of random feasible and infeasible problems; the KKT conditions on every optimum.
#include "legik/qp/dense_qp.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <limits>
#include <random>

#include "legik/error.hpp"
#include "support/allocation_counter.hpp"

namespace legik {
namespace {

struct Problem {
  Eigen::MatrixXd H, E, C;
  Eigen::VectorXd g, e, d;
};

struct Oracle {
  bool feasible = false;
  Eigen::VectorXd x;
  double cost = std::numeric_limits<double>::infinity();
};

double cost(const Problem& p, const Eigen::VectorXd& x) { return 0.5 * x.dot(p.H * x) + p.g.dot(x); }

bool satisfies(const Problem& p, const Eigen::VectorXd& x, double tol) {
  const double scale = 1.0 + x.norm();
  if (p.E.rows() > 0 && (p.E * x - p.e).cwiseAbs().maxCoeff() > tol * scale) return false;
  if (p.C.rows() > 0 && (p.C * x - p.d).minCoeff() < -tol * scale) return false;
  return true;
}

// Every subset S of the inequalities: min cost s.t. E x = e, C_S x = d_S by the KKT system
// [H Nᵀ; N 0] [x; −μ] = [−g; rhs] (N = [E; C_S] of full row rank, else S is skipped: a convex
// QP's optimum is always reached by some independent active set).
Oracle bruteForce(const Problem& p) {
  const int n = static_cast<int>(p.H.rows()), me = static_cast<int>(p.E.rows()), mi = static_cast<int>(p.C.rows());
  Oracle best;
  for (unsigned mask = 0; mask < (1u << mi); ++mask) {
    int m = me;
    for (int j = 0; j < mi; ++j) m += (mask >> j) & 1u;
    if (m > n) continue;
    Eigen::MatrixXd N(m, n);
    Eigen::VectorXd rhs(m);
    N.topRows(me) = p.E;
    rhs.head(me) = p.e;
    for (int j = 0, row = me; j < mi; ++j)
      if ((mask >> j) & 1u) {
        N.row(row) = p.C.row(j);
        rhs[row++] = p.d[j];
      }
    if (m > 0 && Eigen::FullPivLU<Eigen::MatrixXd>(N).rank() < m) continue;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = p.H;
    K.topRightCorner(n, m) = N.transpose();
    K.bottomLeftCorner(m, n) = N;
    Eigen::VectorXd b(n + m);
    b << -p.g, rhs;
    const Eigen::VectorXd x = K.fullPivLu().solve(b).head(n);
    if (!satisfies(p, x, 1e-9)) continue;
    const double c = cost(p, x);
    if (c < best.cost) {
      best.feasible = true;
      best.cost = c;
      best.x = x;
    }
  }
  return best;
}

// A random problem of n ≤ 5 variables, m_e < n independent equalities, m_i ≤ 8 inequalities:
// feasible by construction (a point x0 satisfies everything) or with bounds raised at random
// (then feasible or not, as the oracle finds).
Problem randomProblem(std::mt19937& rng, bool make_feasible) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> nd(1, 5);
  const int n = nd(rng);
  const int me = std::uniform_int_distribution<int>(0, n - 1)(rng);
  const int mi = std::uniform_int_distribution<int>(0, 8)(rng);
  auto draw = [&](int r, int c) {
    Eigen::MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = u(rng);
    return M;
  };
  Problem p;
  const Eigen::MatrixXd M = draw(n, n);
  p.H = M * M.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
  p.g = 3.0 * draw(n, 1);
  p.E = draw(me, n);
  p.C = draw(mi, n);
  const Eigen::VectorXd x0 = draw(n, 1);
  p.e = p.E * x0;
  p.d = p.C * x0;
  for (int j = 0; j < mi; ++j) p.d[j] += make_feasible ? -0.5 * std::abs(u(rng)) : 2.0 * std::abs(u(rng));
  return p;
}

void expectKkt(const Problem& p, const DenseQp& qp) {
  const Eigen::VectorXd x = qp.x();
  const double scale = 1.0 + x.norm() + p.g.norm();
  Eigen::VectorXd stationarity = p.H * x + p.g;
  if (p.E.rows() > 0) stationarity -= p.E.transpose() * qp.equalityMultipliers();
  if (p.C.rows() > 0) stationarity -= p.C.transpose() * qp.inequalityMultipliers();
  EXPECT_LE(stationarity.norm(), 1e-9 * scale);
  EXPECT_TRUE(satisfies(p, x, 1e-9));
  for (int j = 0; j < p.C.rows(); ++j) {
    const double lambda = qp.inequalityMultipliers()[j], slack = p.C.row(j).dot(x) - p.d[j];
    EXPECT_GE(lambda, -1e-12) << "inequality " << j;
    EXPECT_LE(std::abs(lambda * slack), 1e-9 * scale) << "inequality " << j;
  }
  EXPECT_NEAR(qp.cost(), cost(p, x), 1e-9 * (1.0 + std::abs(qp.cost())));
}

TEST(DenseQp, MatchesBruteForceOnRandomProblems) {
  std::mt19937 rng(3);
  DenseQp qp(5, 5, 8);
  int optimal = 0, infeasible = 0, with_active = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const Problem p = randomProblem(rng, trial % 2 == 0);
    const Oracle oracle = bruteForce(p);
    const QpStatus status = qp.solve(p.H, p.g, p.E, p.e, p.C, p.d);
    ASSERT_EQ(status == QpStatus::Optimal, oracle.feasible) << "trial " << trial << ": " << toString(status);
    if (!oracle.feasible) {
      EXPECT_EQ(status, QpStatus::Infeasible) << "trial " << trial;
      ++infeasible;
      continue;
    }
    ++optimal;
    with_active += qp.activeCount() > static_cast<int>(p.E.rows());
    EXPECT_LE((qp.x() - oracle.x).norm(), 1e-7 * (1.0 + oracle.x.norm())) << "trial " << trial;
    EXPECT_NEAR(qp.cost(), oracle.cost, 1e-8 * (1.0 + std::abs(oracle.cost))) << "trial " << trial;
    expectKkt(p, qp);
  }
  // The draw covers both outcomes and optima held by inequalities (not just the equalities).
  EXPECT_GE(optimal, 300);
  EXPECT_GE(infeasible, 100);
  EXPECT_GE(with_active, 200);
}

// Equalities that repeat earlier ones: skipped when consistent (same optimum as without them),
// infeasible when not.
TEST(DenseQp, DependentEqualities) {
  std::mt19937 rng(8);
  DenseQp qp(5, 6, 8);
  for (int trial = 0; trial < 100; ++trial) {
    Problem p = randomProblem(rng, true);
    if (p.E.rows() == 0) continue;
    Problem q = p;
    const int me = static_cast<int>(p.E.rows());
    q.E.conservativeResize(me + 1, Eigen::NoChange);
    q.e.conservativeResize(me + 1);
    q.E.row(me) = 2.0 * p.E.row(0) - 0.5 * p.E.row(me - 1);
    q.e[me] = 2.0 * p.e[0] - 0.5 * p.e[me - 1];
    ASSERT_EQ(qp.solve(p.H, p.g, p.E, p.e, p.C, p.d), QpStatus::Optimal);
    const Eigen::VectorXd x = qp.x();
    ASSERT_EQ(qp.solve(q.H, q.g, q.E, q.e, q.C, q.d), QpStatus::Optimal) << "trial " << trial;
    EXPECT_LE((qp.x() - x).norm(), 1e-9 * (1.0 + x.norm()));
    q.e[me] += 0.1;
    EXPECT_EQ(qp.solve(q.H, q.g, q.E, q.e, q.C, q.d), QpStatus::Infeasible) << "trial " << trial;
  }
}

// x ≥ 1 and −x ≥ 0 (x ≤ 0): no point; an unconstrained QP: −H⁻¹ g.
TEST(DenseQp, LiteralCases) {
  DenseQp qp(2, 1, 2);
  const Eigen::MatrixXd H = Eigen::Vector2d(2.0, 4.0).asDiagonal();
  const Eigen::Vector2d g(-2.0, 4.0);
  const Eigen::MatrixXd none(0, 2);
  const Eigen::VectorXd empty(0);
  ASSERT_EQ(qp.solve(H, g, none, empty, none, empty), QpStatus::Optimal);
  EXPECT_LE((qp.x() - Eigen::Vector2d(1.0, -1.0)).norm(), 1e-15);
  EXPECT_DOUBLE_EQ(qp.cost(), -3.0);  // ½(2 + 4) − 2 − 4
  Eigen::MatrixXd C(2, 2);
  C << 1, 0, -1, 0;
  EXPECT_EQ(qp.solve(H, g, none, empty, C, Eigen::Vector2d(1.0, 0.0)), QpStatus::Infeasible);
  // x₁ ≥ 2: the bound holds with multiplier H₁₁ (2 − 1) = 2.
  ASSERT_EQ(qp.solve(H, g, none, empty, C.topRows(1), Eigen::VectorXd::Constant(1, 2.0)), QpStatus::Optimal);
  EXPECT_NEAR(qp.x()[0], 2.0, 1e-15);
  EXPECT_NEAR(qp.inequalityMultipliers()[0], 2.0, 1e-14);
}

TEST(DenseQp, IterationLimitAndInvalidInput) {
  std::mt19937 rng(21);
  DenseQp qp(5, 5, 8);
  int capped = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Problem p = randomProblem(rng, true);
    qp.setIterationLimit(1000);
    if (qp.solve(p.H, p.g, p.E, p.e, p.C, p.d) != QpStatus::Optimal || qp.iterations() < 2) continue;
    qp.setIterationLimit(1);
    EXPECT_EQ(qp.solve(p.H, p.g, p.E, p.e, p.C, p.d), QpStatus::IterationLimit);
    ++capped;
  }
  EXPECT_GE(capped, 10);
  const Eigen::MatrixXd none(0, 2);
  const Eigen::VectorXd empty(0);
  EXPECT_EQ(qp.solve(Eigen::Matrix2d(Eigen::Vector2d(1.0, -1.0).asDiagonal()), Eigen::Vector2d::Zero(), none, empty,
                     none, empty),
            QpStatus::InvalidInput);  // not positive definite
  EXPECT_EQ(qp.solve(Eigen::MatrixXd::Identity(6, 6), Eigen::VectorXd::Zero(6), Eigen::MatrixXd(0, 6), empty,
                     Eigen::MatrixXd(0, 6), empty),
            QpStatus::InvalidInput);  // more variables than the workspace
  EXPECT_THROW(DenseQp(0, 0, 0), InvalidArgument);
  EXPECT_THROW(qp.setIterationLimit(0), InvalidArgument);
}

TEST(DenseQp, SolveAllocatesNothing) {
  std::mt19937 rng(4);
  DenseQp qp(5, 5, 8);
  std::vector<Problem> problems;
  for (int i = 0; i < 50; ++i) problems.push_back(randomProblem(rng, i % 3 != 0));
  int optimal = 0;
  const testing::AllocationScope scope;
  for (const Problem& p : problems) optimal += qp.solve(p.H, p.g, p.E, p.e, p.C, p.d) == QpStatus::Optimal;
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_GT(optimal, 0);
}

}  // namespace
}  // namespace legik
