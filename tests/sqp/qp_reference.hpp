#pragma once
// Dense references for QP tests: a KKT-condition checker and a brute-force solver
// that enumerates every active set of a small QP.
#include <stance/sqp/test_problems.hpp>

#include <Eigen/LU>
#include <cmath>
#include <random>

namespace stance::sqp::testing {

struct KktErrors {
  double primal = 0.0, stationarity = 0.0, complementarity = 0.0, dualSign = 0.0;
  double worst() const { return std::max({primal, stationarity, complementarity, dualSign}); }
};

// Residuals of the KKT conditions of `qp` at (x, y_E, y_I, z_x) (qp.hpp convention).
inline KktErrors kktErrors(const OwnedQp& qp, const QpResult& r) {
  KktErrors e;
  const Vector& x = r.x;
  const Vector stationarity = qp.hessian * x + qp.gradient +
                              qp.equalityRows.transpose() * r.equalityMultipliers +
                              qp.inequalityRows.transpose() * r.inequalityMultipliers +
                              r.boundMultipliers;
  e.stationarity = stationarity.cwiseAbs().maxCoeff();
  if (qp.equalityRows.rows() > 0)
    e.primal = (qp.equalityRows * x - qp.equalityValues).cwiseAbs().maxCoeff();
  auto side = [&e](double value, double lower, double upper, double multiplier) {
    e.primal = std::max({e.primal, lower - value, value - upper});
    // y > 0 only at the upper side, y < 0 only at the lower side.
    if (multiplier > 0) e.complementarity = std::max(e.complementarity, multiplier * (upper - value));
    if (multiplier < 0) e.complementarity = std::max(e.complementarity, -multiplier * (value - lower));
    if (multiplier > 0 && std::isinf(upper)) e.dualSign = std::max(e.dualSign, multiplier);
    if (multiplier < 0 && std::isinf(lower)) e.dualSign = std::max(e.dualSign, -multiplier);
  };
  const Vector ax = qp.inequalityRows * x;
  for (int i = 0; i < ax.size(); ++i)
    side(ax[i], qp.inequalityLower[i], qp.inequalityUpper[i], r.inequalityMultipliers[i]);
  for (int k = 0; k < x.size(); ++k)
    side(x[k], qp.lowerBounds[k], qp.upperBounds[k], r.boundMultipliers[k]);
  return e;
}

struct BruteForceResult {
  bool feasible = false;
  double objective = kInfinity;
  Vector x;
};

// Minimum over all active sets (each row/bound inactive, at lower or at upper) of
// the equality-constrained minimiser that is feasible. Exponential: tiny QPs only.
inline BruteForceResult bruteForce(const OwnedQp& qp) {
  const int n = static_cast<int>(qp.gradient.size());
  const int me = static_cast<int>(qp.equalityRows.rows());
  const int mi = static_cast<int>(qp.inequalityRows.rows());
  const int choices = mi + n;
  long combinations = 1;
  for (int i = 0; i < choices; ++i) combinations *= 3;
  BruteForceResult best;
  for (long code = 0; code < combinations; ++code) {
    std::vector<std::pair<Vector, double>> rows;
    long c = code;
    bool usable = true;
    for (int i = 0; i < choices && usable; ++i) {
      const int pick = static_cast<int>(c % 3);
      c /= 3;
      if (pick == 0) continue;
      Vector normal = Vector::Zero(n);
      double value = 0.0;
      if (i < mi) {
        normal = qp.inequalityRows.row(i).transpose();
        value = pick == 1 ? qp.inequalityLower[i] : qp.inequalityUpper[i];
      } else {
        normal[i - mi] = 1.0;
        value = pick == 1 ? qp.lowerBounds[i - mi] : qp.upperBounds[i - mi];
      }
      if (!std::isfinite(value)) usable = false;
      rows.emplace_back(normal, value);
    }
    if (!usable) continue;
    const int m = me + static_cast<int>(rows.size());
    if (m > n) continue;
    Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(n + m, n + m);
    Vector rhs = Vector::Zero(n + m);
    kkt.topLeftCorner(n, n) = qp.hessian;
    rhs.head(n) = -qp.gradient;
    for (int i = 0; i < m; ++i) {
      const Vector normal = i < me ? Vector(qp.equalityRows.row(i).transpose()) : rows[i - me].first;
      kkt.block(0, n + i, n, 1) = normal;
      kkt.block(n + i, 0, 1, n) = normal.transpose();
      rhs[n + i] = i < me ? qp.equalityValues[i] : rows[i - me].second;
    }
    Eigen::FullPivLU<Eigen::MatrixXd> lu(kkt);
    if (lu.rank() < n + m) continue;
    const Vector x = lu.solve(rhs).head(n);
    const double tol = 1e-9;
    bool feasible = true;
    if (me > 0) feasible = (qp.equalityRows * x - qp.equalityValues).cwiseAbs().maxCoeff() < tol;
    const Vector ax = qp.inequalityRows * x;
    for (int i = 0; i < mi && feasible; ++i)
      feasible = ax[i] >= qp.inequalityLower[i] - tol && ax[i] <= qp.inequalityUpper[i] + tol;
    for (int k = 0; k < n && feasible; ++k)
      feasible = x[k] >= qp.lowerBounds[k] - tol && x[k] <= qp.upperBounds[k] + tol;
    if (!feasible) continue;
    const double objective = 0.5 * x.dot(qp.hessian * x) + qp.gradient.dot(x);
    if (objective < best.objective) {
      best.feasible = true;
      best.objective = objective;
      best.x = x;
    }
  }
  return best;
}

// A small random strictly convex QP (dense rows); constraints may be infeasible
// when `allowInfeasible` (bounds and rows drawn without a common feasible point).
inline OwnedQp randomSmallQp(int n, int me, int mi, std::uint64_t seed, bool allowInfeasible = false) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  OwnedQp qp;
  Eigen::MatrixXd f(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) f(i, j) = normal(rng);
  qp.hessian = f.transpose() * f + 0.2 * Eigen::MatrixXd::Identity(n, n);
  qp.gradient.resize(n);
  for (int j = 0; j < n; ++j) qp.gradient[j] = 3.0 * normal(rng);
  Vector center(n);
  for (int j = 0; j < n; ++j) center[j] = allowInfeasible ? 0.0 : 0.3 * normal(rng);
  qp.equalityRows.resize(me, n);
  for (int i = 0; i < me; ++i)
    for (int j = 0; j < n; ++j) qp.equalityRows(i, j) = normal(rng);
  qp.equalityValues = qp.equalityRows * center;
  qp.inequalityRows.resize(mi, n);
  qp.inequalityLower.setConstant(mi, -kInfinity);
  qp.inequalityUpper.setConstant(mi, kInfinity);
  for (int i = 0; i < mi; ++i) {
    for (int j = 0; j < n; ++j) qp.inequalityRows(i, j) = normal(rng);
    const double value = qp.inequalityRows.row(i).dot(center);
    const double kind = uniform(rng);
    const double shift = allowInfeasible ? normal(rng) : 0.0;
    if (kind < 0.7) qp.inequalityUpper[i] = value + 0.2 * uniform(rng) + shift;
    if (kind > 0.3) qp.inequalityLower[i] = value - 0.2 * uniform(rng) + shift;
  }
  qp.lowerBounds.resize(n);
  qp.upperBounds.resize(n);
  for (int j = 0; j < n; ++j) {
    qp.lowerBounds[j] = uniform(rng) < 0.2 ? -kInfinity : center[j] - 0.5 * uniform(rng) - 0.05;
    qp.upperBounds[j] = uniform(rng) < 0.2 ? kInfinity : center[j] + 0.5 * uniform(rng) + 0.05;
  }
  return qp;
}

}  // namespace stance::sqp::testing
