// An SQP solve allocates no heap memory once its workspace exists (second solve
// of a problem with the same dimensions), with full and limited-memory BFGS.
#include <allocation_counter.hpp>
#include <gtest/gtest.h>
#include <stance/sqp/solver.hpp>

#include <cmath>

namespace stance::sqp {
namespace {

// min sum (x_i - i/n)^2 + x_0 x_1  s.t.  sum x_i^2 = 1,  x_0 - x_2^2 <= 0,  bounds [-1, 1].
struct SphereProblem final : Problem {
  Dimensions dimensions() const override { return {4, 1, 1}; }
  void bounds(Eigen::Ref<Vector> l, Eigen::Ref<Vector> u) const override {
    l.setConstant(-1.0);
    u.setConstant(1.0);
  }
  bool evaluate(const Eigen::Ref<const Vector>& x, bool, Evaluation& e) override {
    e.objective = x[0] * x[1];
    for (int i = 0; i < 4; ++i) {
      e.objective += std::pow(x[i] - i / 4.0, 2);
      e.objectiveGradient[i] = 2.0 * (x[i] - i / 4.0);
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
};

TEST(SqpSolverAllocation, SecondSolveAllocatesNothing) {
  for (int memory : {0, 4}) {
    SphereProblem problem;
    Settings settings;
    settings.limitedMemory = memory;
    Solver solver(settings);
    const Vector x0 = Vector::Constant(4, 0.3);
    ASSERT_EQ(solver.solve(problem, x0).status, Status::Converged) << solver.result().briefReport();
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
