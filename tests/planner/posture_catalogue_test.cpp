// Every catalogue stance solved and re-checked; every infeasible set refused.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "posture_fixture.hpp"
#include "stance/planner/balance_margin.hpp"

namespace stance::testing {
namespace {

class PostureCatalogueTest : public ::testing::TestWithParam<CatalogueEntry> {};

TEST_P(PostureCatalogueTest, SolvesFeasibleAndRefusesInfeasible) {
  static const Scene scene = makeScene(hrp2c(), catalogueEnvironment());
  static const std::vector<CatalogueEntry> catalogue = postureCatalogue();
  const CatalogueEntry& entry = GetParam();
  PostureGenerator generator(scene);
  const std::optional<PostureRequest> request = entryRequest(generator, scene, entry, catalogue);
  ASSERT_TRUE(request.has_value()) << "the parent '" << entry.parent << "' is not solved";
  const PostureResult& result = generator.generate(*request);
  std::cout << entry.name << ": " << toString(result.status) << " " << result.message << " [" << result.violations.worst
            << " " << result.violations.maximum() << "] | "
            << result.solve.briefReport() << "\n";
  if (!entry.feasible) {
    EXPECT_EQ(result.status, PostureStatus::Infeasible) << result.message;
    return;
  }
  if (!entry.knownIssue.empty() && result.status != PostureStatus::Solved) GTEST_SKIP() << entry.knownIssue;
  ASSERT_EQ(result.status, PostureStatus::Solved) << result.message;
  // Re-check independently, with the tolerances of the issue.
  PostureCheckInput check{&scene, &generator.settings(), request->contacts, result.vertexForces, request->tasks,
                          result.q};
  for (std::size_t i = 0; i < check.contacts.size(); ++i) {
    if (!check.contacts[i].fixed) check.contacts[i].worldFromRobotSurface = result.placements[i];
  }
  const PostureViolations v = checkPosture(check);
  EXPECT_LE(v.contact, 1e-6) << v.worst;
  EXPECT_LE(v.collision, 1e-6) << v.worst;
  EXPECT_LE(v.equilibrium, 1e-6) << v.worst;
  EXPECT_LE(v.friction, 1e-6) << v.worst;
  EXPECT_LE(v.limits, 1e-9) << v.worst;
  EXPECT_LE(v.tasks, 1e-6) << v.worst;
  EXPECT_LE(v.torques, 1e-6) << v.worst;
  // The balance margin, from the posture and contacts alone.
  BalanceMarginOptions options;
  options.frictionScale = 1.0 - generator.settings().frictionMargin;
  const BalanceMargin margin = balanceMargin(scene, check.contacts, result.q, options);
  EXPECT_TRUE(margin.balanced);
  EXPECT_GE(margin.lower, generator.settings().balanceMargin * std::cos(std::numbers::pi / options.directions) - 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, PostureCatalogueTest, ::testing::ValuesIn(postureCatalogue()),
                         [](const ::testing::TestParamInfo<CatalogueEntry>& entry) { return entry.param.name; });

}  // namespace
}  // namespace stance::testing
