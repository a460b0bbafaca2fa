// The guide potential f'_T (eqs. 11-12) and its gradient against central finite
// differences on the configuration manifold, on the shipped scenarios' guides.
#include <gtest/gtest.h>

#include <random>

#include "stance/formats/scenario_file.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/potential.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::planner {
namespace {

class PotentialGradient : public ::testing::TestWithParam<const char*> {};

TEST_P(PotentialGradient, MatchesFiniteDifferences) {
  const Scenario s = formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + GetParam() + ".yaml");
  const kinematics::Model& model = s.robot->model;
  ASSERT_TRUE(s.potential.useBodyFields);
  ASSERT_FALSE(s.potential.bodyFields.empty());
  const GuidePotential potential(model, s.guide, s.potential);
  kinematics::Data data(model);
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> along(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.05);
  Eigen::VectorXd q(model.nq), plus(model.nq), minus(model.nq), v(model.nv);
  Eigen::RowVectorXd gradient(model.nv);
  const double h = 1e-6;
  for (int trial = 0; trial < 20; ++trial) {
    // Near the guide, off it in every coordinate.
    q = potential.path().pointAt(along(random) * potential.path().length());
    for (int i = 0; i < model.nv; ++i) v[i] = noise(random);
    kinematics::integrate(model, q, v, plus);
    kinematics::clampToLimits(model, plus);
    q = plus;
    kinematics::forwardKinematics(model, data, q);
    gradient.setZero();
    const double value = potential.evaluate(model, data, q, gradient);
    EXPECT_NEAR(value, potential.value(q), 1e-12);
    for (int i = 0; i < model.nv; ++i) {
      v.setZero();
      v[i] = h;
      kinematics::integrate(model, q, v, plus);
      kinematics::integrate(model, q, -v, minus);
      const double numeric = (potential.value(plus) - potential.value(minus)) / (2.0 * h);
      EXPECT_NEAR(gradient[i], numeric, 1e-5 * (1.0 + std::abs(numeric))) << "trial " << trial << ", column " << i;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenarios, PotentialGradient, ::testing::Values("under_table", "sit_glass", "stairs"));

}  // namespace
}  // namespace stance::planner
