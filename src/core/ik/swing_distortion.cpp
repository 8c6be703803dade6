#include "legik/ik/swing_distortion.hpp"

#include <string>

#include "legik/error.hpp"

namespace legik {

SwingDistortion::SwingDistortion(int nv, int max_stance_rows, int max_cogxy_rows)
    : nv_(nv), max_stance_rows_(max_stance_rows), max_cogxy_rows_(max_cogxy_rows) {
  const int rows_B = max_stance_rows + max_cogxy_rows;
  JA_.setZero(rows_B + 3, nv);
  JB_.setZero(rows_B, nv);
  A_.reserve(rows_B + 3, nv);
  B_.reserve(rows_B, nv);
  swing_.reserve(3, nv);
  unit_.setZero(rows_B + 3);
  M_.setZero(nv, 3);
}

void SwingDistortion::setTolerance(double tolerance) {
  for (PseudoInverse* p : {&A_, &B_, &swing_}) p->setTolerance(tolerance);
}

void SwingDistortion::compute(const Eigen::Ref<const Eigen::MatrixXd>& J_stance,
                              const Eigen::Ref<const Eigen::MatrixXd>& J_swing,
                              const Eigen::Ref<const Eigen::MatrixXd>& J_cogxy, double lambda,
                              SwingDistortionResult& out, bool joint_columns_swing) {
  const int ns = static_cast<int>(J_stance.rows()), nc = static_cast<int>(J_cogxy.rows());
  if (ns > max_stance_rows_ || nc > max_cogxy_rows_ || J_swing.rows() != 3 ||
      J_stance.cols() != nv_ || J_swing.cols() != nv_ || J_cogxy.cols() != nv_) {
    throw InvalidArgument("SwingDistortion::compute: J_stance " + std::to_string(ns) + " x " +
                          std::to_string(J_stance.cols()) + ", J_swing " +
                          std::to_string(J_swing.rows()) + " x " + std::to_string(J_swing.cols()) +
                          ", J_cogxy " + std::to_string(nc) + " x " +
                          std::to_string(J_cogxy.cols()) + " do not fit nv = " +
                          std::to_string(nv_) + " and the capacity");
  }
  JA_.topRows(ns) = J_stance;
  JA_.middleRows(ns, 3) = J_swing;
  JA_.middleRows(ns + 3, nc) = J_cogxy;
  JB_.topRows(ns) = J_stance;
  JB_.middleRows(ns, nc) = J_cogxy;
  // Undamped inversions need σ_min to detect a singular J_B or J_swing (the cheap estimate
  // suffices); the damped J_A needs no analysis.
  B_.setMatrix(JB_.topRows(ns + nc));
  B_.analyze(Analysis::SigmaMin);
  auto Js = swing_.beginMatrix(3, nv_);
  Js = J_swing;
  if (joint_columns_swing) Js.rightCols<6>().setZero();
  swing_.endMatrix();
  swing_.analyze(Analysis::SigmaMin);
  out.status = worst(B_.factorize(0.0), swing_.factorize(0.0));
  A_.setMatrix(JA_.topRows(ns + 3 + nc));
  A_.factorize(lambda);

  // E_2 = I − J_swing N_B J_swing#
  swing_.pseudoInverse(M_);
  B_.projectNullSpaceLeft(M_, M_);
  out.E2.setIdentity();
  out.E2.noalias() -= J_swing * M_;

  // E_3 = I − J_swing N_B J_A^{#λ} S_swing; column j of J_A^{#λ} S_swing is J_A^{#λ} e_{ns+j}.
  auto e = unit_.head(A_.rows());
  for (int j = 0; j < 3; ++j) {
    e.setZero();
    e(ns + j) = 1.0;
    A_.solve(e, M_.col(j));
  }
  B_.projectNullSpaceLeft(M_, M_);
  out.E3.setIdentity();
  out.E3.noalias() -= J_swing * M_;

  out.norm_E2 = out.E2.norm();
  out.norm_E3 = out.E3.norm();
}

}  // namespace legik
