// The weighted, pushing distribution of a base wrench over point contacts, against independent
// oracles: the dense KKT system of the same weighted least-norm problem, and a brute-force
// search over which contacts carry no load (every subset, each solved by its own KKT system).
#include "legik/control/contact_force_distribution.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>  // cross
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "legik/error.hpp"
#include "support/allocation_counter.hpp"
#include "support/contact_wrench.hpp"

namespace legik {
namespace {

using testing::skew;
using testing::wrenchMap;

// Three draws in order (the arguments of one call are evaluated in an unspecified order, which
// gcc and clang choose differently: the same seed would give the two builds different data).
Eigen::Vector3d draw3(std::uniform_real_distribution<double>& u, std::mt19937& rng) {
  const double x = u(rng), y = u(rng), z = u(rng);
  return {x, y, z};
}

// Feet of a small quadruped ~0.14 m below its base, jittered.
std::vector<Eigen::Vector3d> feet(int k, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  const Eigen::Vector3d corners[4] = {{0.1, 0.07, -0.14}, {0.1, -0.07, -0.14}, {-0.1, 0.07, -0.14}, {-0.1, -0.07, -0.14}};
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < k; ++i) p.push_back(corners[i] + Eigen::Vector3d(1.0, 1.0, 0.2).cwiseProduct(draw3(u, rng)));
  return p;
}

// The weight of a 2.5 kg body whose COG is at (x, y) plus a small random wrench.
Eigen::VectorXd wrench(double x, double y, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d weight(0, 0, 2.5 * 9.81), cog(x, y, 0.0);
  Eigen::VectorXd b(6);
  const Eigen::Vector3d force_noise = draw3(u, rng), moment_noise = draw3(u, rng);
  b << weight + 0.3 * force_noise, cog.cross(weight) + 0.02 * moment_noise;
  return b;
}

Eigen::VectorXd inverseWeights(const Eigen::VectorXd& shares, double wt) {
  Eigen::VectorXd w(3 * shares.size());
  for (int i = 0; i < shares.size(); ++i) w.segment<3>(3 * i) << shares[i] / wt, shares[i] / wt, shares[i];
  return w;
}

// min ½ fᵀ W f s.t. A f = b with the contacts in `off` carrying nothing: the KKT system
// [W Aᵀ; A 0] [f; −μ] = [0; b] on the loaded contacts' components, by full-pivot LU.
// Returns false when A f = b has no solution on them.
bool kkt(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& inv_w, unsigned off, Eigen::VectorXd& f) {
  const int c = static_cast<int>(A.cols());
  std::vector<int> free;
  for (int j = 0; j < c; ++j)
    if (!(off >> (j / 3) & 1u)) free.push_back(j);
  const int m = static_cast<int>(free.size());
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m + 6, m + 6);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(m + 6);
  for (int i = 0; i < m; ++i) {
    K(i, i) = 1.0 / inv_w[free[i]];
    K.block<6, 1>(m, i) = A.col(free[i]);
    K.block<1, 6>(i, m) = A.col(free[i]).transpose();
  }
  rhs.tail(6) = b;
  // A rank-deficient wrench map (too few loaded contacts) leaves K singular: least squares then.
  const Eigen::VectorXd x = K.fullPivLu().solve(rhs);
  f = Eigen::VectorXd::Zero(c);
  for (int i = 0; i < m; ++i) f[free[i]] = x[i];
  return (A * f - b).norm() <= 1e-9 * b.norm();
}

bool pushing(const Eigen::VectorXd& f) {
  for (int i = 2; i < f.size(); i += 3)
    if (f[i] < -1e-12) return false;
  return true;
}

double cost(const Eigen::VectorXd& f, const Eigen::VectorXd& inv_w) {
  double c = 0;
  for (int i = 0; i < f.size(); ++i)
    if (f[i] != 0.0) c += f[i] * f[i] / inv_w[i];
  return c;
}

// The COG anywhere inside the feet's polygon: the distribution equals the KKT solution when that
// pushes, and carries the wrench exactly (1e-9 of ‖b‖ ≈ 25 N: round-off of 6 × 6 Cholesky is
// ~1e-14, the 1e-12 regularization shifts f by ~1e-12 relative).
TEST(ContactForceDistribution, EqualsTheWeightedLeastNormKktSolution) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), share(0.2, 1.0);
  ContactForceDistribution solver(4);
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int k = 3 + trial % 2;
    const auto p = feet(k, rng);
    const Eigen::MatrixXd A = wrenchMap(p);
    const Eigen::VectorXd b = wrench(0.03 * u(rng), 0.02 * u(rng), rng);
    Eigen::VectorXd shares(k);
    for (int i = 0; i < k; ++i) shares[i] = share(rng);
    Eigen::VectorXd expected;
    ASSERT_TRUE(kkt(A, b, inverseWeights(shares, solver.tangentialWeight()), 0u, expected));
    const Eigen::VectorXd f = solver.solve(A, b, shares);
    if (!pushing(expected)) continue;  // the clamping path: the next test
    ++compared;
    EXPECT_LE((A * f - b).norm(), 1e-9 * b.norm());
    EXPECT_LE(solver.residual(), 1e-9 * b.norm());
    EXPECT_EQ(solver.clampedCount(), 0);
    EXPECT_LE((f - expected).norm(), 1e-9 * expected.norm()) << "trial " << trial;
  }
  EXPECT_GE(compared, 100) << "at least half of these stances push without clamping";
}

// Wrenches that the least-norm solution can only carry by pulling on some foot (the COG far
// towards one edge, a foot's share small): whenever some set of unloaded feet leaves a pushing
// exact solution (brute force over all 2^k subsets), the solver's forces push and carry b.
TEST(ContactForceDistribution, PushesWheneverAPushingDistributionExists) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), share(0.05, 1.0);
  ContactForceDistribution solver(4);
  int clamped = 0, feasible = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int k = 3 + trial % 2;
    const auto p = feet(k, rng);
    const Eigen::MatrixXd A = wrenchMap(p);
    const Eigen::VectorXd b = wrench(0.12 * u(rng), 0.09 * u(rng), rng);
    Eigen::VectorXd shares(k);
    for (int i = 0; i < k; ++i) shares[i] = share(rng);
    const Eigen::VectorXd inv_w = inverseWeights(shares, solver.tangentialWeight());
    bool exists = false;
    double best = std::numeric_limits<double>::infinity();
    for (unsigned off = 0; off < (1u << k); ++off) {
      Eigen::VectorXd f;
      if (kkt(A, b, inv_w, off, f) && pushing(f)) {
        exists = true;
        best = std::min(best, cost(f, inv_w));
      }
    }
    const Eigen::VectorXd f = solver.solve(A, b, shares);
    if (!exists) continue;
    ++feasible;
    clamped += solver.clampedCount() > 0;
    EXPECT_TRUE(pushing(f)) << "trial " << trial;
    EXPECT_LE((A * f - b).norm(), 1e-9 * b.norm()) << "trial " << trial;
    // Not worse than the cheapest pushing subset by more than round-off: the greedy active set
    // finds the optimum here.
    EXPECT_LE(cost(f, inv_w), best * (1 + 1e-9)) << "trial " << trial;
  }
  EXPECT_GT(feasible, 100);
  EXPECT_GT(clamped, 10) << "the clamping path was exercised";
}

// A share of 0 takes the contact out of the load entirely (the ramped touch-down's first tick).
TEST(ContactForceDistribution, ZeroShareCarriesNothing) {
  std::mt19937 rng(2);
  ContactForceDistribution solver(4);
  const auto p = feet(4, rng);
  const Eigen::MatrixXd A = wrenchMap(p);
  // COG at the centroid of feet 0–2: inside their triangle.
  const Eigen::Vector3d c = (p[0] + p[1] + p[2]) / 3.0;
  const Eigen::VectorXd b = wrench(c.x(), c.y(), rng);
  const Eigen::Vector4d shares(1.0, 1.0, 1.0, 0.0);
  const Eigen::VectorXd f = solver.solve(A, b, shares);
  EXPECT_EQ(f.segment<3>(9).norm(), 0.0);
  EXPECT_LE((A * f - b).norm(), 1e-9 * b.norm());
  EXPECT_TRUE(pushing(f));
}

// The tangential weight keeps the forces near the cone axis. For minimizers f_1, f_2 of
// w T(f) + N(f) over the same feasible set (T = Σ‖f_xy‖², N = Σ f_z²) at weights w_1 < w_2,
// adding w_1 T_1 + N_1 ≤ w_1 T_2 + N_2 and w_2 T_2 + N_2 ≤ w_2 T_1 + N_1 gives
// (w_2 − w_1)(T_2 − T_1) ≤ 0: the total tangential load cannot grow with w_t. Checked on random
// standing wrenches, with the largest ‖f_xy‖ / f_z at w_t = 10 well inside μ = 0.5.
TEST(ContactForceDistribution, TangentialWeightNarrowsTheForces) {
  std::mt19937 rng(8);
  const Eigen::Vector4d shares = Eigen::Vector4d::Ones();
  int narrowed = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const auto p = feet(4, rng);
    const Eigen::MatrixXd A = wrenchMap(p);
    const Eigen::VectorXd b = wrench(0.01, -0.01, rng);
    auto solve = [&](double wt) {
      ContactForceDistribution solver(4);
      solver.setTangentialWeight(wt);
      return Eigen::VectorXd(solver.solve(A, b, shares));
    };
    auto tangential = [](const Eigen::VectorXd& f) {
      double t = 0;
      for (int i = 0; i < 4; ++i) t += f.segment<2>(3 * i).squaredNorm();
      return t;
    };
    const Eigen::VectorXd f1 = solve(1.0), f10 = solve(10.0);
    ASSERT_TRUE(pushing(f1) && pushing(f10)) << "trial " << trial;
    EXPECT_LE(tangential(f10), tangential(f1) * (1 + 1e-9)) << "trial " << trial;
    if (tangential(f10) < 0.99 * tangential(f1)) ++narrowed;
    double worst = 0;
    for (int i = 0; i < 4; ++i) worst = std::max(worst, f10.segment<2>(3 * i).norm() / f10[3 * i + 2]);
    EXPECT_LT(worst, 0.5) << "trial " << trial;
  }
  EXPECT_GT(narrowed, 25) << "the weight made a difference in most trials";
}

TEST(ContactForceDistribution, AllocatesNothingAcrossContactChanges) {
  std::mt19937 rng(4);
  ContactForceDistribution solver(4);
  const auto p4 = feet(4, rng);
  const Eigen::MatrixXd A4 = wrenchMap(p4), A3 = A4.leftCols(9), A2 = A4.leftCols(6);
  const Eigen::VectorXd b = wrench(0.11, 0.08, rng);  // far out: the clamping path too
  const Eigen::Vector4d shares(1.0, 0.3, 0.0, 1.0);
  double sum = 0;
  testing::AllocationScope scope;
  for (const Eigen::MatrixXd* A : {&A4, &A3, &A4, &A2, &A4}) sum += solver.solve(*A, b, shares).sum();
  EXPECT_EQ(scope.count(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST(ContactForceDistribution, BadInputIsRejectedWithOneLine) {
  EXPECT_THROW(ContactForceDistribution(-1), InvalidArgument);
  ContactForceDistribution solver(2);
  EXPECT_THROW(solver.setTangentialWeight(0.5), InvalidArgument);
  EXPECT_THROW(solver.setTangentialWeight(std::nan("")), InvalidArgument);
  const Eigen::MatrixXd A = Eigen::MatrixXd::Identity(6, 6);
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(6);
  EXPECT_THROW(solver.solve(Eigen::MatrixXd::Identity(6, 9), b, Eigen::Vector3d::Ones()), InvalidArgument);
  EXPECT_THROW(solver.solve(A, b, Eigen::Vector2d(1.0, 1.5)), InvalidArgument);
  EXPECT_THROW(solver.solve(A, b, Eigen::Vector2d(1.0, -0.1)), InvalidArgument);
  EXPECT_THROW(solver.solve(A, Eigen::VectorXd::Ones(5), Eigen::Vector2d::Ones()), InvalidArgument);
  EXPECT_NO_THROW(solver.solve(A, b, Eigen::Vector2d::Ones()));
}

}  // namespace
}  // namespace legik
