// ForceCone::Pyramid: the base wrench distributed with the friction pyramids as hard constraints,
// against a brute force over active sets of the pyramid rows (each subset's KKT system solved by
// full-pivot LU, the feasible one of least cost kept), written here from the documented
// formulation and independent of DenseQp; and the relaxed fallback against the same brute force
// of the penalized problem.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "legik/control/contact_force_distribution.hpp"
#include "legik/error.hpp"
#include "support/allocation_counter.hpp"
#include "support/contact_wrench.hpp"

namespace legik {
namespace {

using testing::skew;
using testing::wrenchMap;

std::vector<Eigen::Vector3d> feet(int k, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  const Eigen::Vector3d corners[4] = {{0.1, 0.07, -0.14}, {0.1, -0.07, -0.14}, {-0.1, 0.07, -0.14}, {-0.1, -0.07, -0.14}};
  std::vector<Eigen::Vector3d> p;
  for (int i = 0; i < k; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    p.push_back(corners[i] + Eigen::Vector3d(x, y, 0.2 * z));
  }
  return p;
}

// Weight 2.5 kg·g at a COG (x, y) plus a horizontal push (fx, fy) and a small moment.
Eigen::VectorXd wrench(double x, double y, double fx, double fy, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d weight(0, 0, 2.5 * 9.81), cog(x, y, 0.0);
  Eigen::VectorXd b(6);
  const double mx = u(rng), my = u(rng), mz = u(rng);
  b << Eigen::Vector3d(fx, fy, 0) + weight, cog.cross(weight) + 0.05 * Eigen::Vector3d(mx, my, mz);
  return b;
}

// A problem in square-root form: min ½ ‖M x − c‖² s.t. E x = e, C x ≥ d (M of full column rank,
// so H = MᵀM is positive definite); the oracle works on M, never on H (whose conditioning,
// with the relaxed problem's ρ, would swamp a KKT solve).
struct Qp {
  Eigen::MatrixXd M, E, C;
  Eigen::VectorXd c, e, d;
};

// The documented problem over the loaded contacts (shares > 0), in the oracle's own code:
// W_i = (w_t (I − n nᵀ) + n nᵀ) / s_i, so M_i = W_i^½ = (√w_t (I − n nᵀ) + n nᵀ) / √s_i; rows
// n·f ≥ 0, (μ/√2) n·f ∓ t_j·f ≥ 0 with t₁ = x made orthogonal to n, t₂ = n × t₁.
Qp pyramidProblem(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& shares,
                  const Eigen::MatrixXd& normals, double mu, double wt, std::vector<int>& loaded) {
  loaded.clear();
  for (int i = 0; i < shares.size(); ++i)
    if (shares[i] > 0) loaded.push_back(i);
  const int L = static_cast<int>(loaded.size()), m = 3 * L;
  Qp p;
  p.M = Eigen::MatrixXd::Zero(m, m);
  p.c = Eigen::VectorXd::Zero(m);
  p.E = Eigen::MatrixXd(6, m);
  p.e = b;
  p.C = Eigen::MatrixXd::Zero(5 * L, m);
  p.d = Eigen::VectorXd::Zero(5 * L);
  for (int j = 0; j < L; ++j) {
    const int i = loaded[j];
    const Eigen::Vector3d n = normals.col(i);
    const Eigen::Vector3d t1 = (Eigen::Vector3d::UnitX() - n.x() * n).normalized(), t2 = n.cross(t1);
    p.M.block<3, 3>(3 * j, 3 * j) =
        (std::sqrt(wt) * (Eigen::Matrix3d::Identity() - n * n.transpose()) + n * n.transpose()) / std::sqrt(shares[i]);
    p.E.middleCols<3>(3 * j) = A.middleCols<3>(3 * i);
    const double a = mu / std::sqrt(2.0);
    p.C.block<1, 3>(5 * j, 3 * j) = n.transpose();
    p.C.block<1, 3>(5 * j + 1, 3 * j) = (a * n - t1).transpose();
    p.C.block<1, 3>(5 * j + 2, 3 * j) = (a * n + t1).transpose();
    p.C.block<1, 3>(5 * j + 3, 3 * j) = (a * n - t2).transpose();
    p.C.block<1, 3>(5 * j + 4, 3 * j) = (a * n + t2).transpose();
  }
  return p;
}

// Every subset S of at most n − m_e inequality rows held with equality (N = [E; C_S] of full row
// rank): x = x₀ + Z y with x₀ = N⁺ rhs and Z N's null space (SVD), y the least-squares solution
// of M Z y = c − M x₀ (QR); the feasible one of least cost. False when none is feasible.
bool bruteForce(const Qp& p, Eigen::VectorXd& best_x) {
  const int n = static_cast<int>(p.M.cols()), me = static_cast<int>(p.E.rows()), mi = static_cast<int>(p.C.rows());
  double best = std::numeric_limits<double>::infinity();
  std::vector<int> set;
  auto evaluate = [&]() {
    const int m = me + static_cast<int>(set.size());
    Eigen::MatrixXd N(m, n);
    Eigen::VectorXd rhs(m);
    N.topRows(me) = p.E;
    rhs.head(me) = p.e;
    for (size_t s = 0; s < set.size(); ++s) {
      N.row(me + s) = p.C.row(set[s]);
      rhs[me + s] = p.d[set[s]];
    }
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    Eigen::MatrixXd Z = Eigen::MatrixXd::Identity(n, n);
    if (m > 0) {
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(N, Eigen::ComputeFullV | Eigen::ComputeThinU);
      const Eigen::VectorXd sv = svd.singularValues();
      if (sv[m - 1] <= 1e-10 * sv[0]) return;  // dependent rows
      x = svd.solve(rhs);
      Z = svd.matrixV().rightCols(n - m);
    }
    if (n > m) x += Z * (p.M * Z).colPivHouseholderQr().solve(p.c - p.M * x);
    const double scale = 1.0 + x.norm() + p.e.norm() + p.d.norm();
    if (me > 0 && (p.E * x - p.e).norm() > 1e-9 * scale) return;
    if (mi > 0 && (p.C * x - p.d).minCoeff() < -1e-9 * scale) return;
    const double cost = (p.M * x - p.c).squaredNorm();
    if (cost < best) {
      best = cost;
      best_x = x;
    }
  };
  auto recurse = [&](auto&& self, int from) -> void {
    evaluate();
    if (static_cast<int>(set.size()) >= n - me) return;
    for (int j = from; j < mi; ++j) {
      set.push_back(j);
      self(self, j + 1);
      set.pop_back();
    }
  };
  recurse(recurse, 0);
  return best < std::numeric_limits<double>::infinity();
}

Eigen::VectorXd gather(const Eigen::VectorXd& f, const std::vector<int>& loaded) {
  Eigen::VectorXd x(3 * loaded.size());
  for (size_t j = 0; j < loaded.size(); ++j) x.segment<3>(3 * j) = f.segment<3>(3 * loaded[j]);
  return x;
}

// Three contacts, stances from centred to the polygon's edge and pushes from none to beyond what
// μ = 0.6 carries: wherever the pyramids can carry b, the forces equal the brute-force optimum
// and lie inside the exact cones; where they cannot, the oracle agrees there is no such force.
TEST(FrictionPyramid, EqualsTheBruteForceOptimum) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1), share(0.3, 1.0);
  const double mu = 0.6;
  ContactForceDistribution solver(3);
  solver.setCone(ForceCone::Pyramid);
  solver.setFriction(mu);
  int exact = 0, active = 0, relaxed = 0;
  for (int trial = 0; trial < 150; ++trial) {
    const auto p = feet(3, rng);
    const Eigen::MatrixXd A = wrenchMap(p);
    const double push = trial % 3 == 0 ? 0.0 : 14.0 * u(rng);
    // One draw per declarator, in order: arguments of one call are evaluated in an order the
    // compiler picks (g++ and clang++ drew different stances here).
    const double cx = 0.04 * u(rng), cy = 0.03 * u(rng), side = 0.6 * push * u(rng);
    const Eigen::VectorXd b = wrench(cx, cy, push, side, rng);
    Eigen::VectorXd shares(3);
    for (int i = 0; i < 3; ++i) shares[i] = share(rng);
    const Eigen::MatrixXd normals = Eigen::Vector3d::UnitZ().replicate(1, 3);
    std::vector<int> loaded;
    const Qp qp = pyramidProblem(A, b, shares, normals, mu, solver.tangentialWeight(), loaded);
    Eigen::VectorXd expected;
    const bool feasible = bruteForce(qp, expected);
    const Eigen::VectorXd f = solver.solve(A, b, shares);
    EXPECT_LE(solver.coneUsage(), 1.0) << "trial " << trial;  // strictly: the pyramid is shrunk by 1e-12
    ASSERT_EQ(!solver.coneFallback(), feasible) << "trial " << trial;
    if (!feasible) {
      ++relaxed;
      continue;
    }
    ++exact;
    EXPECT_LE((A * f - b).norm(), 1e-9 * b.norm()) << "trial " << trial;
    EXPECT_LE((f - expected).norm(), 1e-8 * expected.norm()) << "trial " << trial;
    active += (qp.C * f - qp.d).minCoeff() < 1e-9 * b.norm();  // some cone face holds the optimum
  }
  // Coverage guards (each trial's check is above): the pushes straddle what the cones carry, so a
  // good share of the trials (a quarter at least) are compared exactly and as many relaxed.
  EXPECT_GE(exact, 150 / 4);
  EXPECT_GE(active, 10) << "the cones bound the optimum in a good share of the feasible trials";
  EXPECT_GE(relaxed, 150 / 4) << "the fallback path was exercised";
}

// Tilted normals (terrain): the same brute force with those normals; the forces stay inside
// each tilted cone.
TEST(FrictionPyramid, TiltedNormals) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1);
  const double mu = 0.8;
  ContactForceDistribution solver(3);
  solver.setCone(ForceCone::Pyramid);
  solver.setFriction(mu);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto p = feet(3, rng);
    const Eigen::MatrixXd A = wrenchMap(p);
    const double cx = 0.03 * u(rng), cy = 0.02 * u(rng), fx = 6.0 * u(rng), fy = 6.0 * u(rng);  // in this order
    const Eigen::VectorXd b = wrench(cx, cy, fx, fy, rng);
    Eigen::MatrixXd normals(3, 3);
    for (int i = 0; i < 3; ++i) {
      const double x = u(rng), y = u(rng);
      normals.col(i) = Eigen::Vector3d(0.3 * x, 0.3 * y, 1.0).normalized();
    }
    const Eigen::VectorXd shares = Eigen::Vector3d::Ones();
    std::vector<int> loaded;
    const Qp qp = pyramidProblem(A, b, shares, normals, mu, solver.tangentialWeight(), loaded);
    Eigen::VectorXd expected;
    const bool feasible = bruteForce(qp, expected);
    const Eigen::VectorXd f = solver.solve(A, b, shares, normals);
    ASSERT_EQ(!solver.coneFallback(), feasible) << "trial " << trial;
    if (!feasible) continue;
    ++compared;
    EXPECT_LE((f - expected).norm(), 1e-8 * expected.norm()) << "trial " << trial;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d fi = f.segment<3>(3 * i), n = normals.col(i);
      EXPECT_LE((fi - fi.dot(n) * n).norm(), mu * fi.dot(n) + 1e-9) << "trial " << trial;
    }
  }
  EXPECT_GE(compared, 60 / 4);  // a coverage guard: a quarter of the trials compared at least
}

// A push no cone can carry, two loaded contacts (rank 5), and a share of 0: the relaxed problem
// min ½ fᵀWf + ½ρ‖Af − b‖² within the cones, against its own brute force (no equalities).
TEST(FrictionPyramid, RelaxedWhenTheConesCannotCarryTheWrench) {
  std::mt19937 rng(23);
  const double mu = 0.5;
  ContactForceDistribution solver(4);
  solver.setCone(ForceCone::Pyramid);
  solver.setFriction(mu);
  const auto p = feet(4, rng);
  const Eigen::MatrixXd A = wrenchMap(p);
  struct Case {
    Eigen::Vector4d shares;
    double push;
    bool fallback;
  };
  for (const Case& c : {Case{{1, 1, 1, 0}, 20.0, true}, Case{{1, 0, 0, 1}, 2.0, false},
                        Case{{0.5, 1, 0.2, 0}, 15.0, true}}) {
    const Eigen::VectorXd b = wrench(0.0, 0.0, c.push, 0.0, rng);
    std::vector<int> loaded;
    Qp qp = pyramidProblem(A, b, c.shares, Eigen::Vector3d::UnitZ().replicate(1, 4), mu, solver.tangentialWeight(),
                           loaded);
    double max_weight = 0;
    for (int i : loaded) max_weight = std::max(max_weight, solver.tangentialWeight() / c.shares[i]);
    const double rho = 1e6 * max_weight;
    // ½ fᵀWf + ½ρ‖Af − b‖² = ½ ‖[W^½; √ρ A] f − [0; √ρ b]‖².
    const int m = static_cast<int>(qp.M.cols());
    Qp relaxed;
    relaxed.M.resize(m + 6, m);
    relaxed.M << qp.M, std::sqrt(rho) * qp.E;
    relaxed.c.resize(m + 6);
    relaxed.c << Eigen::VectorXd::Zero(m), std::sqrt(rho) * b;
    relaxed.E.resize(0, m);
    relaxed.e.resize(0);
    relaxed.C = qp.C;
    relaxed.d = qp.d;
    Eigen::VectorXd expected;
    ASSERT_TRUE(bruteForce(relaxed, expected));
    const Eigen::VectorXd f = solver.solve(A, b, c.shares);
    EXPECT_EQ(solver.coneFallback(), c.fallback);
    EXPECT_EQ(solver.qpStatus(), QpStatus::Optimal);
    EXPECT_LE((gather(f, loaded) - expected).norm(), 1e-7 * expected.norm());
    EXPECT_LE(solver.coneUsage(), 1.0);
    EXPECT_GT(solver.residual(), 1e-3) << "the wrench is not carried, and the residual says so";
    for (int i = 0; i < 4; ++i) EXPECT_GE(f[3 * i + 2], 0.0) << "an apex's round-off is snapped to 0, never pulls";
    for (int i = 0; i < 4; ++i)
      if (c.shares[i] == 0) {
        EXPECT_EQ(f.segment<3>(3 * i).norm(), 0.0);
      }
  }
}

// A wrench pulling the base down harder than gravity: no pushing force helps, the relaxed
// optimum is f = 0 (every contact at its apex), exactly 0 rather than round-off.
TEST(FrictionPyramid, AWrenchOnlyPullingCanCarryGivesExactlyNoForce) {
  std::mt19937 rng(37);
  ContactForceDistribution solver(4);
  solver.setCone(ForceCone::Pyramid);
  solver.setFriction(0.7);
  const Eigen::MatrixXd A = wrenchMap(feet(4, rng));
  Eigen::VectorXd b(6);
  b << 1.0, -0.5, -5.0, 0.1, 0.2, 0.0;
  const Eigen::VectorXd f = solver.solve(A, b, Eigen::Vector4d(1, 1, 0.5, 1));
  EXPECT_TRUE(solver.coneFallback());
  EXPECT_EQ(f.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(solver.coneUsage(), 0.0);
  EXPECT_NEAR(solver.residual(), b.norm(), 1e-12);
}

// The default is today's distribution: a Pyramid solver set back to Weighted gives its numbers
// bit for bit, and the cone usage is reported for both.
TEST(FrictionPyramid, WeightedIsTheDefaultAndUnchanged) {
  std::mt19937 rng(29);
  ContactForceDistribution a(4), b(4);
  EXPECT_EQ(a.cone(), ForceCone::Weighted);
  b.setCone(ForceCone::Pyramid);
  b.setCone(ForceCone::Weighted);
  const auto p = feet(4, rng);
  const Eigen::MatrixXd A = wrenchMap(p);
  const Eigen::VectorXd w = wrench(0.01, 0.0, 3.0, 1.0, rng);
  const Eigen::Vector4d shares(1, 0.7, 1, 0.4);
  const Eigen::VectorXd fa = a.solve(A, w, shares), fb = b.solve(A, w, shares);
  EXPECT_EQ((fa - fb).cwiseAbs().maxCoeff(), 0.0);
  double usage = 0;
  for (int i = 0; i < 4; ++i) usage = std::max(usage, fa.segment<2>(3 * i).norm() / fa[3 * i + 2]);
  EXPECT_NEAR(a.coneUsage(), usage, 1e-14);
  EXPECT_FALSE(a.coneFallback());
}

TEST(FrictionPyramid, AllocatesNothingAndRejectsBadInput) {
  std::mt19937 rng(31);
  ContactForceDistribution solver(4);
  solver.setCone(ForceCone::Pyramid);
  solver.setFriction(0.6);
  const auto p = feet(4, rng);
  const Eigen::MatrixXd A4 = wrenchMap(p), A3 = A4.leftCols(9), A2 = A4.leftCols(6);
  const Eigen::VectorXd calm = wrench(0.0, 0.0, 1.0, 0.0, rng), hard = wrench(0.05, 0.0, 25.0, 0.0, rng);
  const Eigen::Vector4d shares(1.0, 0.3, 0.0, 1.0), all(1, 1, 1, 1);
  double sum = 0;
  int fallbacks = 0;
  {
    testing::AllocationScope scope;
    for (const Eigen::MatrixXd* A : {&A4, &A3, &A4, &A2, &A4})
      for (const Eigen::VectorXd* b : {&calm, &hard}) {
        sum += solver.solve(*A, *b, all).sum() + solver.solve(*A, *b, shares).sum();
        fallbacks += solver.coneFallback();
      }
    EXPECT_EQ(scope.count(), 0u);
  }
  EXPECT_TRUE(std::isfinite(sum));
  EXPECT_GT(fallbacks, 0);
  EXPECT_THROW(solver.setFriction(-0.1), InvalidArgument);
  EXPECT_THROW(solver.setMinimumNormalForce(std::nan("")), InvalidArgument);
  EXPECT_THROW(solver.solve(A4, calm, all, Eigen::MatrixXd::Ones(3, 4)), InvalidArgument);  // not unit
  EXPECT_THROW(solver.solve(A4, calm, all, Eigen::MatrixXd::Ones(3, 3)), InvalidArgument);
}

}  // namespace
}  // namespace legik
