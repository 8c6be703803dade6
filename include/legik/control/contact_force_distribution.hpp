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
//
// ForceCone::Pyramid (opt-in; Weighted above is the default) keeps the same cost but makes the
// friction cones hard constraints, solved as a QP (DenseQp) over the loaded contacts (s_i > 0):
//   min Σ_i (1/s_i) (w_t ‖f_i,t‖² + f_i,n²)   s.t.   A f = b,
//       f_i·n_i ≥ f_min,   |f_i·t_i,j| ≤ (μ/√2) f_i·n_i   (j = 1, 2),
// with n_i the contact normal (world z unless given), t_i,1, t_i,2 tangents completing it, and
// f_i,n = f_i·n_i, f_i,t the rest. The four faces are the pyramid INSCRIBED in the Coulomb cone
// ‖f_t‖ ≤ μ f_n (its edges |f·t₁| = |f·t₂| = μ f_n/√2 touch the cone), so a feasible force is
// inside the exact cone: conservative by up to 1 − 1/√2 of the tangential force in the
// directions between the edges. When no force inside the pyramids carries b exactly (or fewer
// than three contacts are loaded: the wrench map then lacks rank and b is generally unreachable),
// the equality is relaxed instead of failing: with ρ = 10⁶ max W_ii,
//   min ½ fᵀ W f + ½ ρ ‖A f − b‖²   s.t. the same cone rows,
// always feasible (f = 0 satisfies the cones when f_min = 0), reported by coneFallback() when
// at least three contacts were loaded (the cones, not the rank, were the reason). A contact
// left at its pyramid's apex (‖f_i‖ ≤ 1e-9 (‖f‖ + ‖b‖): round-off) gets f_i = 0 exactly.
// Allocation-free for any 0 ≤ k ≤ K after construction.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "legik/qp/dense_qp.hpp"

namespace legik {

enum class ForceCone {
  Weighted,  // the weighted least norm with f_z ≥ 0 (cones only encouraged by w_t); the default
  Pyramid,   // the same cost with the inscribed friction pyramids as hard constraints (a QP)
};
const char* toString(ForceCone cone);

class ContactForceDistribution {
 public:
  // max_contacts K ≥ 0. Throws InvalidArgument otherwise.
  explicit ContactForceDistribution(int max_contacts);

  // w_t ≥ 1 (default 10). Throws InvalidArgument otherwise.
  void setTangentialWeight(double weight);
  double tangentialWeight() const { return tangential_weight_; }
  void setCone(ForceCone cone) { cone_ = cone; }
  ForceCone cone() const { return cone_; }
  // μ ≥ 0 finite (default 1): the pyramids' friction, and the cone usage's. Throws otherwise.
  void setFriction(double mu);
  double friction() const { return mu_; }
  // f_min ≥ 0 finite (default 0): the pyramids' least normal force, N. Throws otherwise.
  void setMinimumNormalForce(double f_min);

  // A: 6 × 3k (k ≤ K), world forces contact by contact; b: 6; shares: ≥ k entries, the first k
  // used, each in [0, 1]. Throws InvalidArgument on sizes or shares out of range. Returns f (3k
  // entries, valid until the next solve).
  Eigen::VectorBlock<const Eigen::VectorXd> solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                   const Eigen::Ref<const Eigen::VectorXd>& b,
                                                   const Eigen::Ref<const Eigen::VectorXd>& shares);
  // The same with contact normals (3 × k, columns of unit length; only Pyramid reads them, and
  // the cone usage). Throws InvalidArgument on sizes or a normal not of unit length (1e-6).
  Eigen::VectorBlock<const Eigen::VectorXd> solve(const Eigen::Ref<const Eigen::MatrixXd>& A,
                                                   const Eigen::Ref<const Eigen::VectorXd>& b,
                                                   const Eigen::Ref<const Eigen::VectorXd>& shares,
                                                   const Eigen::Ref<const Eigen::MatrixXd>& normals);
  // ‖A f − b‖ of the last solve: 0 up to round-off when the wrench is reachable by pushing forces.
  double residual() const { return residual_; }
  // Normal components the last solve had to fix at 0.
  int clampedCount() const { return clamped_; }
  int maxContacts() const { return max_contacts_; }
  // Pyramid: the last solve relaxed A f = b because no force inside the pyramids carried it
  // (with ≥ 3 loaded contacts). Always false for Weighted.
  bool coneFallback() const { return cone_fallback_; }
  // Pyramid: the status of the last QP solved (the relaxed one after a fallback; if that one too
  // is not Optimal — the iteration cap — f is the Weighted distribution's).
  QpStatus qpStatus() const { return qp_status_; }
  // max_i ‖f_i,t‖ / (μ f_i,n) over the contacts with ‖f_i‖ > 1e-9 ‖f‖ (0 when none; 1e9 for a
  // tangential force on a non-pushing contact or μ = 0): ≤ 1 inside the exact cones.
  double coneUsage() const { return cone_usage_; }

 private:
  void solveWeighted(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                     const Eigen::Ref<const Eigen::VectorXd>& shares);
  void solvePyramid(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Ref<const Eigen::VectorXd>& b,
                    const Eigen::Ref<const Eigen::VectorXd>& shares, const Eigen::Ref<const Eigen::MatrixXd>& normals);

  void clampIntoPyramids(const Eigen::Ref<const Eigen::MatrixXd>& normals, double mu, int loaded);

  int max_contacts_;
  double tangential_weight_ = 10.0;
  ForceCone cone_ = ForceCone::Weighted;
  double mu_ = 1.0, f_min_ = 0.0;
  Eigen::MatrixXd z_normals_;        // 3 × K: world z
  // Pyramid's workspace, over the loaded contacts: H (3K × 3K), g, A's columns, cone rows.
  DenseQp qp_;
  Eigen::MatrixXd hessian_, loaded_A_, cone_rows_;
  Eigen::VectorXd gradient_, cone_bounds_;
  Eigen::VectorXi loaded_;           // K: the loaded contacts' indices
  bool cone_fallback_ = false;
  QpStatus qp_status_ = QpStatus::Optimal;
  double cone_usage_ = 0.0;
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
