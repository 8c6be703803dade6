#include "legik/ik/reference_method3.hpp"

#include <Eigen/Cholesky>
#include <Eigen/SVD>

namespace legik::reference {

namespace {

// [top; bottom] (either may have 0 rows).
Eigen::MatrixXd stackRows(const Eigen::MatrixXd& top, const Eigen::MatrixXd& bottom) {
  Eigen::MatrixXd out(top.rows() + bottom.rows(), top.rows() > 0 ? top.cols() : bottom.cols());
  out << top, bottom;
  return out;
}

Eigen::VectorXd stackRows(const Eigen::VectorXd& top, const Eigen::VectorXd& bottom) {
  Eigen::VectorXd out(top.size() + bottom.size());
  out << top, bottom;
  return out;
}

}  // namespace

Eigen::MatrixXd dampedPseudoInverse(const Eigen::MatrixXd& J, double lambda, double tolerance) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(J, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  Eigen::VectorXd w = Eigen::VectorXd::Zero(s.size());
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    if (lambda > 0.0) {
      w(i) = s(i) / (s(i) * s(i) + lambda * lambda);
    } else if (s(i) >= tolerance) {
      w(i) = 1.0 / s(i);
    }
  }
  return svd.matrixV() * w.asDiagonal() * svd.matrixU().transpose();
}

Eigen::MatrixXd pseudoInverse(const Eigen::MatrixXd& J, double tolerance) {
  return dampedPseudoInverse(J, 0.0, tolerance);
}

Eigen::MatrixXd nullSpaceProjector(const Eigen::MatrixXd& J, double lambda, double tolerance) {
  return Eigen::MatrixXd::Identity(J.cols(), J.cols()) -
         dampedPseudoInverse(J, lambda, tolerance) * J;
}

Eigen::VectorXd method3(const Eigen::MatrixXd& J_stance, const Eigen::MatrixXd& J_swing,
                        const Eigen::MatrixXd& J_cogxy, const Eigen::MatrixXd& J_P,
                        const Eigen::VectorXd& xdot_swing, const Eigen::VectorXd& xdot_cogxy,
                        const Eigen::VectorXd& xdot_P, double lambda, double tolerance) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(J_stance.rows());
  const Eigen::MatrixXd J_A = stackRows(stackRows(J_stance, J_swing), J_cogxy);
  const Eigen::VectorXd x_A = stackRows(stackRows(zero, xdot_swing), xdot_cogxy);
  const Eigen::MatrixXd J_B = stackRows(J_stance, J_cogxy);
  const Eigen::VectorXd x_B = stackRows(zero, xdot_cogxy);

  const Eigen::MatrixXd N_B = nullSpaceProjector(J_B, 0.0, tolerance);
  const Eigen::MatrixXd N_A_lambda = nullSpaceProjector(J_A, lambda, tolerance);
  return pseudoInverse(J_B, tolerance) * x_B +
         N_B * dampedPseudoInverse(J_A, lambda, tolerance) * x_A +
         N_B * N_A_lambda * pseudoInverse(J_P, tolerance) * xdot_P;
}

Eigen::VectorXd method3ClosedForm(const Eigen::MatrixXd& J_stance, const Eigen::MatrixXd& J_swing,
                                  const Eigen::MatrixXd& J_cogxy, const Eigen::MatrixXd& J_P,
                                  const Eigen::VectorXd& xdot_swing, const Eigen::VectorXd& xdot_cogxy,
                                  const Eigen::VectorXd& xdot_P, double lambda) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(J_stance.rows());
  const Eigen::MatrixXd J_A = stackRows(stackRows(J_stance, J_swing), J_cogxy);
  const Eigen::VectorXd x_A = stackRows(stackRows(zero, xdot_swing), xdot_cogxy);
  const Eigen::MatrixXd J_B = stackRows(J_stance, J_cogxy);
  const Eigen::VectorXd x_B = stackRows(zero, xdot_cogxy);
  // One factorization per distinct matrix.
  const Eigen::LLT<Eigen::MatrixXd> llt_B(J_B * J_B.transpose());
  Eigen::MatrixXd G_A = J_A * J_A.transpose();
  G_A.diagonal().array() += lambda * lambda;
  const Eigen::LLT<Eigen::MatrixXd> llt_A(G_A);
  const Eigen::LLT<Eigen::MatrixXd> llt_P(J_P * J_P.transpose());
  // J# x = Jᵀ (J Jᵀ [+ λ² I])⁻¹ x;  N y = y − J# (J y).
  auto pinv_B = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return J_B.transpose() * llt_B.solve(x); };
  auto pinv_A = [&](const Eigen::VectorXd& x) -> Eigen::VectorXd { return J_A.transpose() * llt_A.solve(x); };
  auto null_B = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return y - pinv_B(J_B * y); };
  auto null_A = [&](const Eigen::VectorXd& y) -> Eigen::VectorXd { return y - pinv_A(J_A * y); };
  const Eigen::VectorXd posture = J_P.transpose() * llt_P.solve(xdot_P);  // J_P# ẋ_P
  return pinv_B(x_B) + null_B(pinv_A(x_A)) + null_B(null_A(posture));
}

}  // namespace legik::reference
