// A QP solve allocates no heap memory once the solver is set up.
#include <allocation_counter.hpp>
#include <gtest/gtest.h>
#include <stance/sqp/qp.hpp>
#include <stance/sqp/test_problems.hpp>

namespace stance::sqp {
namespace {

TEST(QpSolverAllocation, SolvesWithoutHeapAllocation) {
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse, KktBackend::Automatic}) {
    const OwnedQp qp = makeHumanoidLikeQp(36, 30, 300, 9);
    QpSettings settings;
    settings.kktBackend = backend;
    QpSolver solver(36, 30, 300, settings);
    const QpProblem problem = qp.view();
    ASSERT_EQ(solver.solve(problem).status, QpStatus::Solved);  // first: symbolic analysis
    stance::testing::AllocationScope scope;
    const QpStatus cold = solver.solve(problem).status;
    const QpStatus warm = solver.solve(problem, true).status;
    EXPECT_EQ(scope.allocations(), 0u);
    EXPECT_EQ(cold, QpStatus::Solved);
    EXPECT_EQ(warm, QpStatus::Solved);
  }
}

}  // namespace
}  // namespace stance::sqp
