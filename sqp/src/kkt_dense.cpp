// Dense range-space solve of K = [H A'; A -dI]:
//   H = LL',  W = L^-1 A',  S = W'W + dI = CC',
//   K [x; w] = [r1; r2]  =>  t = L^-1 r1,  w = S^-1 (W't - r2),  x = L^-T (t - W w).
#include <stance/sqp/kkt.hpp>

#include <cmath>

namespace stance::sqp {

void DenseKkt::reserve(int variables, int equalities) {
  n_ = variables;
  m_ = equalities;
  rowsOverL_.setZero(n_, m_);
  schur_.setZero(m_, m_);
  scratch_.setZero(n_);
  // Warm the factor objects once so compute() below finds its storage sized.
  hessianFactor_.compute(Eigen::MatrixXd::Identity(n_, n_));
  schurFactor_.compute(Eigen::MatrixXd::Identity(m_, m_));
}

bool DenseKkt::factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                         const Eigen::Ref<const RowMatrix>& equalityRows,
                         const Eigen::Ref<const Vector>& regularization) {
  hessianFactor_.compute(hessian);
  if (hessianFactor_.info() != Eigen::Success) return false;
  const auto& lower = hessianFactor_.matrixL();
  if (!std::isfinite(hessianFactor_.matrixLLT().diagonal().sum())) return false;
  // A squared pivot near round-off level (below 1e-10 of H's largest diagonal entry):
  // H is singular, not definite (as SparseKkt::factorize).
  if (n_ > 0 && hessianFactor_.matrixLLT().diagonal().cwiseAbs2().minCoeff() <=
                    1e-10 * hessian.diagonal().cwiseAbs().maxCoeff()) {
    return false;
  }
  if (m_ == 0) return true;
  rowsOverL_ = equalityRows.transpose();
  lower.solveInPlace(rowsOverL_);
  schur_.noalias() = rowsOverL_.transpose() * rowsOverL_;
  schur_.diagonal() += regularization;
  schurFactor_.compute(schur_);
  return schurFactor_.info() == Eigen::Success;
}

void DenseKkt::solve(Eigen::Ref<Vector> top, Eigen::Ref<Vector> bottom) {
  hessianFactor_.matrixL().solveInPlace(top);  // t
  if (m_ > 0) {
    bottom = -bottom;
    bottom.noalias() += rowsOverL_.transpose() * top;
    schurFactor_.solveInPlace(bottom);  // w
    top.noalias() -= rowsOverL_ * bottom;
  }
  hessianFactor_.matrixU().solveInPlace(top);  // x
}

}  // namespace stance::sqp
