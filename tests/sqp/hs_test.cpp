// Checks the Hock-Schittkowski transcriptions against themselves and the book:
// analytic derivatives against central differences, the published optimum feasible
// with the published objective, the published f(x0) reproduced.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "allocation_counter.hpp"
#include "hs_problems.hpp"

namespace stance::sqp::hs {
namespace {

std::string testName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

// Column j of the Jacobian of `values` at x, by central differences.
template <class Values>
Vector centralDifference(Values&& values, const Vector& x, int j) {
  const double h = 1e-6 * std::max(1.0, std::abs(x[j]));
  Vector plus = x, minus = x;
  plus[j] += h;
  minus[j] -= h;
  return (values(plus) - values(minus)) / (2.0 * h);
}

class HsTranscription : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    problem_ = makeProblem(GetParam());
    ASSERT_NE(problem_, nullptr);
    dims_ = problem_->dimensions();
    values_.resize(dims_);
    lower_.resize(dims_.variables);
    upper_.resize(dims_.variables);
    problem_->bounds(lower_, upper_);
  }

  Evaluation evaluateAt(const Vector& x, bool derivatives) {
    Evaluation e;
    e.resize(dims_);
    EXPECT_TRUE(problem_->evaluate(x, derivatives, e));
    return e;
  }

  // Stacked values (f, c_E, c_I) at x, for finite differences.
  Vector stackedValues(const Vector& x) {
    const Evaluation e = evaluateAt(x, false);
    Vector v(1 + dims_.equalities + dims_.inequalities);
    v << e.objective, e.equalities, e.inequalities;
    return v;
  }

  // Compares every analytic derivative at x with a central difference.
  void expectDerivativesMatch(const Vector& x, const char* where) {
    const Evaluation e = evaluateAt(x, true);
    const int n = dims_.variables, rows = 1 + dims_.equalities + dims_.inequalities;
    Eigen::MatrixXd analytic(rows, n);
    analytic << e.objectiveGradient.transpose(), e.equalityJacobian, e.inequalityJacobian;
    const Vector atX = stackedValues(x);
    for (int j = 0; j < n; ++j) {
      const Vector numeric = centralDifference([this](const Vector& y) { return stackedValues(y); }, x, j);
      for (int i = 0; i < rows; ++i) {
        // Central differences are accurate to O(h^2 f''') plus rounding O(eps |f| / h).
        const double scale = std::max({1.0, std::abs(numeric[i]), std::abs(atX[i]) * 1e-4});
        EXPECT_NEAR(analytic(i, j), numeric[i], 2e-5 * scale)
            << where << ": row " << i << " (0 = objective, then equalities, then inequalities), column " << j;
      }
    }
  }

  // A point near `x`, inside the bounds, on which every function is defined.
  Vector perturbedInside(const Vector& x, std::mt19937& rng) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Vector y(x.size());
    for (int i = 0; i < x.size(); ++i) {
      const double span = 0.05 * std::max(0.1, std::abs(x[i]));
      // Stay clear of the bounds by more than the finite-difference step.
      const double lo = std::isfinite(lower_[i]) ? lower_[i] + 1e-4 * std::max(1.0, std::abs(lower_[i])) : -kInfinity;
      const double hi = std::isfinite(upper_[i]) ? upper_[i] - 1e-4 * std::max(1.0, std::abs(upper_[i])) : kInfinity;
      y[i] = std::clamp(x[i] + span * unit(rng), lo, hi);
    }
    return y;
  }

  std::unique_ptr<HsProblem> problem_;
  Dimensions dims_;
  Evaluation values_;
  Vector lower_, upper_;
};

TEST_P(HsTranscription, SizesAreConsistent) {
  const HsDefinition& d = problem_->definition();
  EXPECT_EQ(static_cast<int>(d.start.size()), dims_.variables);
  EXPECT_GE(dims_.variables, 1);
  for (int i = 0; i < dims_.variables; ++i) EXPECT_LE(lower_[i], upper_[i]) << "variable " << i;
}

TEST_P(HsTranscription, ReproducesPublishedStartObjective) {
  const double published = problem_->definition().startObjective;
  if (std::isnan(published)) GTEST_SKIP() << "the book gives no f(x0) that was transcribed";
  const Evaluation e = evaluateAt(problem_->start(), false);
  // The book prints f(x0) to six significant digits.
  EXPECT_NEAR(e.objective, published, 5e-6 * std::max(1.0, std::abs(published)));
}

TEST_P(HsTranscription, DerivativesMatchCentralDifferences) {
  // The start clamped into the bounds (some published starts lie outside them,
  // and some functions are undefined there, e.g. x^-0.71 at x <= 0).
  Vector start = problem_->start().cwiseMax(lower_).cwiseMin(upper_);
  std::mt19937 rng(7);
  expectDerivativesMatch(perturbedInside(start, rng), "near the start");
  const Vector optimum = problem_->optimalPoint();
  if (optimum.size() > 0) expectDerivativesMatch(perturbedInside(optimum, rng), "near the optimum");
}

TEST_P(HsTranscription, PublishedOptimumIsFeasibleWithPublishedObjective) {
  const Vector xStar = problem_->optimalPoint();
  if (xStar.size() == 0) GTEST_SKIP() << "the book gives no optimal point";
  const double accuracy = problem_->definition().optimalPointAccuracy;
  const Evaluation e = evaluateAt(xStar, true);
  // Rounding x* to the printed digits moves every function by about |gradient| |x*| accuracy.
  const double xScale = std::max(1.0, xStar.lpNorm<Eigen::Infinity>());
  const double roundingF = e.objectiveGradient.lpNorm<1>() * xScale * accuracy;
  const double fStar = problem_->optimalObjective();
  EXPECT_NEAR(e.objective, fStar, roundingF + std::max(1e-8, 1e-8 * std::abs(fStar)));
  for (int i = 0; i < dims_.variables; ++i) {
    const double slack = accuracy * std::max(1.0, std::abs(xStar[i]));
    EXPECT_GE(xStar[i], lower_[i] - slack) << "variable " << i;
    EXPECT_LE(xStar[i], upper_[i] + slack) << "variable " << i;
  }
  for (int i = 0; i < dims_.equalities; ++i) {
    const double rounding = e.equalityJacobian.row(i).lpNorm<1>() * xScale * accuracy + 1e-9;
    EXPECT_NEAR(e.equalities[i], 0.0, rounding) << "equality " << i;
  }
  for (int i = 0; i < dims_.inequalities; ++i) {
    const double rounding = e.inequalityJacobian.row(i).lpNorm<1>() * xScale * accuracy + 1e-9;
    EXPECT_LE(e.inequalities[i], rounding) << "inequality " << i;
  }
}

// The solver's zero-allocation guarantee can only hold if the problem keeps it too.
TEST_P(HsTranscription, EvaluationAllocatesNothing) {
  const Vector x = problem_->start().cwiseMax(lower_).cwiseMin(upper_);
  Evaluation e;
  e.resize(dims_);
  stance::testing::AllocationScope scope;
  problem_->evaluate(x, false, e);
  problem_->evaluate(x, true, e);
  EXPECT_EQ(scope.allocations(), 0u);
}

// Only the problems that carry an exact Hessian.
std::vector<std::string> namesWithHessian() {
  std::vector<std::string> names;
  for (const auto& d : allDefinitions()) {
    if (d.hessian != nullptr) names.push_back(d.name);
  }
  return names;
}

class HsHessian : public HsTranscription {};

// Every exact Hessian against central differences of the Lagrangian's gradient, near
// the start and near the optimum (perturbed, so that no term vanishes by symmetry),
// with multipliers of both signs: every term of every constraint is weighed.
TEST_P(HsHessian, MatchesDifferencedLagrangianGradient) {
  ASSERT_TRUE(problem_->hasHessian());
  const int n = dims_.variables;
  const double sigma = 0.7;
  const Vector lambdaE = Vector::LinSpaced(dims_.equalities, -0.9, 1.1);
  const Vector lambdaI = Vector::LinSpaced(dims_.inequalities, 1.5, -0.5);
  auto lagrangianGradient = [&](const Vector& y) {
    const Evaluation e = evaluateAt(y, true);
    Vector g = sigma * e.objectiveGradient;
    g += e.equalityJacobian.transpose() * lambdaE;
    g += e.inequalityJacobian.transpose() * lambdaI;
    return g;
  };
  std::mt19937 rng(11);
  std::vector<Vector> points{perturbedInside(problem_->start().cwiseMax(lower_).cwiseMin(upper_), rng)};
  if (problem_->optimalPoint().size() > 0) points.push_back(perturbedInside(problem_->optimalPoint(), rng));
  for (const Vector& x : points) {
    Eigen::MatrixXd hessian(n, n);
    ASSERT_TRUE(problem_->lagrangianHessian(x, sigma, lambdaE, lambdaI, hessian));
    for (int j = 0; j < n; ++j) {
      const Vector column = centralDifference(lagrangianGradient, x, j);
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(hessian(i, j), column[i], 1e-5 * std::max(1.0, std::abs(column[i])))
            << "(" << i << ", " << j << ") at " << x.transpose();
      }
    }
  }
}

// The solver's zero-allocation guarantee covers exact-Hessian solves only if the
// problem's Hessian allocates nothing either.
TEST_P(HsHessian, AllocatesNothing) {
  const int n = dims_.variables;
  const Vector x = problem_->start().cwiseMax(lower_).cwiseMin(upper_);
  const Vector lambdaE = Vector::Ones(dims_.equalities), lambdaI = Vector::Ones(dims_.inequalities);
  Eigen::MatrixXd hessian(n, n);
  stance::testing::AllocationScope scope;
  problem_->lagrangianHessian(x, 1.0, lambdaE, lambdaI, hessian);
  EXPECT_EQ(scope.allocations(), 0u);
}

INSTANTIATE_TEST_SUITE_P(All, HsTranscription, ::testing::ValuesIn(allNames()), testName);
INSTANTIATE_TEST_SUITE_P(WithHessian, HsHessian, ::testing::ValuesIn(namesWithHessian()), testName);

TEST(HsRegistry, HasAtLeastFortyFiveDistinctProblemsIncludingHs071) {
  const std::vector<std::string> names = allNames();
  EXPECT_GE(names.size(), 45u);
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  EXPECT_NE(std::find(names.begin(), names.end(), "HS071"), names.end());
  EXPECT_EQ(makeProblem("HS999"), nullptr);
}

TEST(HsRegistry, CoversEveryKindOfConstraint) {
  int boundsOnly = 0, inequalityOnly = 0, equalityOnly = 0, mixed = 0;
  for (const auto& d : allDefinitions()) {
    const bool eq = d.dimensions.equalities > 0, in = d.dimensions.inequalities > 0;
    boundsOnly += !eq && !in;
    inequalityOnly += !eq && in;
    equalityOnly += eq && !in;
    mixed += eq && in;
  }
  EXPECT_GE(boundsOnly, 5);
  EXPECT_GE(inequalityOnly, 10);
  EXPECT_GE(equalityOnly, 10);
  EXPECT_GE(mixed, 5);
}

TEST(HsProblem, NegatesBookInequalities) {
  // HS071: book g = x1 x2 x3 x4 - 25 >= 0, so c_I = 25 - x1 x2 x3 x4 <= 0.
  auto problem = makeProblem("HS071");
  Evaluation e;
  e.resize(problem->dimensions());
  const Vector x = problem->start();
  ASSERT_TRUE(problem->evaluate(x, true, e));
  EXPECT_DOUBLE_EQ(e.inequalities[0], 25.0 - 25.0);
  EXPECT_DOUBLE_EQ(e.inequalityJacobian(0, 0), -25.0);
  EXPECT_DOUBLE_EQ(e.objective, 16.0);
}

TEST(HsProblem, CheckAgainstOptimumAcceptsTheOptimumAndRejectsTheStart) {
  auto problem = makeProblem("HS035");
  EXPECT_TRUE(checkAgainstOptimum(*problem, problem->optimalPoint()).solved);
  EXPECT_FALSE(checkAgainstOptimum(*problem, problem->start()).solved);
  Vector bad = problem->optimalPoint();
  bad[0] = std::nan("");
  EXPECT_FALSE(checkAgainstOptimum(*problem, bad).solved);
}

}  // namespace
}  // namespace stance::sqp::hs
