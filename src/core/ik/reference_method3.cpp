#include "legik/ik/reference_method3.hpp"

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

}  // namespace legik::reference
