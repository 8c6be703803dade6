#include "legik/qp/dense_qp.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "legik/error.hpp"

namespace legik {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A normal whose component outside the active normals' span (‖d₂‖) is below this fraction of
// ‖d‖ counts as dependent on them.
constexpr double kDependence = 1e-10;
constexpr double kFeasibility = 1e-10;

// The 2 × 2 reflection [c s; s −c] on the pair (a, b).
inline void reflect(double c, double s, double& a, double& b) {
  const double a0 = a, b0 = b;
  a = c * a0 + s * b0;
  b = s * a0 - c * b0;
}

}  // namespace

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Optimal: return "optimal";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::IterationLimit: return "iteration limit";
    case QpStatus::InvalidInput: return "invalid input";
  }
  return "?";
}

DenseQp::DenseQp(int max_variables, int max_equalities, int max_inequalities)
    : max_n_(max_variables), max_me_(max_equalities), max_mi_(max_inequalities) {
  if (max_variables < 1 || max_equalities < 0 || max_inequalities < 0)
    throw InvalidArgument("DenseQp: sizes must be >= 1 variable, >= 0 equalities, >= 0 inequalities, got " +
                          std::to_string(max_variables) + ", " + std::to_string(max_equalities) + ", " +
                          std::to_string(max_inequalities));
  iteration_limit_ = 10 * (max_n_ + max_me_ + max_mi_);
  L_ = Eigen::MatrixXd::Zero(max_n_, max_n_);
  J_ = Eigen::MatrixXd::Zero(max_n_, max_n_);
  R_ = Eigen::MatrixXd::Zero(max_n_, max_n_);
  x_ = d_ = z_ = r_ = u_ = normal_ = Eigen::VectorXd::Zero(max_n_);
  nu_ = Eigen::VectorXd::Zero(max_me_);
  lambda_ = slack_ = Eigen::VectorXd::Zero(max_mi_);
  active_ = Eigen::VectorXi::Zero(max_n_);
  is_active_ = Eigen::Matrix<bool, Eigen::Dynamic, 1>::Constant(max_mi_, false);
}

void DenseQp::setIterationLimit(int limit) {
  if (limit < 1) throw InvalidArgument("DenseQp: iteration limit must be >= 1, got " + std::to_string(limit));
  iteration_limit_ = limit;
}

void DenseQp::stepDirections(const Eigen::Ref<const Eigen::VectorXd>& normal) {
  const int n = n_, q = q_;
  auto J = J_.topLeftCorner(n, n);
  auto d = d_.head(n);
  d.noalias() = J.transpose() * normal;
  // z = J₂ d₂: the step in x that moves this constraint while keeping the active ones.
  z_.head(n).noalias() = J.rightCols(n - q) * d.tail(n - q);
  // r = R⁻¹ d₁ by back substitution.
  for (int i = q - 1; i >= 0; --i) {
    double sum = d[i];
    for (int k = i + 1; k < q; ++k) sum -= R_(i, k) * r_[k];
    r_[i] = sum / R_(i, i);
  }
}

bool DenseQp::addToActive(int id) {
  const int n = n_;
  // Rotate d's tail into its entry q (applying the same rotations to J's columns): J's first
  // q + 1 columns then span L⁻ᵀ times the active normals and this one.
  for (int j = n - 1; j > q_; --j) {
    const double h = std::hypot(d_[j - 1], d_[j]);
    if (h == 0.0) continue;
    const double c = d_[j - 1] / h, s = d_[j] / h;
    d_[j - 1] = h;
    d_[j] = 0.0;
    for (int k = 0; k < n; ++k) reflect(c, s, J_(k, j - 1), J_(k, j));
  }
  if (std::abs(d_[q_]) <= std::numeric_limits<double>::epsilon() * r_norm_) return false;
  R_.col(q_).head(q_ + 1) = d_.head(q_ + 1);
  r_norm_ = std::max(r_norm_, std::abs(d_[q_]));
  active_[q_] = id;
  ++q_;
  return true;
}

void DenseQp::dropFromActive(int pos) {
  const int n = n_;
  const int id = active_[pos];
  if (id >= me_) is_active_[id - me_] = false;
  for (int i = pos; i < q_ - 1; ++i) {
    active_[i] = active_[i + 1];
    u_[i] = u_[i + 1];
    R_.col(i).head(q_) = R_.col(i + 1).head(q_);
  }
  --q_;
  u_[q_] = 0.0;
  R_.col(q_).setZero();
  // Columns pos.. now have one entry below the diagonal: rotate them back to a triangle.
  for (int j = pos; j < q_; ++j) {
    const double h = std::hypot(R_(j, j), R_(j + 1, j));
    if (h == 0.0) continue;
    const double c = R_(j, j) / h, s = R_(j + 1, j) / h;
    R_(j, j) = h;
    R_(j + 1, j) = 0.0;
    for (int k = j + 1; k < q_; ++k) reflect(c, s, R_(j, k), R_(j + 1, k));
    for (int k = 0; k < n; ++k) reflect(c, s, J_(k, j), J_(k, j + 1));
  }
}

QpStatus DenseQp::solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                        const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& e,
                        const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& d) {
  const int n = static_cast<int>(H.rows()), me = static_cast<int>(E.rows()), mi = static_cast<int>(C.rows());
  n_ = me_ = mi_ = q_ = iterations_ = 0;
  cost_ = 0.0;
  status_ = QpStatus::InvalidInput;
  if (n < 1 || n > max_n_ || H.cols() != n || g.size() != n || me > max_me_ || (me > 0 && E.cols() != n) ||
      e.size() != me || mi > max_mi_ || (mi > 0 && C.cols() != n) || d.size() != mi)
    return status_;

  // H = L Lᵀ (lower triangle read), then J = L⁻ᵀ (upper triangular), by hand: Eigen's LLT
  // resizes its own storage whenever n changes.
  auto L = L_.topLeftCorner(n, n);
  for (int j = 0; j < n; ++j) {
    double pivot = H(j, j);
    for (int k = 0; k < j; ++k) pivot -= L(j, k) * L(j, k);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return status_;
    L(j, j) = std::sqrt(pivot);
    for (int i = j + 1; i < n; ++i) {
      double sum = H(i, j);
      for (int k = 0; k < j; ++k) sum -= L(i, k) * L(j, k);
      L(i, j) = sum / L(j, j);
    }
  }
  auto J = J_.topLeftCorner(n, n);
  J.setZero();
  for (int c = 0; c < n; ++c) {  // Lᵀ J = I, column by column
    J(c, c) = 1.0 / L(c, c);
    for (int i = c - 1; i >= 0; --i) {
      double sum = 0.0;
      for (int k = i + 1; k <= c; ++k) sum -= L(k, i) * J(k, c);
      J(i, c) = sum / L(i, i);
    }
  }
  n_ = n;
  me_ = me;
  mi_ = mi;
  R_.topLeftCorner(n, n).setZero();
  u_.head(n).setZero();
  nu_.head(me).setZero();
  lambda_.head(mi).setZero();
  is_active_.head(mi).setConstant(false);
  r_norm_ = 1.0;

  // The unconstrained minimum x = −H⁻¹ g = −J Jᵀ g.
  auto x = x_.head(n);
  d_.head(n).noalias() = J.transpose() * g;
  x.noalias() = -J * d_.head(n);
  cost_ = 0.5 * g.dot(x);

  // The equalities, one full step each (a multiplier of either sign).
  for (int i = 0; i < me; ++i) {
    normal_.head(n) = E.row(i).transpose();  // a row is strided: copied, not bound to a Ref
    stepDirections(normal_.head(n));
    const double residual = e[i] - E.row(i).dot(x);
    const double d2 = d_.segment(q_, n - q_).norm();
    if (d2 <= kDependence * d_.head(n).norm() || q_ == n) {
      // Dependent on the equalities before it: redundant when already satisfied, else no x does.
      if (std::abs(residual) <= kFeasibility * (1.0 + std::abs(e[i]) + E.row(i).norm() * x.norm())) continue;
      status_ = QpStatus::Infeasible;
      return status_;
    }
    const double t = residual / (d2 * d2);  // zᵀ n = ‖d₂‖²
    x += t * z_.head(n);
    cost_ += 0.5 * t * t * d2 * d2;
    u_.head(q_) -= t * r_.head(q_);
    if (!addToActive(i)) {
      status_ = QpStatus::Infeasible;
      return status_;
    }
    u_[q_ - 1] = t;
  }

  auto slack = slack_.head(mi);
  while (true) {
    // The most violated inactive inequality.
    int p = -1;
    double worst = 0.0;
    for (int j = 0; j < mi; ++j) {
      if (is_active_[j]) continue;
      slack[j] = C.row(j).dot(x) - d[j];
      const double tol = kFeasibility * (1.0 + std::abs(d[j]) + C.row(j).norm() * x.norm());
      if (slack[j] < -tol && slack[j] < worst) {
        worst = slack[j];
        p = j;
      }
    }
    if (p < 0) break;

    double u_new = 0.0;  // the multiplier of p as it enters
    normal_.head(n) = C.row(p).transpose();
    while (true) {
      if (++iterations_ > iteration_limit_) {
        status_ = QpStatus::IterationLimit;
        return status_;
      }
      stepDirections(normal_.head(n));
      // Partial step: the first active inequality whose multiplier reaches 0.
      double t1 = kInf;
      int drop = -1;
      for (int pos = 0; pos < q_; ++pos)
        if (active_[pos] >= me && r_[pos] > 0.0 && u_[pos] / r_[pos] < t1) {
          t1 = u_[pos] / r_[pos];
          drop = pos;
        }
      // Full step: p becomes satisfied with equality.
      const double d2 = d_.segment(q_, n - q_).norm();
      const bool primal = q_ < n && d2 > kDependence * d_.head(n).norm();
      const double t2 = primal ? -slack[p] / (d2 * d2) : kInf;
      const double t = std::min(t1, t2);
      if (t == kInf) {  // no primal step reaches p and no multiplier limits the dual one
        status_ = QpStatus::Infeasible;
        return status_;
      }
      if (primal) {
        x += t * z_.head(n);
        cost_ += t * d2 * d2 * (0.5 * t + u_new);
      }
      u_.head(q_) -= t * r_.head(q_);
      u_new += t;
      if (primal && t2 <= t1) {
        if (!addToActive(me + p)) {
          status_ = QpStatus::Infeasible;
          return status_;
        }
        u_[q_ - 1] = u_new;
        is_active_[p] = true;
        break;
      }
      dropFromActive(drop);
      slack[p] = C.row(p).dot(x) - d[p];
    }
  }

  for (int pos = 0; pos < q_; ++pos) {
    const int id = active_[pos];
    if (id < me)
      nu_[id] = u_[pos];
    else
      lambda_[id - me] = u_[pos];
  }
  status_ = QpStatus::Optimal;
  return status_;
}

}  // namespace legik
