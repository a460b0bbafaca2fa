// The SQP driver on small NLPs with known optima, infeasible problems and bad
// callbacks.
#include <gtest/gtest.h>
#include <stance/sqp/solver.hpp>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <stop_token>

namespace stance::sqp {
namespace {

// A problem from lambdas, recording whether every evaluated point kept the bounds.
struct LambdaProblem : Problem {
  Dimensions dims;
  Vector lower, upper;
  std::function<bool(const Vector&, Evaluation&)> body;
  bool boundsKept = true;
  int calls = 0;

  Dimensions dimensions() const override { return dims; }
  void bounds(Eigen::Ref<Vector> l, Eigen::Ref<Vector> u) const override {
    l = lower;
    u = upper;
  }
  bool evaluate(const Eigen::Ref<const Vector>& x, bool, Evaluation& out) override {
    ++calls;
    boundsKept = boundsKept && (x.array() >= lower.array()).all() && (x.array() <= upper.array()).all();
    return body(x, out);
  }
};

// A problem without bounds (tests set some afterwards).
LambdaProblem unbounded(Dimensions dims) {
  LambdaProblem p;
  p.dims = dims;
  p.lower = Vector::Constant(dims.variables, -kInfinity);
  p.upper = Vector::Constant(dims.variables, kInfinity);
  return p;
}

LambdaProblem rosenbrock(double lowerX, double upperX) {
  LambdaProblem p = unbounded({2, 0, 0});
  p.lower[0] = lowerX;
  p.upper[0] = upperX;
  p.body = [](const Vector& x, Evaluation& e) {
    const double a = x[1] - x[0] * x[0], b = 1.0 - x[0];
    e.objective = 100.0 * a * a + b * b;
    e.objectiveGradient << -400.0 * a * x[0] - 2.0 * b, 200.0 * a;
    return true;
  };
  return p;
}

// min x1 + x2  s.t.  x1^2 + x2^2 = 2: optimum (-1, -1), lambda = 1/2.
LambdaProblem circleEquality() {
  LambdaProblem p = unbounded({2, 1, 0});
  p.body = [](const Vector& x, Evaluation& e) {
    e.objective = x[0] + x[1];
    e.objectiveGradient << 1.0, 1.0;
    e.equalities[0] = x.squaredNorm() - 2.0;
    e.equalityJacobian << 2.0 * x[0], 2.0 * x[1];
    return true;
  };
  return p;
}

// min (x-2)^2 + (y-1)^2  s.t.  x^2 - y <= 0,  x + y <= 2: optimum (1, 1), lambda = (2/3, 2/3).
LambdaProblem parabolaInequalities() {
  LambdaProblem p = unbounded({2, 0, 2});
  p.body = [](const Vector& x, Evaluation& e) {
    e.objective = std::pow(x[0] - 2.0, 2) + std::pow(x[1] - 1.0, 2);
    e.objectiveGradient << 2.0 * (x[0] - 2.0), 2.0 * (x[1] - 1.0);
    e.inequalities << x[0] * x[0] - x[1], x[0] + x[1] - 2.0;
    e.inequalityJacobian << 2.0 * x[0], -1.0, 1.0, 1.0;
    return true;
  };
  return p;
}

// x^2 + y^2 <= 1 and x + y >= 3 have no common point.
LambdaProblem infeasibleDiscAndHalfPlane() {
  LambdaProblem p;
  p.dims = {2, 0, 2};
  p.lower = Vector::Constant(2, -10.0);
  p.upper = Vector::Constant(2, 10.0);
  p.body = [](const Vector& x, Evaluation& e) {
    e.objective = x[0] * x[0] + 2.0 * x[1];
    e.objectiveGradient << 2.0 * x[0], 2.0;
    e.inequalities << x.squaredNorm() - 1.0, 3.0 - x[0] - x[1];
    e.inequalityJacobian << 2.0 * x[0], 2.0 * x[1], -1.0, -1.0;
    return true;
  };
  return p;
}

// min (x1-1)(x1-2)(x1-3) + x3  s.t.  x3^2 >= x1^2 + x2^2,  x1^2 + x2^2 + x3^2 >= 4,
// 0 <= x1, 0 <= x2, x3 <= 5 (Hock & Schittkowski no. 33). f and c are even in x2:
// from a start with x2 = 0 no derivative points off that plane, where (0, 0, 2) is a
// KKT point but a saddle; the minimum is (0, sqrt 2, sqrt 2), f = sqrt 2 - 6.
LambdaProblem symmetricAtItsStart() {
  LambdaProblem p = unbounded({3, 0, 2});
  p.lower[0] = p.lower[1] = 0.0;
  p.upper[2] = 5.0;
  p.body = [](const Vector& x, Evaluation& e) {
    e.objective = (x[0] - 1.0) * (x[0] - 2.0) * (x[0] - 3.0) + x[2];
    e.objectiveGradient << 3.0 * x[0] * x[0] - 12.0 * x[0] + 11.0, 0.0, 1.0;
    e.inequalities << x[0] * x[0] + x[1] * x[1] - x[2] * x[2], 4.0 - x.squaredNorm();
    e.inequalityJacobian << 2.0 * x[0], 2.0 * x[1], -2.0 * x[2], -2.0 * x[0], -2.0 * x[1], -2.0 * x[2];
    return true;
  };
  return p;
}

// Powell's Maratos example (Nocedal & Wright, example 15.4): min 2(x1^2 + x2^2 - 1) - x1
// s.t. x1^2 + x2^2 = 1, optimum (1, 0). Near the solution the full SQP step raises
// the l1 merit although it converges quadratically.
LambdaProblem maratos() {
  LambdaProblem p = unbounded({2, 1, 0});
  p.body = [](const Vector& x, Evaluation& e) {
    e.objective = 2.0 * (x.squaredNorm() - 1.0) - x[0];
    e.objectiveGradient << 4.0 * x[0] - 1.0, 4.0 * x[1];
    e.equalities[0] = x.squaredNorm() - 1.0;
    e.equalityJacobian << 2.0 * x[0], 2.0 * x[1];
    return true;
  };
  return p;
}

// A posture-like NLP: two "configuration" variables in a curved valley and six
// "forces" f with a light regularisation eps/2 |f|^2, held by two rows linear in f
// (one bilinear in f and x): sum f = 1, sum f_i (x0 - i/5) = 0. d^2 L / df_i^2 = eps
// exactly, a thousand times below the valley's curvature.
struct ForcesProblem : Problem {
  static constexpr int kForces = 6;
  static constexpr double kEps = 1e-3;
  Vector hint = Vector::Zero(2 + kForces);
  bool give = false, throws = false;
  Dimensions dimensions() const override { return {2 + kForces, 2, 0}; }
  bool evaluate(const Eigen::Ref<const Vector>& x, bool, Evaluation& e) override {
    const auto f = x.tail<kForces>();
    const double a = x[1] - x[0] * x[0], b = x[0] - 0.5;
    e.objective = 10.0 * a * a + b * b + 0.5 * kEps * f.squaredNorm();
    e.objectiveGradient.setZero();
    e.objectiveGradient[0] = -40.0 * a * x[0] + 2.0 * b;
    e.objectiveGradient[1] = 20.0 * a;
    e.objectiveGradient.tail<kForces>() = kEps * f;
    e.equalities[0] = f.sum() - 1.0;
    e.equalities[1] = 0.0;
    e.equalityJacobian.setZero();
    for (int i = 0; i < kForces; ++i) {
      e.equalities[1] += f[i] * (x[0] - i / 5.0);
      e.equalityJacobian(0, 2 + i) = 1.0;
      e.equalityJacobian(1, 2 + i) = x[0] - i / 5.0;
      e.equalityJacobian(1, 0) += f[i];
    }
    return true;
  }
  bool knownCurvature(Eigen::Ref<Vector> d) const override {
    if (throws) throw std::runtime_error("no curvature today");
    d = hint;
    return give;
  }
};

TEST(SqpSolver, KnownCurvatureStartsTheModelAndSavesIterations) {
  const Vector x0 = (Vector(2 + ForcesProblem::kForces) << 1.5, 0.0, 0.3, 0.3, 0.3, 0.3, 0.3, 0.3).finished();
  ForcesProblem plain;
  Solver solver;
  const Result without = solver.solve(plain, x0);
  ASSERT_EQ(without.status, Status::Converged);
  ForcesProblem hinted;
  hinted.give = true;
  hinted.hint.tail<ForcesProblem::kForces>().setConstant(ForcesProblem::kEps);
  const Result with = solver.solve(hinted, x0);
  ASSERT_EQ(with.status, Status::Converged);
  EXPECT_LT((with.x - without.x).cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_NEAR(with.objective, without.objective, 1e-8);
  EXPECT_LT(with.iterations, without.iterations) << with.iterations << " vs " << without.iterations;
  // Entries that are no curvature (<= 0, NaN, infinite) count as unknown: all of
  // them is the plain run, bit for bit.
  ForcesProblem junk;
  junk.give = true;
  junk.hint << 0.0, -1.0, std::nan(""), kInfinity, -kInfinity, 0.0, -2.0, std::nan("");
  const Result same = solver.solve(junk, x0);
  EXPECT_EQ(same.iterations, without.iterations);
  EXPECT_EQ((same.x - without.x).cwiseAbs().maxCoeff(), 0.0);
}

TEST(SqpSolver, KnownCurvatureThatThrowsIsAnEvaluationError) {
  ForcesProblem p;
  p.throws = true;
  Solver solver;
  const Result& r = solver.solve(p, Vector::Constant(2 + ForcesProblem::kForces, 0.2));
  EXPECT_EQ(r.status, Status::EvaluationError);
  EXPECT_NE(r.message.find("no curvature today"), std::string::npos);
  EXPECT_TRUE(r.x.allFinite());
}

TEST(SqpSolver, StartOnASymmetryPlaneIsPushedOffIt) {
  LambdaProblem p = symmetricAtItsStart();
  Vector x0(3);
  x0 << 0.0, 0.0, 3.0;
  Solver pushed;
  const Result& r = pushed.solve(p, x0);
  ASSERT_EQ(r.status, Status::Converged) << r.briefReport();
  EXPECT_NEAR(r.objective, std::sqrt(2.0) - 6.0, 1e-7);
  EXPECT_TRUE(p.boundsKept);
  Settings asGiven;
  asGiven.boundPush = 0.0;
  Solver stuck(asGiven);
  const Result& saddle = stuck.solve(p, x0);
  EXPECT_NEAR(saddle.objective, -4.0, 1e-4);  // the saddle on x2 = 0
  EXPECT_EQ(saddle.x[1], 0.0);
}

TEST(SqpSolver, MaratosExampleConvergesWithAndWithoutTheCorrection) {
  LambdaProblem p = maratos();
  Vector x0(2);
  x0 << std::cos(0.5), std::sin(0.5);
  for (bool correction : {false, true}) {
    Settings settings;
    settings.secondOrderCorrection = correction;
    settings.optimalityTolerance = settings.feasibilityTolerance = 1e-10;
    Solver solver(settings);
    const Result& r = solver.solve(p, x0);
    ASSERT_EQ(r.status, Status::Converged) << r.briefReport();
    EXPECT_NEAR(r.x[0], 1.0, 1e-7);
    EXPECT_NEAR(r.x[1], 0.0, 1e-7);
    // Measured: 5 iterations with the correction, 14 without (backtracking).
    EXPECT_LE(r.iterations, correction ? 8 : 20) << r.briefReport();
  }
}

TEST(SqpSolver, UnconstrainedRosenbrock) {
  LambdaProblem p = rosenbrock(-kInfinity, kInfinity);
  Solver solver;
  const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{-1.2, 1.0}.data(), 2));
  ASSERT_EQ(r.status, Status::Converged) << r.briefReport();
  EXPECT_NEAR(r.x[0], 1.0, 1e-5);
  EXPECT_NEAR(r.x[1], 1.0, 1e-5);
  EXPECT_EQ(r.functionEvaluations, p.calls);
}

TEST(SqpSolver, RosenbrockWithBoundsKeepsEveryIterateInside) {
  for (int memory : {0, 5}) {
    LambdaProblem p = rosenbrock(-1.5, 0.5);
    Settings settings;
    settings.limitedMemory = memory;
    Solver solver(settings);
    const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{-1.2, 1.0}.data(), 2));
    ASSERT_EQ(r.status, Status::Converged) << r.briefReport();
    EXPECT_NEAR(r.x[0], 0.5, 1e-7);
    EXPECT_NEAR(r.x[1], 0.25, 1e-5);
    EXPECT_NEAR(r.objective, 0.25, 1e-7);
    EXPECT_GT(r.boundMultipliers[0], 0.0);  // upper bound active
    EXPECT_TRUE(p.boundsKept);
  }
}

TEST(SqpSolver, NonlinearEquality) {
  LambdaProblem p = circleEquality();
  Solver solver;
  const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{0.5, -1.5}.data(), 2));
  ASSERT_EQ(r.status, Status::Converged) << r.briefReport();
  EXPECT_NEAR(r.x[0], -1.0, 1e-6);
  EXPECT_NEAR(r.x[1], -1.0, 1e-6);
  EXPECT_NEAR(r.equalityMultipliers[0], 0.5, 1e-5);
  EXPECT_LE(r.feasibility, 1e-7);
}

TEST(SqpSolver, NonlinearInequalitiesFromInfeasibleStart) {
  for (int memory : {0, 3}) {
    LambdaProblem p = parabolaInequalities();
    Settings settings;
    settings.limitedMemory = memory;
    Solver solver(settings);
    const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{3.0, -1.0}.data(), 2));
    ASSERT_EQ(r.status, Status::Converged) << r.briefReport();
    EXPECT_NEAR(r.x[0], 1.0, 1e-6);
    EXPECT_NEAR(r.x[1], 1.0, 1e-6);
    EXPECT_NEAR(r.inequalityMultipliers[0], 2.0 / 3.0, 1e-5);
    EXPECT_NEAR(r.inequalityMultipliers[1], 2.0 / 3.0, 1e-5);
    EXPECT_LT(r.stationarity, 1e-6);
  }
}

TEST(SqpSolver, InfeasibleProblemIsReportedInfeasible) {
  LambdaProblem p = infeasibleDiscAndHalfPlane();
  Solver solver;
  const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{-2.0, 0.5}.data(), 2));
  EXPECT_EQ(r.status, Status::Infeasible) << r.briefReport();
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_GT(r.feasibility, 0.5);
  EXPECT_TRUE(p.boundsKept);
}

TEST(SqpSolver, NanAtTheStartIsAnEvaluationError) {
  LambdaProblem p = parabolaInequalities();
  p.body = [](const Vector&, Evaluation& e) {
    e.objective = std::numeric_limits<double>::quiet_NaN();
    return true;
  };
  Solver solver;
  const Result& r = solver.solve(p, Vector::Zero(2));
  EXPECT_EQ(r.status, Status::EvaluationError);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_TRUE(std::isfinite(r.objective));
}

TEST(SqpSolver, NanAlongTheWayBacktracksThenReports) {
  // Finite only for x0 < 0.5 while the optimum of the parabola problem is at x0 = 1:
  // the solver must stop with a status and a finite iterate, not a NaN.
  LambdaProblem p = parabolaInequalities();
  auto inner = p.body;
  p.body = [inner](const Vector& x, Evaluation& e) {
    const bool ok = inner(x, e);
    if (x[0] >= 0.5) e.objective = std::numeric_limits<double>::quiet_NaN();
    return ok;
  };
  Solver solver;
  const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{-1.0, 2.0}.data(), 2));
  EXPECT_NE(r.status, Status::Converged);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_LT(r.x[0], 0.5);
  EXPECT_TRUE(std::isfinite(r.objective));
}

TEST(SqpSolver, ExceptionIsAnEvaluationErrorWithItsMessage) {
  LambdaProblem p = circleEquality();
  auto inner = p.body;
  int calls = 0;
  p.body = [inner, &calls](const Vector& x, Evaluation& e) {
    if (++calls == 3) throw std::runtime_error("contact model exploded");
    return inner(x, e);
  };
  Solver solver;
  const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{0.5, -1.5}.data(), 2));
  EXPECT_EQ(r.status, Status::EvaluationError);
  EXPECT_NE(r.message.find("contact model exploded"), std::string::npos);
  EXPECT_NE(r.briefReport().find("evaluation error"), std::string::npos);
  EXPECT_TRUE(r.x.allFinite());
}

TEST(SqpSolver, FalseFromEvaluateAtTheStart) {
  LambdaProblem p = circleEquality();
  p.body = [](const Vector&, Evaluation&) { return false; };
  Solver solver;
  EXPECT_EQ(solver.solve(p, Vector::Zero(2)).status, Status::EvaluationError);
}

TEST(SqpSolver, IterationLimitAndBriefReport) {
  LambdaProblem p = rosenbrock(-kInfinity, kInfinity);
  Settings settings;
  settings.maxIterations = 3;
  Solver solver(settings);
  const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{-1.2, 1.0}.data(), 2));
  EXPECT_EQ(r.status, Status::IterationLimit);
  EXPECT_EQ(r.iterations, 3);
  const std::string report = r.briefReport();
  EXPECT_NE(report.find("iteration limit"), std::string::npos) << report;
  EXPECT_NE(report.find("3 iterations"), std::string::npos) << report;
}

TEST(SqpSolver, AStopRequestedBeforeTheSolveEndsItAtOnce) {
  LambdaProblem p = rosenbrock(-kInfinity, kInfinity);
  std::stop_source source;
  Solver solver;
  solver.setStopToken(source.get_token());
  const Vector x0 = Vector::Map(std::array<double, 2>{-1.2, 1.0}.data(), 2);
  EXPECT_EQ(solver.solve(p, x0).status, Status::Converged);  // not requested: unchanged
  source.request_stop();
  const Result& r = solver.solve(p, x0);
  EXPECT_EQ(r.status, Status::Interrupted);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_TRUE(r.x.allFinite());
  EXPECT_NE(r.briefReport().find("interrupted"), std::string::npos) << r.briefReport();
}

TEST(SqpSolver, AStopRequestedDuringTheSolveEndsItAtTheNextIteration) {
  LambdaProblem p = rosenbrock(-kInfinity, kInfinity);
  const auto body = p.body;
  std::stop_source source;
  // Rosenbrock from (-1.2, 1) takes about 30 iterations: requested at the 5th evaluation.
  p.body = [&](const Vector& x, Evaluation& out) {
    if (p.calls == 5) source.request_stop();
    return body(x, out);
  };
  Solver solver;
  solver.setStopToken(source.get_token());
  const Result& r = solver.solve(p, Vector::Map(std::array<double, 2>{-1.2, 1.0}.data(), 2));
  EXPECT_EQ(r.status, Status::Interrupted);
  EXPECT_LE(r.functionEvaluations, 5 + Settings{}.maxBacktracks);  // the iteration under way finishes
  EXPECT_LT(r.iterations, 5);
  EXPECT_TRUE(r.x.allFinite());
}

// min x1^2 + x2^2 + eps |x1 + x2|: the minimiser (0, 0) lies on the kink, where the
// one-sided gradient never falls below eps, like a posture's box distances.
LambdaProblem kinkAtTheMinimum(double eps) {
  LambdaProblem p = unbounded({2, 0, 0});
  p.body = [eps](const Vector& x, Evaluation& e) {
    const double side = x[0] + x[1] >= 0.0 ? 1.0 : -1.0;
    e.objective = x.squaredNorm() + eps * std::abs(x[0] + x[1]);
    e.objectiveGradient = 2.0 * x + Vector::Constant(2, eps * side);
    return true;
  };
  return p;
}

TEST(SqpSolver, KinkAtTheMinimumStopsAtTheAcceptableLevel) {
  LambdaProblem p = kinkAtTheMinimum(1e-5);
  Settings settings;
  settings.optimalityTolerance = 1e-6;  // below the kink's gradient jump: never met
  settings.maxIterations = 500;
  const Vector x0 = Vector::Map(std::array<double, 2>{0.7, -0.2}.data(), 2);
  Solver solver(settings);
  const Result& r = solver.solve(p, x0);
  EXPECT_EQ(r.status, Status::Converged) << r.briefReport();
  EXPECT_TRUE(r.acceptableLevel);
  EXPECT_GT(r.stationarity, settings.optimalityTolerance);
  EXPECT_LE(r.stationarity, settings.acceptableFactor * settings.optimalityTolerance);
  EXPECT_LT(r.x.cwiseAbs().maxCoeff(), 1e-4);
  EXPECT_NE(r.briefReport().find("acceptable level"), std::string::npos) << r.briefReport();
  const int iterations = r.iterations;

  settings.acceptableIterations = 0;  // the rule off: the solve takes longer, if it ends at all
  Solver strict(settings);
  const Result& s = strict.solve(p, x0);
  EXPECT_FALSE(s.acceptableLevel);
  EXPECT_GT(s.iterations, iterations) << s.briefReport();
}

TEST(SqpSolver, InvalidStartIsReported) {
  LambdaProblem p = circleEquality();
  Solver solver;
  Vector x0(2);
  x0 << std::numeric_limits<double>::quiet_NaN(), 0.0;
  EXPECT_EQ(solver.solve(p, x0).status, Status::NumericalFailure);
  EXPECT_TRUE(solver.result().x.allFinite());
}

}  // namespace
}  // namespace stance::sqp
