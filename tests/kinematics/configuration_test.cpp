#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "stance/kinematics/kinematics.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

class ConfigurationTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override { model = loadUrdfFile(GetParam()); }
  Model model;
  std::mt19937_64 random{5};
};

TEST_P(ConfigurationTest, RandomConfigurationsAreWithinLimits) {
  Eigen::VectorXd q(model.nq);
  for (int i = 0; i < 200; ++i) {
    randomConfiguration(model, random, q);
    EXPECT_TRUE(isWithinLimits(model, q));
  }
  EXPECT_TRUE(isWithinLimits(model, neutralConfiguration(model)));
}

TEST_P(ConfigurationTest, DifferenceInvertsIntegrate) {
  Eigen::VectorXd q0(model.nq), q1(model.nq), back(model.nq), v(model.nv), w(model.nv);
  for (int i = 0; i < 200; ++i) {
    randomConfiguration(model, random, q0);
    randomConfiguration(model, random, q1);
    difference(model, q0, q1, v);
    integrate(model, q0, v, back);
    Data a(model), b(model);
    forwardKinematics(model, a, q1);
    forwardKinematics(model, b, back);
    // Same placement of every body (continuous joints may differ by 2 pi in q).
    for (Index body = 0; body < model.bodyCount(); ++body) {
      ASSERT_TRUE(a.worldFromBody[body].isApprox(b.worldFromBody[body], 1e-10));
    }
    difference(model, q0, back, w);
    EXPECT_LE((v - w).norm(), 1e-10);
    EXPECT_NEAR(distance(model, q0, q1), v.norm(), 1e-12);
    EXPECT_NEAR(distance(model, q0, q1), distance(model, q1, q0), 1e-10);
  }
}

TEST_P(ConfigurationTest, IntegrateAliasesItsOutput) {
  Eigen::VectorXd q(model.nq), expected(model.nq);
  randomConfiguration(model, random, q);
  const Eigen::VectorXd v = Eigen::VectorXd::Random(model.nv) * 0.1;
  integrate(model, q, v, expected);
  integrate(model, q, v, q);
  EXPECT_LE((q - expected).norm(), 1e-15);
}

TEST_P(ConfigurationTest, InterpolateHitsEndpointsAndMidpoint) {
  Eigen::VectorXd q0(model.nq), q1(model.nq), q(model.nq);
  randomConfiguration(model, random, q0);
  randomConfiguration(model, random, q1);
  interpolate(model, q0, q1, 0.0, q);
  EXPECT_LE(distance(model, q, q0), 1e-12);
  interpolate(model, q0, q1, 1.0, q);
  EXPECT_LE(distance(model, q, q1), 1e-10);
  interpolate(model, q0, q1, 0.5, q);
  EXPECT_NEAR(distance(model, q0, q), distance(model, q, q1), 1e-9);
}

TEST_P(ConfigurationTest, ClampBringsAnyConfigurationWithinLimits) {
  Eigen::VectorXd q = Eigen::VectorXd::Random(model.nq) * 10.0;
  clampToLimits(model, q);
  EXPECT_TRUE(isWithinLimits(model, q));
  q.setZero();  // a zero quaternion becomes the identity
  clampToLimits(model, q);
  EXPECT_TRUE(isWithinLimits(model, q));
  q[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(isWithinLimits(model, q));
}

INSTANTIATE_TEST_SUITE_P(Models, ConfigurationTest, ::testing::ValuesIn(stance::testing::kinematicsTestModels()),
                         stance::testing::modelTestName);

TEST(Configuration, ContinuousJointsTakeTheShortWay) {
  ModelBuilder builder(RootJoint::Fixed, "base");
  builder.addBody(0, "wheel", "spin", JointType::Continuous, Vector3::UnitZ(), Transform::Identity(), {},
                  {1.0, Vector3::Zero(), Matrix3::Identity()});
  const Model model = builder.build();
  Eigen::VectorXd q0(1), q1(1), v(1);
  q0 << 3.0;
  q1 << -3.0;
  difference(model, q0, q1, v);
  EXPECT_NEAR(v[0], 2.0 * std::numbers::pi - 6.0, 1e-12);
}

}  // namespace
}  // namespace stance::kinematics
