#include <gtest/gtest.h>

#include <random>

#include "stance/kinematics/kinematics.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

class ReachTest : public ::testing::TestWithParam<std::string> {};

// Every pair of bodies, with points off their origins: no sampled configuration
// exceeds the bound.
TEST_P(ReachTest, NoConfigurationExceedsTheBound) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> offset(-0.1, 0.1);
  struct Pair {
    Index a, b;
    Vector3 pa, pb;
    double bound, sampled;
  };
  std::vector<Pair> pairs;
  for (Index a = 0; a < model.bodyCount(); ++a) {
    for (Index b = 0; b < model.bodyCount(); ++b) {
      const Vector3 pa(offset(random), offset(random), offset(random)), pb(offset(random), offset(random), offset(random));
      pairs.push_back({a, b, pa, pb, maximumPointDistance(model, a, pa, b, pb), 0.0});
    }
  }
  Eigen::VectorXd q(model.nq);
  for (int trial = 0; trial < 300; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, data, q);
    for (Pair& p : pairs) {
      const double d = (data.worldFromBody[p.a].act(p.pa) - data.worldFromBody[p.b].act(p.pb)).norm();
      p.sampled = std::max(p.sampled, d);
    }
  }
  for (const Pair& p : pairs) {
    ASSERT_LE(p.sampled, p.bound + 1e-12) << model.bodyNames[p.a] << " / " << model.bodyNames[p.b];
    if (p.a == p.b) {
      EXPECT_NEAR(p.bound, (p.pa - p.pb).norm(), 1e-12);  // one rigid body: exact
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ReachTest, ::testing::ValuesIn(stance::testing::kinematicsTestModels()),
                         stance::testing::modelTestName);

// A planar arm of two 0.3 m links and a prismatic wrist of 0.1 m travel: the bound is
// the stretched length, and a stretched configuration attains it.
TEST(Reach, BoundIsAttainedByAStretchedChain) {
  ModelBuilder builder(RootJoint::Fixed, "base");
  JointLimits wide{-3.0, 3.0, 1.0, 1.0}, travel{0.0, 0.1, 1.0, 1.0};
  Inertia inertia;
  inertia.mass = 1.0;
  inertia.rotational = Matrix3::Identity() * 0.01;
  const Transform up(Matrix3::Identity(), Vector3(0.0, 0.0, 0.3));
  const Index shoulder =
      builder.addBody(0, "upper", "shoulder", JointType::Revolute, Vector3::UnitY(), up, wide, inertia);
  const Index elbow = builder.addBody(shoulder, "fore", "elbow", JointType::Revolute, Vector3::UnitY(), up, wide, inertia);
  const Index wrist =
      builder.addBody(elbow, "hand", "wrist", JointType::Prismatic, Vector3::UnitZ(), up, travel, inertia);
  const Model model = builder.build();
  const Vector3 tip(0.0, 0.0, 0.05);
  const double bound = maximumPointDistance(model, 0, Vector3::Zero(), wrist, tip);
  EXPECT_NEAR(bound, 0.3 + 0.3 + 0.3 + 0.1 + 0.05, 1e-12);

  Data data(model);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq);
  q[model.qIndex[wrist]] = 0.1;  // straight up, wrist extended
  forwardKinematics(model, data, q);
  EXPECT_NEAR(data.worldFromBody[wrist].act(tip).norm(), bound, 1e-12);
  // Symmetric in its ends.
  EXPECT_NEAR(maximumPointDistance(model, wrist, tip, 0, Vector3::Zero()), bound, 1e-12);
}

}  // namespace
}  // namespace stance::kinematics
