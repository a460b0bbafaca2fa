// The posture generator's inner loop allocates nothing once its workspace exists: an
// evaluation of the posture NLP (objective, contacts, balance with its margin, torques,
// tasks, collision rows and their Jacobians) here, the SQP's iterations and QPs in
// tests/sqp. Around the solves, a generation allocates a bounded number of blocks
// whatever its iteration count: its result (posture, forces, torques, placements) and
// the independent re-check's own kinematics, which names a violation only when there
// is one.
#include <gtest/gtest.h>

#include <random>

#include "../../planner/src/posture_problem.hpp"
#include "allocation_counter.hpp"
#include "posture_catalogue.hpp"

namespace stance::testing {
namespace {

class PostureAllocation : public ::testing::TestWithParam<CatalogueEntry> {};

TEST_P(PostureAllocation, EvaluationAllocatesNothing) {
  static const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureProblem problem(scene, PostureSettings{});
  const PostureRequest request = catalogueRequest(scene, GetParam());
  std::string message;
  ASSERT_TRUE(problem.configure(request, message)) << message;
  const sqp::Dimensions d = problem.dimensions();
  sqp::Evaluation evaluation;
  evaluation.resize(d);
  Eigen::VectorXd x0(d.variables), x(d.variables);
  problem.initialPoint(x0);
  ASSERT_TRUE(problem.evaluate(x0, true, evaluation));  // the first may size its caches
  std::mt19937_64 random(9);
  std::normal_distribution<double> noise(0.0, 0.05);
  AllocationScope scope;
  for (int trial = 0; trial < 4; ++trial) {
    for (int i = 0; i < d.variables; ++i) x[i] = x0[i] + noise(random);
    problem.evaluate(x, trial % 2 == 0, evaluation);
  }
  EXPECT_EQ(scope.allocations(), 0u);
  if (mallocCounted()) {
    EXPECT_EQ(scope.mallocs(), 0u);  // libccd's included
  }
}

TEST_P(PostureAllocation, AGenerationAllocatesOnlyAroundItsSolves) {
  static const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  PostureGenerator generator(scene);
  const PostureRequest request = catalogueRequest(scene, GetParam());
  const PostureResult first = generator.generate(request);
  AllocationScope scope;
  const PostureResult& second = generator.generate(request);
  EXPECT_EQ(second.status, first.status);
  EXPECT_EQ(second.solve.iterations, first.solve.iterations);
  // Tens of iterations of hundreds of rows each: one allocation per row or per
  // iteration would be thousands.
  EXPECT_LE(scope.allocations(), 200u) << second.solve.iterations << " iterations";
}

INSTANTIATE_TEST_SUITE_P(Catalogue, PostureAllocation, ::testing::ValuesIn(postureCatalogue()),
                         [](const ::testing::TestParamInfo<CatalogueEntry>& entry) { return entry.param.name; });

}  // namespace
}  // namespace stance::testing
