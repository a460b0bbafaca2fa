// Generator of humanoid-shaped QPs (QP36): rows = free flyer + one limb chain.
#include <stance/sqp/test_problems.hpp>

#include <random>

namespace stance::sqp {

namespace {

constexpr int kFreeFlyer = 6;

// Columns of limb `limb` when the non-free-flyer columns are split evenly.
void limbColumns(int variables, int limbs, int limb, int& begin, int& end) {
  const int rest = variables - kFreeFlyer;
  begin = kFreeFlyer + rest * limb / limbs;
  end = kFreeFlyer + rest * (limb + 1) / limbs;
}

void fillStructuredRow(Eigen::Ref<Vector> row, int limb, int limbs, std::mt19937_64& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  row.setZero();
  const int n = static_cast<int>(row.size());
  for (int j = 0; j < std::min(kFreeFlyer, n); ++j) row[j] = normal(rng);
  int begin = 0, end = 0;
  limbColumns(n, limbs, limb, begin, end);
  for (int j = begin; j < end; ++j) row[j] = normal(rng);
}

}  // namespace

OwnedQp makeHumanoidLikeQp(const HumanoidLikeQpOptions& o) {
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const int n = o.variables;
  const int limbs = std::max(1, o.limbs);
  OwnedQp qp;
  Vector row(n);

  // Hessian.
  if (o.denseHessian) {
    Eigen::MatrixXd factor(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) factor(i, j) = normal(rng);
    qp.hessian = factor.transpose() * factor / n + 0.1 * Eigen::MatrixXd::Identity(n, n);
  } else {
    qp.hessian = 0.1 * Eigen::MatrixXd::Identity(n, n);
    for (int r = 0; r < 2 * n; ++r) {
      fillStructuredRow(row, r % limbs, limbs, rng);
      qp.hessian.noalias() += row * row.transpose() / n;
    }
  }

  // A strictly feasible point everything is built around.
  Vector feasible(n);
  for (int j = 0; j < n; ++j) feasible[j] = 0.5 * normal(rng);

  qp.equalityRows.setZero(o.equalities, n);
  for (int i = 0; i < o.equalities; ++i) {
    fillStructuredRow(row, i % limbs, limbs, rng);
    qp.equalityRows.row(i) = row.transpose();
  }
  qp.equalityValues = qp.equalityRows * feasible;

  qp.inequalityRows.setZero(o.inequalities, n);
  qp.inequalityLower.setConstant(o.inequalities, -kInfinity);
  qp.inequalityUpper.setConstant(o.inequalities, kInfinity);
  for (int i = 0; i < o.inequalities; ++i) {
    fillStructuredRow(row, i % limbs, limbs, rng);
    qp.inequalityRows.row(i) = row.transpose();
    const double value = row.dot(feasible);
    const double kind = uniform(rng);
    if (kind < 0.4 || kind >= 0.7) qp.inequalityUpper[i] = value + 0.05 + uniform(rng);
    if (kind >= 0.4) qp.inequalityLower[i] = value - 0.05 - uniform(rng);
  }

  qp.lowerBounds.resize(n);
  qp.upperBounds.resize(n);
  for (int j = 0; j < n; ++j) {
    // Free-flyer translation/rotation unbounded in practice: wide bounds.
    const double width = j < kFreeFlyer ? 10.0 : 0.5 + uniform(rng);
    qp.lowerBounds[j] = feasible[j] - width;
    qp.upperBounds[j] = feasible[j] + width;
  }

  // Pull towards a far target so that several constraints become active.
  Vector target(n);
  for (int j = 0; j < n; ++j) target[j] = feasible[j] + o.targetSpread * normal(rng);
  qp.gradient = -(qp.hessian * target);
  return qp;
}

OwnedQp makeHumanoidLikeQp(int variables, int equalities, int inequalities, std::uint64_t seed) {
  HumanoidLikeQpOptions options;
  options.variables = variables;
  options.equalities = equalities;
  options.inequalities = inequalities;
  options.seed = seed;
  return makeHumanoidLikeQp(options);
}

}  // namespace stance::sqp
