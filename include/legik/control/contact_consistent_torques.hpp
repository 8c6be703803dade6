// Contact-consistent inverse dynamics without a QP (SPEC §10): the joint torques and contact
// forces that realize a desired acceleration a of a floating-base robot in point contact,
//   M a + h = Sᵀ τ + J_cᵀ f,   S = [I_n 0]  (legik's v = [q̇_r ; ṗ_b ; ω_b], joints first),
// by the orthogonal decomposition of Mistry, Buchli & Schaal (ICRA 2010) and Righetti et al.
// (IJRR 2013): with J_cᵀ = Q [R ; 0] and Q = [Q_c Q_u], the rows Q_uᵀ are free of contact forces,
//   Q_uᵀ (M a + h) = Q_uᵀ Sᵀ τ   ⇒   τ = (Q_uᵀ Sᵀ)# Q_uᵀ (M a + h)      (minimum-norm torques)
// and the forces follow from the remaining rows,
//   R f = Q_cᵀ (M a + h − Sᵀ τ).
// The equation of motion then holds exactly whenever Q_uᵀ Sᵀ has full row rank (the actuated
// joints can produce every contact-free motion); for a contact-consistent a (J_c a + J̇_c v = 0)
// the contacts do not move. Nothing here enforces f_z > 0 or friction: the result reports, per
// contact, whether the force pushes and lies in the friction cone, for the caller to act on.
//
// Generic in the robot: any number n of joints, up to K point contacts (3 rows each, world
// forces, contact normal = world z, i.e. flat ground). Everything is allocated at construction;
// solve() allocates nothing for any contact count 0 ≤ k ≤ K.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "legik/control/contact_force_distribution.hpp"
#include "legik/ik/pseudo_inverse.hpp"

namespace legik {

// One contact's force, checked against unilaterality and Coulomb friction.
struct ContactForceCheck {
  double normal = 0.0;      // f_z
  double tangential = 0.0;  // ‖f_xy‖
  bool pushing = false;     // f_z ≥ 0 (not pulling)
  bool in_cone = false;     // ‖f_xy‖ ≤ μ f_z (implies pushing, or f = 0)
};

struct ContactTorques {
  int contact_count = 0;       // k, the contacts of the last solve
  Eigen::VectorXd tau;         // n: the minimum-norm torques (unclamped: they satisfy the EOM)
  Eigen::VectorXd tau_command; // n: tau clamped into ±torque limits
  Eigen::VectorXd forces;      // 3K: head(3k) the forces f, world, contact by contact
  std::vector<ContactForceCheck> contacts;  // K: the first k are this solve's
  std::vector<bool> saturated;               // n: |τ_i| > limit_i
  int saturated_count = 0;
  bool all_pushing = true, all_in_cone = true;  // over the k contacts
  // max_i ‖f_i,xy‖ / (μ f_i,z) over the contacts with ‖f_i‖ > 1e-9 ‖f‖ (≤ 1: inside the cones;
  // 1e9 for a tangential force on a pulling contact or μ = 0; 0 without contacts).
  double cone_usage = 0.0;
  // solveDistributed with ForceCone::Pyramid: the cones could not carry the base's wrench and
  // the distribution relaxed A f = b (ContactForceDistribution::coneFallback).
  bool cone_fallback = false;
  // ‖M a + h − Sᵀ τ − J_cᵀ f‖: 0 up to round-off when the EOM is solvable; otherwise what no
  // torque can produce (e.g. the base's acceleration in flight).
  double residual = 0.0;
  // Singular: Q_uᵀ Sᵀ lacks full row rank (τ is then the least-squares one and the residual
  // > 0), or R is singular (dependent contact rows: f is then not unique).
  SolveStatus status = SolveStatus::Ok;
};

class ContactConsistentTorques {
 public:
  // joint_count n ≥ 1; 0 ≤ max_contacts K with 3K ≤ n + 6 (more contact rows than velocity
  // coordinates leave the forces undetermined). Throws InvalidArgument otherwise.
  ContactConsistentTorques(int joint_count, int max_contacts);

  // Coulomb friction coefficient μ ≥ 0 for the cone check (default 1), and for the
  // distribution's pyramids when distribution().cone() is ForceCone::Pyramid.
  void setFriction(double mu);
  // Per-joint torque limits (n, each > 0; default +∞) for the saturation check and tau_command.
  void setTorqueLimits(const Eigen::Ref<const Eigen::VectorXd>& limits);

  // M: (n+6) × (n+6); h, a: n + 6; Jc: 3k × (n+6), the stacked point-contact Jacobians (k ≤ K).
  // Throws InvalidArgument on mismatched sizes. Returns the workspace's result (valid until the
  // next solve).
  const ContactTorques& solve(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::VectorXd>& h,
                              const Eigen::Ref<const Eigen::MatrixXd>& Jc, const Eigen::Ref<const Eigen::VectorXd>& a);

  // The same equation of motion with the forces chosen by ContactForceDistribution instead of
  // the minimum-norm torques: f from the six base rows, (M a + h)_base = J_c,baseᵀ f, weighted by
  // the contacts' shares (k entries in [0, 1]; see ContactForceDistribution) and kept pushing,
  // then τ = (M a + h)_joints − J_c,jointsᵀ f. Exact (residual ~ 0) whenever pushing forces can
  // carry the base's wrench; a share ramped to 0 gives that contact no force at all.
  const ContactTorques& solveDistributed(const Eigen::Ref<const Eigen::MatrixXd>& M,
                                         const Eigen::Ref<const Eigen::VectorXd>& h,
                                         const Eigen::Ref<const Eigen::MatrixXd>& Jc,
                                         const Eigen::Ref<const Eigen::VectorXd>& a,
                                         const Eigen::Ref<const Eigen::VectorXd>& shares);
  ContactForceDistribution& distribution() { return distribution_; }
  const ContactForceDistribution& distribution() const { return distribution_; }

  const ContactTorques& result() const { return result_; }
  int jointCount() const { return n_; }
  int maxContacts() const { return max_contacts_; }

 private:
  void checkSizes(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::VectorXd>& h,
                  const Eigen::Ref<const Eigen::MatrixXd>& Jc, const Eigen::Ref<const Eigen::VectorXd>& a) const;
  // Householder QR of J_cᵀ in place in qr_ (LAPACK's layout: R above the diagonal, the
  // reflectors' essential parts below, their coefficients in reflector_coeffs_).
  void factorContacts(int rows);
  // x ← Qᵀ x for the reflectors of the last factorization (of `rows` contact rows); x: n + 6 rows.
  void applyQTranspose(Eigen::MatrixXd& x, int rows);
  void checkContacts();
  // Residual from the inputs, cone checks, saturation and tau_command (after τ and f are set).
  void finish(const Eigen::Ref<const Eigen::MatrixXd>& M, const Eigen::Ref<const Eigen::VectorXd>& h,
              const Eigen::Ref<const Eigen::MatrixXd>& Jc, const Eigen::Ref<const Eigen::VectorXd>& a);

  int n_, nv_, max_contacts_;
  double mu_ = 1.0;
  Eigen::VectorXd limits_;
  Eigen::MatrixXd qr_;               // nv × 3K
  Eigen::VectorXd reflector_coeffs_; // 3K
  Eigen::MatrixXd rotated_;          // nv × (n + 1): [Qᵀ Sᵀ | Qᵀ (M a + h)]
  Eigen::VectorXd residual_;         // nv
  PseudoInverse pinv_;               // (Q_uᵀ Sᵀ)#, up to nv × n
  Eigen::MatrixXd base_rows_;        // 6 × 3K: J_c,baseᵀ
  ContactForceDistribution distribution_;
  ContactTorques result_;
};

}  // namespace legik
