// Reference implementations of method 3, equation (23), to benchmark and test the fast
// BalanceController against (with PostureTracking::Literal, the equation as written). Dynamic
// matrices, allocations everywhere; not for the control loop.
//  - method3ClosedForm: what a careful engineer writes from the paper, the fair speed reference:
//    one Cholesky (LLT) per distinct matrix (J_B J_Bᵀ, J_A J_Aᵀ + λ² I, J_P J_Pᵀ), the closed
//    forms Jᵀ(JJᵀ)⁻¹ and Jᵀ(JJᵀ + λ²I)⁻¹ applied to vectors, (23) evaluated right to left.
//    Needs full row rank where λ = 0.
//  - method3: every pseudo-inverse and projector formed explicitly from a JacobiSVD (five
//    SVDs): rank-robust, the oracle of the tests.
//
//   q̇ = J_B# ẋ_B + N_B J_A^{#λ} ẋ_A + N_B N_A^λ J_P# ẋ_P,
//   J_A = [J_stance; J_swing; J_cogxy], ẋ_A = [0; ẋ_swing; ẋ_cogxy],
//   J_B = [J_stance; J_cogxy],          ẋ_B = [0; ẋ_cogxy].
#pragma once

#include "legik/config.hpp"

#include <Eigen/Core>

namespace legik::reference {

// Moore–Penrose pseudo-inverse V Σ⁺ Uᵀ; singular values below `tolerance` dropped.
Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& J, double tolerance = 1e-6);
// Damped pseudo-inverse Jᵀ (J Jᵀ + λ² I)⁻¹ = V diag(σ/(σ² + λ²)) Uᵀ (λ = 0: pseudoInverse).
Eigen::MatrixXd dampedPseudoInverse(const Eigen::MatrixXd& J, double lambda,
                                    double tolerance = 1e-6);
// N = I − J# J with J# = dampedPseudoInverse(J, λ).
Eigen::MatrixXd nullSpaceProjector(const Eigen::MatrixXd& J, double lambda = 0.0,
                                   double tolerance = 1e-6);

// Equation (23). J_swing may have 0 rows (four-leg stance; then ẋ_swing has size 0).
Eigen::VectorXd method3(const Eigen::MatrixXd& J_stance, const Eigen::MatrixXd& J_swing,
                        const Eigen::MatrixXd& J_cogxy, const Eigen::MatrixXd& J_P,
                        const Eigen::VectorXd& xdot_swing, const Eigen::VectorXd& xdot_cogxy,
                        const Eigen::VectorXd& xdot_P, double lambda, double tolerance = 1e-6);

// Equation (23) by the closed forms above (one LLT per distinct matrix; J_B, J_P full row rank).
Eigen::VectorXd method3ClosedForm(const Eigen::MatrixXd& J_stance, const Eigen::MatrixXd& J_swing,
                                  const Eigen::MatrixXd& J_cogxy, const Eigen::MatrixXd& J_P,
                                  const Eigen::VectorXd& xdot_swing, const Eigen::VectorXd& xdot_cogxy,
                                  const Eigen::VectorXd& xdot_P, double lambda);

}  // namespace legik::reference
