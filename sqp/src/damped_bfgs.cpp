#include "damped_bfgs.hpp"

#include <cmath>

namespace stance::sqp {

bool dampedBfgsUpdate(Eigen::MatrixXd& hessian, const Eigen::VectorXd& s, Eigen::VectorXd& y,
                      Eigen::VectorXd& bs) {
  bs.noalias() = hessian * s;
  const double sBs = s.dot(bs);
  if (!(sBs > 1e-300) || !std::isfinite(sBs)) return false;
  double sy = s.dot(y);
  if (sy < 0.2 * sBs) {
    const double theta = 0.8 * sBs / (sBs - sy);
    y = theta * y + (1.0 - theta) * bs;
    sy = s.dot(y);
  }
  if (!(sy > 0.0) || !y.allFinite()) return false;
  hessian.noalias() -= (1.0 / sBs) * bs * bs.transpose();
  hessian.noalias() += (1.0 / sy) * y * y.transpose();
  return hessian.allFinite();
}

}  // namespace stance::sqp
