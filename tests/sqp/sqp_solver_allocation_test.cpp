// An SQP solve allocates no heap memory once its workspace exists (second solve
// of a problem with the same dimensions), with full and limited-memory BFGS and with
// the exact Hessian, shifted (curvature < 0: concave objective) or not.
#include <allocation_counter.hpp>
#include <gtest/gtest.h>
#include <stance/sqp/solver.hpp>

#include <cmath>

namespace stance::sqp {
namespace {

// min c sum (x_i - i/n)^2 + x_0 x_1  s.t.  sum x_i^2 = 1,  x_0 - x_2^2 <= 0,  bounds [-1, 1].
struct SphereProblem final : Problem {
  double curvature = 1.0;  // c
  Dimensions dimensions() const override { return {4, 1, 1}; }
  void bounds(Eigen::Ref<Vector> l, Eigen::Ref<Vector> u) const override {
    l.setConstant(-1.0);
    u.setConstant(1.0);
  }
  bool evaluate(const Eigen::Ref<const Vector>& x, bool, Evaluation& e) override {
    e.objective = x[0] * x[1];
    for (int i = 0; i < 4; ++i) {
      e.objective += curvature * std::pow(x[i] - i / 4.0, 2);
      e.objectiveGradient[i] = 2.0 * curvature * (x[i] - i / 4.0);
      e.equalityJacobian(0, i) = 2.0 * x[i];
    }
    e.objectiveGradient[0] += x[1];
    e.objectiveGradient[1] += x[0];
    e.equalities[0] = x.squaredNorm() - 1.0;
    e.inequalities[0] = x[0] - x[2] * x[2];
    e.inequalityJacobian.setZero();
    e.inequalityJacobian(0, 0) = 1.0;
    e.inequalityJacobian(0, 2) = -2.0 * x[2];
    return true;
  }
  bool hasHessian() const override { return true; }
  bool lagrangianHessian(const Eigen::Ref<const Vector>&, double sigma, const Eigen::Ref<const Vector>& lambdaE,
                         const Eigen::Ref<const Vector>& lambdaI, Eigen::Ref<Eigen::MatrixXd> h) override {
    h.setIdentity();
    h *= 2.0 * sigma * curvature + 2.0 * lambdaE[0];
    h(0, 1) = h(1, 0) = sigma;
    h(2, 2) -= 2.0 * lambdaI[0];
    return true;
  }
};

struct Case {
  HessianMode mode;
  int memory;
  double curvature;
};

TEST(SqpSolverAllocation, SecondSolveAllocatesNothing) {
  for (const Case& c : {Case{HessianMode::QuasiNewton, 0, 1.0}, Case{HessianMode::QuasiNewton, 4, 1.0},
                        Case{HessianMode::Exact, 0, 1.0}, Case{HessianMode::Exact, 0, -0.5}}) {
    SphereProblem problem;
    problem.curvature = c.curvature;
    Settings settings;
    settings.hessian = c.mode;
    settings.limitedMemory = c.memory;
    settings.maxHessianShift = 1e6;  // shift however far it takes: the shift loop runs
    Solver solver(settings);
    const Vector x0 = Vector::Constant(4, 0.3);
    ASSERT_EQ(solver.solve(problem, x0).status, Status::Converged) << solver.result().briefReport();
    EXPECT_EQ(solver.result().exactHessianIterations > 0, c.mode == HessianMode::Exact);
    if (c.curvature < 0.0) {
      EXPECT_GT(solver.result().hessianShift, 0.0) << solver.result().briefReport();
    }
    const Vector first = solver.result().x;
    stance::testing::AllocationScope scope;
    const Status status = solver.solve(problem, x0).status;
    EXPECT_EQ(scope.allocations(), 0u);
    EXPECT_EQ(status, Status::Converged);
    EXPECT_LT((solver.result().x - first).cwiseAbs().maxCoeff(), 1e-12);
  }
}

}  // namespace
}  // namespace stance::sqp
