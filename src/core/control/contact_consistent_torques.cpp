#include "legik/control/contact_consistent_torques.hpp"

#include <Eigen/Householder>  // makeHouseholderInPlace
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "legik/error.hpp"

namespace legik {

namespace {

std::string dims(Eigen::Index rows, Eigen::Index cols) { return std::to_string(rows) + "x" + std::to_string(cols); }

}  // namespace

ContactConsistentTorques::ContactConsistentTorques(int joint_count, int max_contacts)
    : n_(joint_count), nv_(joint_count + 6), max_contacts_(max_contacts), distribution_(std::max(max_contacts, 0)) {
  if (joint_count < 1)
    throw InvalidArgument("ContactConsistentTorques: joint count must be >= 1, got " + std::to_string(joint_count));
  if (max_contacts < 0 || 3 * max_contacts > nv_)
    throw InvalidArgument("ContactConsistentTorques: max contacts must be in [0, " + std::to_string(nv_ / 3) +
                          "] for " + std::to_string(joint_count) + " joints (3 rows each, at most n + 6), got " +
                          std::to_string(max_contacts));
  const int rows = 3 * max_contacts;
  limits_ = Eigen::VectorXd::Constant(n_, std::numeric_limits<double>::infinity());
  qr_.resize(nv_, rows);
  reflector_coeffs_.resize(rows);
  rotated_.resize(nv_, n_ + 1);
  residual_.resize(nv_);
  pinv_.reserve(nv_, n_);
  base_rows_.resize(6, rows);
  result_.tau = Eigen::VectorXd::Zero(n_);
  result_.tau_command = Eigen::VectorXd::Zero(n_);
  result_.forces = Eigen::VectorXd::Zero(rows);
  result_.contacts.assign(max_contacts, {});
  result_.saturated.assign(n_, false);
}

void ContactConsistentTorques::setFriction(double mu) {
  if (!(mu >= 0.0) || !std::isfinite(mu))
    throw InvalidArgument("ContactConsistentTorques: friction coefficient must be a finite number >= 0, got " +
                          std::to_string(mu));
  mu_ = mu;
  distribution_.setFriction(mu);  // the same μ for ForceCone::Pyramid's cones
}

void ContactConsistentTorques::setTorqueLimits(const Eigen::Ref<const Eigen::VectorXd>& limits) {
  if (limits.size() != n_)
    throw InvalidArgument("ContactConsistentTorques: " + std::to_string(limits.size()) + " torque limits for " +
                          std::to_string(n_) + " joints");
  for (int i = 0; i < n_; ++i)
    if (!(limits[i] > 0.0))
      throw InvalidArgument("ContactConsistentTorques: torque limit of joint " + std::to_string(i) +
                            " must be > 0, got " + std::to_string(limits[i]));
  limits_ = limits;
}

void ContactConsistentTorques::checkSizes(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                          const Eigen::Ref<const Eigen::VectorXd>& h,
                                          const Eigen::Ref<const Eigen::MatrixXd>& Jc,
                                          const Eigen::Ref<const Eigen::VectorXd>& a) const {
  // The messages are built only on failure: the happy path allocates nothing.
  auto fail = [&](const std::string& what) { throw InvalidArgument("ContactConsistentTorques::solve: " + what); };
  auto nv = [&] { return std::to_string(nv_); };
  if (M.rows() != nv_ || M.cols() != nv_) fail("M is " + dims(M.rows(), M.cols()) + ", expected " + nv() + "x" + nv());
  if (h.size() != nv_) fail("h has " + std::to_string(h.size()) + " entries, expected " + nv());
  if (a.size() != nv_) fail("a has " + std::to_string(a.size()) + " entries, expected " + nv());
  if (Jc.cols() != nv_ || Jc.rows() % 3 != 0 || Jc.rows() > 3 * max_contacts_)
    fail("contact Jacobian is " + dims(Jc.rows(), Jc.cols()) + ", expected 3k x " + nv() + " with k <= " +
         std::to_string(max_contacts_));
}

namespace {

// X ← H X on rows [row, row + 1 + len) of columns [first, last) of a column-major matrix, for
// the reflector H = I − τ u uᵀ, u = [1 ; e] (LAPACK's convention, as makeHouseholderInPlace
// writes it). Written out because Eigen's applyHouseholderOnTheLeft dispatches a GEMV per call,
// which dominated the solve on these 18-row matrices.
void reflect(Eigen::MatrixXd& X, int row, int first, int last, const double* e, int len, double tau) {
  if (tau == 0.0) return;
  const Eigen::Map<const Eigen::VectorXd> essential(e, len);
  for (int j = first; j < last; ++j) {
    double* x = &X(row, j);
    Eigen::Map<Eigen::VectorXd> tail(x + 1, len);
    const double s = tau * (x[0] + essential.dot(tail));
    x[0] -= s;
    tail -= s * essential;
  }
}

}  // namespace

void ContactConsistentTorques::factorContacts(int rows) {
  // Householder QR, column by column (Golub & Van Loan, Alg. 5.2.1), on the leading block of the
  // capacity-sized workspace: Eigen's own decompositions reallocate when the size changes.
  for (int i = 0; i < rows; ++i) {
    double beta;
    qr_.col(i).segment(i, nv_ - i).makeHouseholderInPlace(reflector_coeffs_[i], beta);
    qr_(i, i) = beta;
    reflect(qr_, i, i + 1, rows, &qr_(i, i) + 1, nv_ - i - 1, reflector_coeffs_[i]);
  }
}

void ContactConsistentTorques::applyQTranspose(Eigen::MatrixXd& x, int rows) {
  // Qᵀ = H_{k−1} ⋯ H_0: the reflectors in the order they were made.
  for (int i = 0; i < rows; ++i)
    reflect(x, i, 0, static_cast<int>(x.cols()), &qr_(i, i) + 1, nv_ - i - 1, reflector_coeffs_[i]);
}

const ContactTorques& ContactConsistentTorques::solve(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                                      const Eigen::Ref<const Eigen::VectorXd>& h,
                                                      const Eigen::Ref<const Eigen::MatrixXd>& Jc,
                                                      const Eigen::Ref<const Eigen::VectorXd>& a) {
  result_.cone_fallback = false;
  checkSizes(M, h, Jc, a);
  const int c = static_cast<int>(Jc.rows()), free_rows = nv_ - c;
  ContactTorques& r = result_;
  r.contact_count = c / 3;
  r.status = SolveStatus::Ok;

  // J_cᵀ = Q [R ; 0].
  qr_.leftCols(c) = Jc.transpose();
  factorContacts(c);

  // [Qᵀ Sᵀ | Qᵀ b] = Qᵀ [I_n 0 ; 0 0 | M a + h], in one sweep of the reflectors.
  auto qts = rotated_.leftCols(n_);
  auto b = rotated_.col(n_);
  b.noalias() = M * a;
  b += h;
  qts.setZero();
  qts.topRows(n_).setIdentity();
  applyQTranspose(rotated_, c);

  // τ = (Q_uᵀ Sᵀ)# Q_uᵀ (M a + h): the bottom rows, contact-force free.
  pinv_.beginMatrix(free_rows, n_) = qts.bottomRows(free_rows);
  pinv_.endMatrix();
  r.status = pinv_.factorize(0.0);
  pinv_.solve(b.tail(free_rows), r.tau);

  // R f = Q_cᵀ (M a + h − Sᵀ τ): the top rows, back-substitution.
  auto f = r.forces.head(c);
  f = b.head(c);
  f.noalias() -= qts.topRows(c) * r.tau;
  const auto R = qr_.topLeftCorner(c, c);
  double largest = 0.0;
  for (int i = 0; i < c; ++i) largest = std::max(largest, std::abs(R(i, i)));
  for (int i = 0; i < c; ++i)
    if (std::abs(R(i, i)) <= 1e-12 * largest) r.status = SolveStatus::Singular;
  R.triangularView<Eigen::Upper>().solveInPlace(f);
  finish(M, h, Jc, a);
  return r;
}

const ContactTorques& ContactConsistentTorques::solveDistributed(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& h,
                                                                 const Eigen::Ref<const Eigen::MatrixXd>& Jc,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& a,
                                                                 const Eigen::Ref<const Eigen::VectorXd>& shares) {
  checkSizes(M, h, Jc, a);
  const int c = static_cast<int>(Jc.rows());
  ContactTorques& r = result_;
  r.contact_count = c / 3;
  auto b = rotated_.col(n_);
  b.noalias() = M * a;
  b += h;
  // The base rows hold no torque (S = [I_n 0]): they alone decide f.
  base_rows_.leftCols(c) = Jc.rightCols(6).transpose();
  r.forces.head(c) = distribution_.solve(base_rows_.leftCols(c), b.tail(6), shares);
  r.cone_fallback = distribution_.coneFallback();
  r.status = distribution_.residual() <= 1e-9 * (1.0 + b.tail(6).norm()) ? SolveStatus::Ok : SolveStatus::Singular;
  // The joint rows then give τ exactly.
  r.tau = b.head(n_);
  r.tau.noalias() -= Jc.leftCols(n_).transpose() * r.forces.head(c);
  finish(M, h, Jc, a);
  return r;
}

void ContactConsistentTorques::finish(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                      const Eigen::Ref<const Eigen::VectorXd>& h,
                                      const Eigen::Ref<const Eigen::MatrixXd>& Jc,
                                      const Eigen::Ref<const Eigen::VectorXd>& a) {
  ContactTorques& r = result_;
  const auto f = r.forces.head(Jc.rows());
  // ‖M a + h − Sᵀ τ − J_cᵀ f‖, from the inputs, not from the factors.
  residual_.noalias() = M * a;
  residual_ += h;
  residual_.head(n_) -= r.tau;
  residual_.noalias() -= Jc.transpose() * f;
  r.residual = residual_.norm();

  checkContacts();
  r.saturated_count = 0;
  for (int i = 0; i < n_; ++i) {
    r.saturated[i] = std::abs(r.tau[i]) > limits_[i];
    r.saturated_count += r.saturated[i];
    r.tau_command[i] = std::clamp(r.tau[i], -limits_[i], limits_[i]);
  }
}

void ContactConsistentTorques::checkContacts() {
  ContactTorques& r = result_;
  r.all_pushing = r.all_in_cone = true;
  r.cone_usage = 0.0;
  const double negligible = 1e-9 * r.forces.head(3 * r.contact_count).norm();
  for (int i = 0; i < r.contact_count; ++i) {
    ContactForceCheck& check = r.contacts[i];
    const auto f = r.forces.segment<3>(3 * i);
    check.normal = f.z();
    check.tangential = std::hypot(f.x(), f.y());
    check.pushing = check.normal >= 0.0;  // an unloaded contact (f = 0, a share ramped to 0) pulls nothing
    check.in_cone = check.tangential <= mu_ * check.normal;
    r.all_pushing = r.all_pushing && check.pushing;
    r.all_in_cone = r.all_in_cone && check.in_cone;
    if (std::hypot(check.tangential, check.normal) > negligible) {
      const double usage = check.tangential == 0.0 ? (check.normal >= 0.0 ? 0.0 : 1e9)
                           : (check.normal > 0.0 && mu_ > 0.0 ? check.tangential / (mu_ * check.normal) : 1e9);
      r.cone_usage = std::max(r.cone_usage, std::min(usage, 1e9));
    }
  }
}

}  // namespace legik
