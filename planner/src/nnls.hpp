#pragma once
// Non-negative least squares, min |A x - b| subject to x >= 0, by the active-set
// method of Lawson & Hanson (Solving Least Squares Problems, 1974, ch. 23): exact in
// finitely many steps, no tuning. Used by the balance-region check, where a point is
// balanced exactly when the residual is zero; kept apart from the posture NLP's own
// QP solver so that the check does not share the optimiser it checks.
#include <Eigen/Dense>

namespace stance::planner::detail {

struct NnlsResult {
  Eigen::VectorXd x;
  double residual = 0.0;  // |A x - b|
  bool converged = false;  // false: the iteration limit (3 columns) was reached
};

NnlsResult solveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace stance::planner::detail
