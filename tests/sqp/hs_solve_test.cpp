// Every Hock-Schittkowski problem solved by stance::sqp::Solver from the book's
// standard start must reach the published optimum: |f - f*| <= max(1e-6 |f*|, 1e-8)
// and every bound and constraint satisfied to 1e-6 (hs::checkAgainstOptimum).
#include <gtest/gtest.h>

#include "hs_problems.hpp"
#include "hs_solver_settings.hpp"

namespace stance::sqp::hs {
namespace {

std::string problemName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

class HsSolve : public ::testing::TestWithParam<std::string> {};

TEST_P(HsSolve, ReachesPublishedOptimumFromStandardStart) {
  std::unique_ptr<HsProblem> problem = makeProblem(GetParam());
  ASSERT_NE(problem, nullptr);
  Solver solver(hsSolverSettings());
  const Result& result = solver.solve(*problem, problem->start());
  EXPECT_EQ(result.status, Status::Converged) << result.briefReport();
  ASSERT_EQ(result.x.size(), problem->dimensions().variables) << result.briefReport();
  const OptimumCheck check = checkAgainstOptimum(*problem, result.x);
  EXPECT_TRUE(check.solved) << "f = " << check.objective << " (published " << problem->optimalObjective()
                            << "), max violation " << check.maxViolation << "\n"
                            << result.briefReport();
}

INSTANTIATE_TEST_SUITE_P(All, HsSolve, ::testing::ValuesIn(allNames()), problemName);

}  // namespace
}  // namespace stance::sqp::hs
