// A small dense strictly convex quadratic program,
//   min ½ xᵀ H x + gᵀ x   subject to   E x = e,   C x ≥ d,        (H symmetric positive definite)
// solved by the dual active-set method of Goldfarb & Idnani (Math. Programming 27, 1983): start
// at the unconstrained minimum −H⁻¹g, add the equalities, then repeatedly add the most violated
// inequality, dropping active ones whose multiplier would turn negative, so that every iterate
// is optimal for the constraints active so far and the cost only rises. The active set's normals
// live in the factors H = L Lᵀ, J = L⁻ᵀ Q, R (J's first q columns span L⁻ᵀ N for the active
// normals N = Q R), updated by Givens rotations on each add and drop — no KKT system is ever
// formed or refactored.
//
// Infeasibility is detected, not assumed away: an inequality that cannot be reached by any step
// (primal and dual steps both unbounded) ends the solve with Infeasible, as does an equality
// linearly dependent on the earlier ones and not satisfied by them (a redundant equality already
// satisfied is skipped). The iteration cap counts added and dropped constraints.
//
// Workspace sized at construction for at most n variables, m_e equalities, m_i inequalities;
// solve() then allocates nothing and throws nothing for any problem up to those sizes.
#pragma once

#include <Eigen/Core>

namespace legik {

enum class QpStatus {
  Optimal,         // x is the minimizer: KKT holds (stationarity, feasibility, λ ≥ 0, complementarity)
  Infeasible,      // the constraints have no common point (x: the last iterate, not feasible)
  IterationLimit,  // the cap was hit (x: the last iterate, optimal for the active set so far)
  InvalidInput,    // sizes beyond the workspace or mismatched, or H not positive definite (x() empty)
};
const char* toString(QpStatus status);

class DenseQp {
 public:
  // max_variables ≥ 1, max_equalities ≥ 0, max_inequalities ≥ 0. Throws InvalidArgument otherwise.
  DenseQp(int max_variables, int max_equalities, int max_inequalities);

  // Cap on active-set changes per solve (default 10 (n + m_e + m_i) of the workspace; ≥ 1).
  // Throws InvalidArgument otherwise.
  void setIterationLimit(int limit);
  int iterationLimit() const { return iteration_limit_; }

  // H: n × n (only its lower triangle is read), g: n; E: m_e × n, e: m_e; C: m_i × n, d: m_i
  // (m_e or m_i may be 0: pass 0-row matrices). Feasibility tolerance: a constraint counts as
  // violated when below its bound by more than 1e-10 (1 + |bound| + ‖row‖·‖x‖).
  QpStatus solve(const Eigen::Ref<const Eigen::MatrixXd>& H, const Eigen::Ref<const Eigen::VectorXd>& g,
                 const Eigen::Ref<const Eigen::MatrixXd>& E, const Eigen::Ref<const Eigen::VectorXd>& e,
                 const Eigen::Ref<const Eigen::MatrixXd>& C, const Eigen::Ref<const Eigen::VectorXd>& d);

  // Results of the last solve (n, m_e, m_i entries; valid until the next solve).
  Eigen::VectorBlock<const Eigen::VectorXd> x() const { return x_.head(n_); }
  // Lagrange multipliers: H x + g = Eᵀ ν + Cᵀ λ, λ ≥ 0 and λ_j (C x − d)_j = 0 at Optimal.
  Eigen::VectorBlock<const Eigen::VectorXd> equalityMultipliers() const { return nu_.head(me_); }
  Eigen::VectorBlock<const Eigen::VectorXd> inequalityMultipliers() const { return lambda_.head(mi_); }
  double cost() const { return cost_; }
  int iterations() const { return iterations_; }
  int activeCount() const { return q_; }  // equalities kept + active inequalities
  QpStatus status() const { return status_; }

  int maxVariables() const { return max_n_; }
  int maxEqualities() const { return max_me_; }
  int maxInequalities() const { return max_mi_; }

 private:
  // d = Jᵀ normal; z = J₂ d₂ (the primal step direction); r = R⁻¹ d₁ (the active multipliers'
  // rates of change), for the q active constraints.
  void stepDirections(const Eigen::Ref<const Eigen::VectorXd>& normal);
  // Append the constraint whose d = Jᵀ normal is in d_ (Givens rotations on J's columns q..n−1).
  // False when its normal depends on the active ones.
  bool addToActive(int id);
  // Remove the active constraint at position pos, restoring R's triangle (rotations on J).
  void dropFromActive(int pos);

  int max_n_, max_me_, max_mi_;
  int iteration_limit_;
  int n_ = 0, me_ = 0, mi_ = 0, q_ = 0, iterations_ = 0;
  double cost_ = 0.0, r_norm_ = 1.0;
  QpStatus status_ = QpStatus::InvalidInput;
  Eigen::MatrixXd L_;       // n × n: H's Cholesky factor (lower)
  Eigen::MatrixXd J_;       // n × n
  Eigen::MatrixXd R_;       // n × n: upper triangle used, q columns
  Eigen::VectorXd x_, d_, z_, r_, u_, normal_;  // n each (u_: multipliers of the active set, by position)
  Eigen::VectorXd nu_, lambda_, slack_;
  Eigen::VectorXi active_;  // n: constraint ids by position (equality j: j; inequality j: m_e + j)
  Eigen::Matrix<bool, Eigen::Dynamic, 1> is_active_;  // m_i
};

}  // namespace legik
