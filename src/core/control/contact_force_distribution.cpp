#include "legik/control/contact_force_distribution.hpp"

#include <Eigen/Geometry>  // cross
#include <algorithm>
#include <cmath>
#include <string>

#include "legik/error.hpp"

namespace legik {

namespace {

// The pyramid's tangents at a contact of unit normal n: t₁ the world x (else y) axis made
// orthogonal to n, t₂ = n × t₁. For n = z: x and y.
void tangents(const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  t1 = Eigen::Vector3d::UnitX() - n.x() * n;
  if (t1.norm() < 0.1) t1 = Eigen::Vector3d::UnitY() - n.y() * n;
  t1.normalize();
  t2 = n.cross(t1);
}

int checkedContacts(int max_contacts) {
  if (max_contacts < 0)
    throw InvalidArgument("ContactForceDistribution: max contacts must be >= 0, got " + std::to_string(max_contacts));
  return max_contacts;
}

}  // namespace

const char* toString(ForceCone cone) { return cone == ForceCone::Pyramid ? "pyramid" : "weighted"; }

ContactForceDistribution::ContactForceDistribution(int max_contacts)
    : max_contacts_(checkedContacts(max_contacts)),
      qp_(std::max(3 * max_contacts, 1), 6, 5 * max_contacts) {
  const int K = max_contacts;
  z_normals_ = Eigen::MatrixXd::Zero(3, K);
  z_normals_.row(2).setOnes();
  hessian_ = Eigen::MatrixXd::Zero(3 * K, 3 * K);
  loaded_A_ = Eigen::MatrixXd::Zero(6, 3 * K);
  cone_rows_ = Eigen::MatrixXd::Zero(5 * K, 3 * K);
  gradient_ = Eigen::VectorXd::Zero(3 * K);
  cone_bounds_ = Eigen::VectorXd::Zero(5 * K);
  loaded_ = Eigen::VectorXi::Zero(K);
  inverse_weights_ = Eigen::VectorXd::Zero(3 * max_contacts);
  forces_ = Eigen::VectorXd::Zero(3 * max_contacts);
  weighted_ = Eigen::MatrixXd::Zero(6, 3 * max_contacts);
}

void ContactForceDistribution::setTangentialWeight(double weight) {
  if (!std::isfinite(weight) || weight < 1.0)
    throw InvalidArgument("ContactForceDistribution: tangential weight must be finite and >= 1, got " +
                          std::to_string(weight));
  tangential_weight_ = weight;
}

void ContactForceDistribution::setFriction(double mu) {
  if (!std::isfinite(mu) || mu < 0.0)
    throw InvalidArgument("ContactForceDistribution: friction must be finite and >= 0, got " + std::to_string(mu));
  mu_ = mu;
}

void ContactForceDistribution::setMinimumNormalForce(double f_min) {
  if (!std::isfinite(f_min) || f_min < 0.0)
    throw InvalidArgument("ContactForceDistribution: minimum normal force must be finite and >= 0, got " +
                          std::to_string(f_min));
  f_min_ = f_min;
}

Eigen::VectorBlock<const Eigen::VectorXd> ContactForceDistribution::solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                                          const Eigen::Ref<const Eigen::VectorXd>& b,
                                                                          const Eigen::Ref<const Eigen::VectorXd>& shares) {
  return solve(A, b, shares, z_normals_.leftCols(std::min<Eigen::Index>(A.cols() / 3, max_contacts_)));
}

Eigen::VectorBlock<const Eigen::VectorXd> ContactForceDistribution::solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                                          const Eigen::Ref<const Eigen::VectorXd>& b,
                                                                          const Eigen::Ref<const Eigen::VectorXd>& shares,
                                                                          const Eigen::Ref<const Eigen::MatrixXd>& normals) {
  const int c = static_cast<int>(A.cols()), k = c / 3;
  if (A.rows() != 6 || c % 3 != 0 || k > max_contacts_ || b.size() != 6 || shares.size() < k)
    throw InvalidArgument("ContactForceDistribution::solve: A is " + std::to_string(A.rows()) + "x" +
                          std::to_string(A.cols()) + " (expected 6 x 3k, k <= " + std::to_string(max_contacts_) +
                          "), b has " + std::to_string(b.size()) + " entries (expected 6), " +
                          std::to_string(shares.size()) + " shares");
  for (int i = 0; i < k; ++i)
    if (!(shares[i] >= 0.0 && shares[i] <= 1.0))
      throw InvalidArgument("ContactForceDistribution::solve: share of contact " + std::to_string(i) +
                            " must be in [0, 1], got " + std::to_string(shares[i]));
  if (normals.rows() != 3 || normals.cols() != k)
    throw InvalidArgument("ContactForceDistribution::solve: normals are " + std::to_string(normals.rows()) + "x" +
                          std::to_string(normals.cols()) + " (expected 3 x " + std::to_string(k) + ")");
  for (int i = 0; i < k; ++i)
    if (!(std::abs(normals.col(i).norm() - 1.0) <= 1e-6))
      throw InvalidArgument("ContactForceDistribution::solve: normal of contact " + std::to_string(i) +
                            " must have unit length, got " + std::to_string(normals.col(i).norm()));

  cone_fallback_ = false;
  auto f = forces_.head(c);
  if (cone_ == ForceCone::Pyramid) {
    solvePyramid(A, b, shares, normals);
    // A contact at its pyramid's apex holds round-off (±1e-15 N), not a force: set it to 0, so
    // that it neither pulls nor leaves its cone (‖b‖ in the scale: a relaxed wrench that no
    // pushing force helps, e.g. a base accelerating down faster than gravity, leaves f ≈ 0).
    const double negligible = 1e-9 * (f.norm() + b.norm());
    for (int i = 0; i < k; ++i)
      if (f.segment<3>(3 * i).norm() <= negligible) f.segment<3>(3 * i).setZero();
  } else {
    solveWeighted(A, b, shares);
  }
  wrench_error_.noalias() = A * f;
  wrench_error_ -= b;
  residual_ = wrench_error_.norm();
  cone_usage_ = 0.0;
  for (int i = 0; i < k; ++i) {
    const Eigen::Vector3d fi = f.segment<3>(3 * i), n = normals.col(i);
    if (fi.norm() <= 1e-9 * f.norm()) continue;
    const double fn = fi.dot(n), ft = (fi - fn * n).norm();
    const double usage = ft == 0.0 ? (fn >= 0.0 ? 0.0 : 1e9) : (fn > 0.0 && mu_ > 0.0 ? ft / (mu_ * fn) : 1e9);
    cone_usage_ = std::max(cone_usage_, std::min(usage, 1e9));
  }
  return static_cast<const Eigen::VectorXd&>(forces_).head(c);
}

void ContactForceDistribution::solveWeighted(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                             const Eigen::Ref<const Eigen::VectorXd>& b,
                                             const Eigen::Ref<const Eigen::VectorXd>& shares) {
  const int c = static_cast<int>(A.cols()), k = c / 3;
  // W⁻¹ = diag(s_i / w_t, s_i / w_t, s_i) per contact.
  for (int i = 0; i < k; ++i) {
    inverse_weights_[3 * i] = inverse_weights_[3 * i + 1] = shares[i] / tangential_weight_;
    inverse_weights_[3 * i + 2] = shares[i];
  }
  auto f = forces_.head(c);
  auto invW = inverse_weights_.head(c);
  auto AW = weighted_.leftCols(c);
  clamped_ = 0;
  for (int pass = 0; pass <= k; ++pass) {
    // f = W⁻¹ Aᵀ (A W⁻¹ Aᵀ)⁻¹ b: the stationary point of ½ fᵀ W f − μᵀ(A f − b) on the free
    // components (a fixed one has W⁻¹ = 0, so it stays 0).
    AW = A * invW.asDiagonal();
    gram_ = AW.lazyProduct(A.transpose());  // coefficient-wise: GEMM's blocking would allocate
    gram_.diagonal().array() += 1e-12 * gram_.trace() + 1e-300;
    llt_.compute(gram_);
    multipliers_ = llt_.solve(b);
    f.noalias() = AW.transpose() * multipliers_;
    int worst = -1;
    double most_negative = 0.0;
    for (int i = 0; i < k; ++i)
      if (f[3 * i + 2] < most_negative) {
        most_negative = f[3 * i + 2];
        worst = i;
      }
    if (worst < 0) break;
    // A contact that cannot push carries nothing (the normal fixed at 0 takes friction with it).
    inverse_weights_.segment<3>(3 * worst).setZero();
    ++clamped_;
  }
}

void ContactForceDistribution::solvePyramid(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                            const Eigen::Ref<const Eigen::VectorXd>& b,
                                            const Eigen::Ref<const Eigen::VectorXd>& shares,
                                            const Eigen::Ref<const Eigen::MatrixXd>& normals) {
  const int c = static_cast<int>(A.cols()), k = c / 3;
  clamped_ = 0;
  forces_.head(c).setZero();
  int loaded = 0;
  for (int i = 0; i < k; ++i)
    if (shares[i] > 0.0) loaded_[loaded++] = i;
  qp_status_ = QpStatus::Optimal;
  if (loaded == 0) return;
  const int m = 3 * loaded;
  auto H = hessian_.topLeftCorner(m, m);
  auto Al = loaded_A_.leftCols(m);
  auto G = cone_rows_.topLeftCorner(5 * loaded, m);
  auto h = cone_bounds_.head(5 * loaded);
  H.setZero();
  G.setZero();
  h.setZero();
  // The inscribed pyramid's half-width per tangent, shrunk by 1e-12 so that a force on its edge
  // (‖f_t‖ = μ f_n) stays inside the exact cone through round-off.
  const double mu = mu_ / std::sqrt(2.0) * (1.0 - 1e-12);
  double max_weight = 0.0;
  for (int j = 0; j < loaded; ++j) {
    const int i = loaded_[j];
    const Eigen::Vector3d n = normals.col(i);
    Eigen::Vector3d t1, t2;
    tangents(n, t1, t2);
    // W_i = (1/s_i) (w_t (I − n nᵀ) + n nᵀ).
    const Eigen::Matrix3d nn = n * n.transpose();
    H.block<3, 3>(3 * j, 3 * j) =
        (tangential_weight_ * (Eigen::Matrix3d::Identity() - nn) + nn) / shares[i];
    max_weight = std::max(max_weight, std::max(tangential_weight_, 1.0) / shares[i]);
    Al.middleCols<3>(3 * j) = A.middleCols<3>(3 * i);
    G.block<1, 3>(5 * j, 3 * j) = n.transpose();
    h[5 * j] = f_min_;
    G.block<1, 3>(5 * j + 1, 3 * j) = (mu * n - t1).transpose();
    G.block<1, 3>(5 * j + 2, 3 * j) = (mu * n + t1).transpose();
    G.block<1, 3>(5 * j + 3, 3 * j) = (mu * n - t2).transpose();
    G.block<1, 3>(5 * j + 4, 3 * j) = (mu * n + t2).transpose();
  }
  auto g = gradient_.head(m);
  g.setZero();
  // Three loaded contacts or more: A has full rank, hold A f = b exactly if the cones allow.
  if (loaded >= 3) {
    qp_status_ = qp_.solve(H, g, Al, b, G, h);
    if (qp_status_ == QpStatus::Optimal) {
      for (int j = 0; j < loaded; ++j) forces_.segment<3>(3 * loaded_[j]) = qp_.x().segment<3>(3 * j);
      clampIntoPyramids(normals, mu, loaded);
      return;
    }
    cone_fallback_ = true;
  }
  // Relaxed: min ½ fᵀ W f + ½ ρ ‖A f − b‖² within the cones (H += ρ AᵀA, g = −ρ Aᵀ b).
  const double rho = 1e6 * max_weight;
  H.noalias() += rho * Al.transpose().lazyProduct(Al);
  g.noalias() = -rho * Al.transpose() * b;
  qp_status_ = qp_.solve(H, g, loaded_A_.topRows(0).leftCols(m), cone_bounds_.head(0), G, h);
  if (qp_status_ != QpStatus::Optimal) {  // the iteration cap: today's distribution rather than none
    solveWeighted(A, b, shares);
    return;
  }
  for (int j = 0; j < loaded; ++j) forces_.segment<3>(3 * loaded_[j]) = qp_.x().segment<3>(3 * j);
  clampIntoPyramids(normals, mu, loaded);
}

void ContactForceDistribution::clampIntoPyramids(const Eigen::Ref<const Eigen::MatrixXd>& normals, double mu,
                                                 int loaded) {
  // The QP holds its rows to 1e-10 of the forces' scale: clamp each loaded force's components
  // into its pyramid exactly (a change of that order), so the cone check never sees round-off.
  for (int j = 0; j < loaded; ++j) {
    const int i = loaded_[j];
    const Eigen::Vector3d n = normals.col(i);
    Eigen::Vector3d t1, t2;
    tangents(n, t1, t2);
    auto fi = forces_.segment<3>(3 * i);
    const double fn = std::max(fi.dot(n), f_min_);
    const double a = std::clamp(fi.dot(t1), -mu * fn, mu * fn), c = std::clamp(fi.dot(t2), -mu * fn, mu * fn);
    fi = fn * n + a * t1 + c * t2;
  }
}

}  // namespace legik
