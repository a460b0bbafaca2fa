// The SQP driver with the problem's exact Lagrangian Hessian (HessianMode::Exact /
// Automatic): the same optima as the quasi-Newton model in fewer iterations,
// quadratic local convergence, indefinite Hessians (shifted or replaced by the
// quasi-Newton model), and Hessian callbacks that fail or throw.
#include <gtest/gtest.h>
#include <stance/sqp/solver.hpp>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "hs_problems.hpp"
#include "hs_solver_settings.hpp"

namespace stance::sqp {
namespace {

Settings withHessian(HessianMode mode) {
  Settings settings = hs::hsSolverSettings();
  settings.hessian = mode;
  return settings;
}

// From the standard start the exact model goes where the quasi-Newton one goes, but
// for HS002: Newton's steps from (-2, 1.5) follow the valley to the local minimum
// (-1.2234, 1.5) of f on the bound x2 = 1.5, f = 4.9412 (SLSQP ends there too);
// the quasi-Newton model's first, steepest-descent-like steps leave the valley.
// HS016 and HS020 reach the local minima hs_solve_test.cpp holds the quasi-Newton
// model to.
TEST(SqpExactHessian, SameOptimaInFewerIterationsOnTheHsSet) {
  int exactIterations = 0, quasiNewtonIterations = 0, problems = 0;
  for (const auto& problem : hs::allProblems()) {
    if (!problem->hasHessian()) continue;
    ++problems;
    Solver exact(withHessian(HessianMode::Exact));
    const Result& r = exact.solve(*problem, problem->start());
    EXPECT_EQ(r.status, Status::Converged) << problem->name() << ": " << r.briefReport();
    const hs::OptimumCheck check = hs::checkAgainstOptimum(*problem, r.x);
    Solver quasiNewton(withHessian(HessianMode::QuasiNewton));
    const Result& q = quasiNewton.solve(*problem, problem->start());
    const hs::OptimumCheck reference = hs::checkAgainstOptimum(*problem, q.x);
    if (problem->name() == "HS002") {
      EXPECT_NEAR(check.objective, 4.94122931798, 1e-8) << r.briefReport();
      EXPECT_TRUE(reference.solved);
    } else {
      EXPECT_NEAR(check.objective, reference.objective, 1e-6 * std::max(1.0, std::abs(reference.objective)))
          << problem->name() << ": " << r.briefReport();
      EXPECT_EQ(check.solved, reference.solved) << problem->name();
    }
    exactIterations += r.iterations;
    quasiNewtonIterations += q.iterations;
  }
  EXPECT_GE(problems, 75);
  // Measured: 570 against 967 on 77 problems (sqp/README.md).
  EXPECT_LT(exactIterations, 0.7 * quasiNewtonIterations)
      << exactIterations << " exact-Hessian iterations, " << quasiNewtonIterations << " quasi-Newton";
}

// Near the solution the steps are Newton's: the error is squared from one iterate to
// the next. Iterate k is read back as the result of a solve capped at k iterations;
// the errors are relative to a solution computed to round-off.
TEST(SqpExactHessian, ConvergesQuadraticallyNearTheSolution) {
  for (const char* name : {"HS043", "HS063", "HS071", "HS072"}) {
    std::unique_ptr<hs::HsProblem> problem = hs::makeProblem(name);
    Settings settings = withHessian(HessianMode::Exact);
    settings.optimalityTolerance = settings.complementarityTolerance = 1e-15;
    settings.feasibilityTolerance = 1e-15;
    settings.maxIterations = 100;
    Solver solver(settings);
    const Vector solution = solver.solve(*problem, problem->start()).x;
    const double scale = std::max(1.0, solution.norm());
    solver.settings() = withHessian(HessianMode::Exact);
    const int iterations = solver.solve(*problem, problem->start()).iterations;
    std::vector<double> errors;
    for (int k = 0; k <= iterations; ++k) {
      solver.settings().maxIterations = k;
      errors.push_back((solver.solve(*problem, problem->start()).x - solution).norm() / scale);
    }
    // e_{k+1} <= C e_k^2 once e_k is small, down to round-off (measured: C = 0.7 to 1.4;
    // the quasi-Newton model's superlinear steps have e_{k+1} / e_k^2 growing without bound).
    int quadratic = 0;
    for (std::size_t k = 0; k + 1 < errors.size(); ++k) {
      if (errors[k] > 1e-2 || errors[k + 1] < 1e-14) continue;
      EXPECT_LE(errors[k + 1], 2.0 * errors[k] * errors[k]) << name << " iterate " << k;
      ++quadratic;
    }
    EXPECT_GE(quadratic, 2) << name;
  }
}

// f = -x1 x2 x3 has an indefinite Hessian everywhere (HS036, HS037; linear constraints).
// Shifted as far as it takes, or replaced by the quasi-Newton model beyond
// maxHessianShift (the default), the solve reaches the optimum either way.
TEST(SqpExactHessian, IndefiniteHessianStillConverges) {
  for (const char* name : {"HS037", "HS063"}) {
    std::unique_ptr<hs::HsProblem> problem = hs::makeProblem(name);
    for (double maxShift : {1e-2, 1e6}) {
      Settings settings = withHessian(HessianMode::Exact);
      settings.maxHessianShift = maxShift;
      Solver solver(settings);
      const Result& r = solver.solve(*problem, problem->start());
      EXPECT_EQ(r.status, Status::Converged) << name << ", " << maxShift << ": " << r.briefReport();
      EXPECT_TRUE(hs::checkAgainstOptimum(*problem, r.x).solved) << name << ", " << maxShift << ": "
                                                                 << r.briefReport();
      // HS037's Lagrangian Hessian is indefinite at every point: with no limit on the
      // shift every QP has a shifted one; with the default limit every QP falls back.
      if (std::string(name) == "HS037") {
        EXPECT_EQ(r.exactHessianIterations > 0, maxShift > 1.0) << r.briefReport();
        EXPECT_EQ(r.hessianShift > 0.0, maxShift > 1.0) << r.briefReport();
      } else {
        EXPECT_GT(r.exactHessianIterations, 0) << r.briefReport();
      }
    }
  }
}

// A Hessian that makes even the linear-constraint QP non-convex from the first
// iteration, whatever the multipliers: -(x^2 + y^2) on a disc.
struct ConcaveOnDisc final : Problem {
  bool hessianFails = false, hessianThrows = false;
  Dimensions dimensions() const override { return {2, 0, 1}; }
  bool evaluate(const Eigen::Ref<const Vector>& x, bool, Evaluation& e) override {
    e.objective = -x.squaredNorm() + x[0];
    e.objectiveGradient = -2.0 * x;
    e.objectiveGradient[0] += 1.0;
    e.inequalities[0] = x.squaredNorm() - 1.0;
    e.inequalityJacobian.row(0) = 2.0 * x.transpose();
    return true;
  }
  bool hasHessian() const override { return true; }
  bool lagrangianHessian(const Eigen::Ref<const Vector>&, double sigma, const Eigen::Ref<const Vector>&,
                         const Eigen::Ref<const Vector>& lambdaI, Eigen::Ref<Eigen::MatrixXd> h) override {
    if (hessianThrows) throw std::runtime_error("no Hessian today");
    if (hessianFails) return false;
    h.setIdentity();
    h *= -2.0 * sigma + 2.0 * lambdaI[0];
    return true;
  }
};

// The optimum of ConcaveOnDisc is (-1, 0), f = -2, with lambda = 1.5.
TEST(SqpExactHessian, ConcaveObjectiveFromTheCentre) {
  ConcaveOnDisc problem;
  for (double maxShift : {1e-2, 1e6}) {
    Settings settings;
    settings.hessian = HessianMode::Exact;
    settings.maxHessianShift = maxShift;
    Solver solver(settings);
    const Result& r = solver.solve(problem, Vector::Constant(2, 0.1));
    EXPECT_EQ(r.status, Status::Converged) << r.briefReport();
    EXPECT_NEAR(r.x[0], -1.0, 1e-6) << r.briefReport();
    EXPECT_NEAR(r.x[1], 0.0, 1e-6) << r.briefReport();
    EXPECT_NEAR(r.inequalityMultipliers[0], 1.5, 1e-6);
  }
}

// A Hessian callback returning false leaves the iteration to the quasi-Newton model;
// one that throws ends the solve like a throwing evaluate().
TEST(SqpExactHessian, FailingOrThrowingHessian) {
  for (bool throws : {false, true}) {
    ConcaveOnDisc problem;
    problem.hessianFails = !throws;
    problem.hessianThrows = throws;
    Settings settings;
    settings.hessian = HessianMode::Exact;
    Solver solver(settings);
    const Result& r = solver.solve(problem, Vector::Constant(2, 0.1));
    EXPECT_TRUE(r.x.allFinite());
    EXPECT_EQ(r.exactHessianIterations, 0);
    if (throws) {
      EXPECT_EQ(r.status, Status::EvaluationError);
      EXPECT_EQ(r.message, "Problem::lagrangianHessian threw: no Hessian today");
    } else {
      EXPECT_EQ(r.status, Status::Converged) << r.briefReport();
      EXPECT_NEAR(r.x[0], -1.0, 1e-6);
    }
  }
}

TEST(SqpExactHessian, ExactModeNeedsAHessian) {
  std::unique_ptr<hs::HsProblem> withHessianProblem = hs::makeProblem("HS072");
  struct NoHessian final : Problem {
    Dimensions dimensions() const override { return {1, 0, 0}; }
    bool evaluate(const Eigen::Ref<const Vector>& x, bool, Evaluation& e) override {
      e.objective = x[0] * x[0];
      e.objectiveGradient[0] = 2.0 * x[0];
      return true;
    }
  } problem;
  Settings settings;
  settings.hessian = HessianMode::Exact;
  Solver solver(settings);
  EXPECT_EQ(solver.solve(problem, Vector::Ones(1)).status, Status::NumericalFailure);
  EXPECT_NE(solver.result().message.find("no Hessian"), std::string::npos);
  // Automatic uses the quasi-Newton model then.
  solver.settings().hessian = HessianMode::Automatic;
  EXPECT_EQ(solver.solve(problem, Vector::Ones(1)).status, Status::Converged);
  EXPECT_EQ(solver.result().exactHessianIterations, 0);
  EXPECT_TRUE(withHessianProblem->hasHessian());
  EXPECT_GT(solver.solve(*withHessianProblem, withHessianProblem->start()).exactHessianIterations, 0);
}

}  // namespace
}  // namespace stance::sqp
