#include "nnls.hpp"

#include <limits>
#include <vector>

namespace stance::planner::detail {
namespace {

// Least squares on the passive columns; zero elsewhere.
Eigen::VectorXd passiveSolution(const Eigen::MatrixXd& a, const Eigen::VectorXd& b, const std::vector<int>& passive) {
  Eigen::MatrixXd columns(a.rows(), static_cast<Eigen::Index>(passive.size()));
  for (std::size_t k = 0; k < passive.size(); ++k) columns.col(static_cast<Eigen::Index>(k)) = a.col(passive[k]);
  const Eigen::VectorXd z = columns.colPivHouseholderQr().solve(b);
  Eigen::VectorXd full = Eigen::VectorXd::Zero(a.cols());
  for (std::size_t k = 0; k < passive.size(); ++k) full[passive[k]] = z[static_cast<Eigen::Index>(k)];
  return full;
}

}  // namespace

NnlsResult solveNnls(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = a.cols();
  NnlsResult result;
  result.x = Eigen::VectorXd::Zero(n);
  std::vector<bool> isPassive(static_cast<std::size_t>(n), false);
  std::vector<int> passive;
  // Dual tolerance relative to the data's scale.
  const double tolerance = 1e-12 * (1.0 + a.cwiseAbs().maxCoeff()) * (1.0 + b.cwiseAbs().maxCoeff()) * static_cast<double>(n);
  const int limit = 3 * static_cast<int>(n) + 10;
  int iterations = 0;
  for (; iterations < limit; ++iterations) {
    const Eigen::VectorXd dual = a.transpose() * (b - a * result.x);
    Eigen::Index best = -1;
    double bestValue = tolerance;
    for (Eigen::Index j = 0; j < n; ++j) {
      if (!isPassive[static_cast<std::size_t>(j)] && dual[j] > bestValue) {
        bestValue = dual[j];
        best = j;
      }
    }
    if (best < 0) break;  // Kuhn-Tucker conditions hold
    isPassive[static_cast<std::size_t>(best)] = true;
    passive.push_back(static_cast<int>(best));
    for (int inner = 0; inner <= limit; ++inner) {
      const Eigen::VectorXd z = passiveSolution(a, b, passive);
      double step = 1.0;
      bool blocked = false;
      for (const int j : passive) {
        if (z[j] <= 0.0) {
          const double gap = result.x[j] - z[j];
          const double ratio = gap > 0.0 ? result.x[j] / gap : 0.0;
          if (!blocked || ratio < step) step = ratio;
          blocked = true;
        }
      }
      if (!blocked) {
        result.x = z;
        break;
      }
      result.x += step * (z - result.x);
      // Columns driven to zero leave the passive set.
      std::vector<int> kept;
      for (const int j : passive) {
        if (result.x[j] > 1e-15) {
          kept.push_back(j);
        } else {
          result.x[j] = 0.0;
          isPassive[static_cast<std::size_t>(j)] = false;
        }
      }
      passive.swap(kept);
      if (passive.empty()) break;
    }
  }
  result.converged = iterations < limit;
  result.residual = (a * result.x - b).norm();
  return result;
}

}  // namespace stance::planner::detail
