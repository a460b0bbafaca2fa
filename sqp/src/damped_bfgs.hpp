#pragma once
// Powell's damped BFGS update (Powell 1978, "A fast algorithm for nonlinearly
// constrained optimization calculations", eq. 5.6-5.9): keeps B positive definite
// on SQP steps, where the Lagrangian's curvature s'y may be negative.
#include <Eigen/Core>

namespace stance::sqp {

// B <- B - Bss'B/s'Bs + rr'/s'r with r = theta y + (1-theta) Bs, theta chosen so
// that s'r >= 0.2 s'Bs. `bs` is scratch of size n. Returns false (B unchanged)
// when the step is too small to carry curvature information.
bool dampedBfgsUpdate(Eigen::MatrixXd& hessian, const Eigen::VectorXd& s, Eigen::VectorXd& y,
                      Eigen::VectorXd& bs);

}  // namespace stance::sqp
