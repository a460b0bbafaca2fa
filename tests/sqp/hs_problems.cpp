#include "hs_problems.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace stance::sqp::hs {

namespace {

Vector toVector(const std::vector<double>& values) {
  return Eigen::Map<const Vector>(values.data(), static_cast<Eigen::Index>(values.size()));
}

void validate(const HsDefinition& d) {
  const auto n = static_cast<std::size_t>(d.dimensions.variables);
  auto fail = [&](const char* what) {
    throw std::invalid_argument("Hock-Schittkowski problem " + d.name + ": " + what);
  };
  if (d.evaluate == nullptr) fail("has no evaluation function");
  if (d.start.size() != n) fail("start point size differs from the number of variables");
  if (!d.lower.empty() && d.lower.size() != n) fail("lower bound size differs from the number of variables");
  if (!d.upper.empty() && d.upper.size() != n) fail("upper bound size differs from the number of variables");
  if (!d.optimalPoint.empty() && d.optimalPoint.size() != n)
    fail("optimal point size differs from the number of variables");
  if (!std::isfinite(d.optimalObjective)) fail("has no published optimal objective");
}

}  // namespace

HsProblem::HsProblem(HsDefinition definition) : definition_(std::move(definition)) {
  validate(definition_);
  lambdaG_.setZero(definition_.dimensions.inequalities);
}

Vector HsProblem::start() const { return toVector(definition_.start); }

Vector HsProblem::optimalPoint() const { return toVector(definition_.optimalPoint); }

void HsProblem::bounds(Eigen::Ref<Vector> lower, Eigen::Ref<Vector> upper) const {
  if (definition_.lower.empty()) {
    lower.setConstant(-kInfinity);
  } else {
    lower = toVector(definition_.lower);
  }
  if (definition_.upper.empty()) {
    upper.setConstant(kInfinity);
  } else {
    upper = toVector(definition_.upper);
  }
}

bool HsProblem::evaluate(const Eigen::Ref<const Vector>& x, bool derivatives, Evaluation& out) {
  if (derivatives) {
    out.objectiveGradient.setZero();
    out.equalityJacobian.setZero();
    out.inequalityJacobian.setZero();
  }
  definition_.evaluate(x, derivatives, out);
  // Book: g(x) >= 0. stance: c_I(x) = -g(x) <= 0.
  out.inequalities = -out.inequalities;
  if (derivatives) out.inequalityJacobian = -out.inequalityJacobian;
  return true;
}

bool HsProblem::lagrangianHessian(const Eigen::Ref<const Vector>& x, double sigma,
                                  const Eigen::Ref<const Vector>& lambdaE,
                                  const Eigen::Ref<const Vector>& lambdaI,
                                  Eigen::Ref<Eigen::MatrixXd> hessian) {
  if (definition_.hessian == nullptr) return false;
  // lambdaI' c_I = lambdaI' (-g) = (-lambdaI)' g.
  lambdaG_ = -lambdaI;
  hessian.setZero();
  definition_.hessian(x, sigma, lambdaE, lambdaG_, hessian);
  for (Eigen::Index j = 1; j < hessian.cols(); ++j) {
    for (Eigen::Index i = 0; i < j; ++i) hessian(i, j) = hessian(j, i);
  }
  return true;
}

OptimumCheck checkAgainstOptimum(HsProblem& problem, const Eigen::Ref<const Vector>& x) {
  const Dimensions d = problem.dimensions();
  Evaluation e;
  e.resize(d);
  OptimumCheck check;
  problem.evaluate(x, false, e);
  Vector lower(d.variables), upper(d.variables);
  problem.bounds(lower, upper);
  double violation = 0.0;
  for (int i = 0; i < d.variables; ++i) {
    violation = std::max({violation, lower[i] - x[i], x[i] - upper[i]});
  }
  if (d.equalities > 0) violation = std::max(violation, e.equalities.cwiseAbs().maxCoeff());
  if (d.inequalities > 0) violation = std::max(violation, e.inequalities.maxCoeff());
  const double fStar = problem.optimalObjective();
  check.objective = e.objective;
  check.objectiveError = std::abs(e.objective - fStar);
  check.maxViolation = violation;
  const double objectiveTolerance =
      std::max(kObjectiveRelativeTolerance * std::abs(fStar), kObjectiveAbsoluteTolerance);
  // Written so that a NaN anywhere fails the check.
  check.solved = check.objectiveError <= objectiveTolerance && violation <= kFeasibilityTolerance &&
                 x.allFinite();
  return check;
}

std::vector<HsDefinition> allDefinitions() {
  std::vector<HsDefinition> out;
  appendProblems001To024(out);
  appendProblems026To053(out);
  appendProblems056To119(out);
  return out;
}

std::vector<std::unique_ptr<HsProblem>> allProblems() {
  std::vector<std::unique_ptr<HsProblem>> problems;
  for (auto& d : allDefinitions()) problems.push_back(std::make_unique<HsProblem>(std::move(d)));
  return problems;
}

std::vector<std::string> allNames() {
  std::vector<std::string> names;
  for (const auto& d : allDefinitions()) names.push_back(d.name);
  return names;
}

std::unique_ptr<HsProblem> makeProblem(const std::string& name) {
  for (auto& d : allDefinitions()) {
    if (d.name == name) return std::make_unique<HsProblem>(std::move(d));
  }
  return nullptr;
}

}  // namespace stance::sqp::hs
