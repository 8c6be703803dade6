// Distribution of the base's wrench over the point contacts (SPEC §10): with S = [I_n 0], the
// six base rows of the equation of motion hold no torque,
//   (M a + h)_base = J_c,baseᵀ f    (A f = b, A = J_c,baseᵀ: 6 × 3k),
// and every f satisfying them realizes the planned a, with τ = (M a + h)_joints − J_c,jointsᵀ f.
// The minimum-norm torques of the orthogonal decomposition are one such f; this picks another:
//   f = argmin Σ_i (1/s_i) (w_t ‖f_i,xy‖² + f_i,z²)   subject to   A f = b,  f_i,z ≥ 0,
// the weighted least-norm distribution (Lagrange: f = W⁻¹Aᵀ (A W⁻¹Aᵀ)⁻¹ b), with
//  - per-contact shares s_i ∈ [0, 1]: a contact's share of the load is ramped in after a
//    touch-down and out before a lift-off (s_i = 0: no force at all), so no contact force steps;
//  - w_t ≥ 1 making tangential force dearer than normal force: the moments are made by the normal
//    forces, the forces stay near the cone's axis;
//  - the unilateral bound by an active set on the normal components: the most negative f_i,z is
//    fixed at 0 (its column leaves W⁻¹, b unchanged) and the rest re-solved, until all push
//    (greedy: a fixed component is not released again; at most k passes).
// The 6 × 6 system A W⁻¹ Aᵀ is regularized by 1e-12 of its trace (rank 5 with two contacts: the
// moment about their line is then unreachable and the residual ‖A f − b‖ says so).
// Allocation-free for any 0 ≤ k ≤ K after construction.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace legik {

class ContactForceDistribution {
 public:
  // max_contacts K ≥ 0. Throws InvalidArgument otherwise.
  explicit ContactForceDistribution(int max_contacts);

  // w_t ≥ 1 (default 10). Throws InvalidArgument otherwise.
  void setTangentialWeight(double weight);
  double tangentialWeight() const { return tangential_weight_; }

  // A: 6 × 3k (k ≤ K), world forces contact by contact; b: 6; shares: ≥ k entries, the first k
  // used, each in [0, 1]. Throws InvalidArgument on sizes or shares out of range. Returns f (3k
  // entries, valid until the next solve).
  Eigen::VectorBlock<const Eigen::VectorXd> solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                   const Eigen::Ref<const Eigen::VectorXd>& b,
                                                   const Eigen::Ref<const Eigen::VectorXd>& shares);
  // ‖A f − b‖ of the last solve: 0 up to round-off when the wrench is reachable by pushing forces.
  double residual() const { return residual_; }
  // Normal components the last solve had to fix at 0.
  int clampedCount() const { return clamped_; }
  int maxContacts() const { return max_contacts_; }

 private:
  int max_contacts_;
  double tangential_weight_ = 10.0;
  Eigen::VectorXd inverse_weights_;  // 3K: W⁻¹'s diagonal (0 = that component fixed at 0)
  Eigen::VectorXd forces_;           // 3K
  Eigen::MatrixXd weighted_;         // 6 × 3K: A W⁻¹
  Eigen::Matrix<double, 6, 6> gram_; // A W⁻¹ Aᵀ
  Eigen::Matrix<double, 6, 1> multipliers_, wrench_error_;
  Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt_;
  double residual_ = 0.0;
  int clamped_ = 0;
};

}  // namespace legik
