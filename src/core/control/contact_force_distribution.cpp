#include "legik/control/contact_force_distribution.hpp"

#include <cmath>
#include <string>

#include "legik/error.hpp"

namespace legik {

ContactForceDistribution::ContactForceDistribution(int max_contacts) : max_contacts_(max_contacts) {
  if (max_contacts < 0)
    throw InvalidArgument("ContactForceDistribution: max contacts must be >= 0, got " + std::to_string(max_contacts));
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

Eigen::VectorBlock<const Eigen::VectorXd> ContactForceDistribution::solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                                          const Eigen::Ref<const Eigen::VectorXd>& b,
                                                                          const Eigen::Ref<const Eigen::VectorXd>& shares) {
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
  wrench_error_.noalias() = A * f;
  wrench_error_ -= b;
  residual_ = wrench_error_.norm();
  return static_cast<const Eigen::VectorXd&>(forces_).head(c);
}

}  // namespace legik
