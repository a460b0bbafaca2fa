#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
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

// Two directions on a third of the pairs of bodies: no sampled configuration leaves
// the bounds. (How close they are is checked on the chain below, where it is known:
// random samples miss the extremes, which lie at the joint limits.)
TEST_P(ReachTest, NoConfigurationLeavesTheDirectionAngleRange) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  std::mt19937_64 random(7);
  std::normal_distribution<double> gauss;
  struct Pair {
    Index a, b;
    Vector3 ua, ub;
    AngleRange range;
    double low = 10.0, high = -10.0;
  };
  std::vector<Pair> pairs;
  for (Index a = 0; a < model.bodyCount(); ++a) {
    for (Index b = a; b < model.bodyCount(); b += 3) {  // a third of the pairs: the test's time
      const Vector3 ua = Vector3(gauss(random), gauss(random), gauss(random)).normalized();
      const Vector3 ub = Vector3(gauss(random), gauss(random), gauss(random)).normalized();
      pairs.push_back({a, b, ua, ub, directionAngleRange(model, a, ua, b, ub, 0.05, 3)});
    }
  }
  Eigen::VectorXd q(model.nq);
  for (int trial = 0; trial < 2000; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, data, q);
    for (Pair& p : pairs) {
      const Vector3 wa = data.worldFromBody[p.a].rotation * p.ua, wb = data.worldFromBody[p.b].rotation * p.ub;
      const double angle = std::atan2(wa.cross(wb).norm(), wa.dot(wb));
      p.low = std::min(p.low, angle);
      p.high = std::max(p.high, angle);
    }
  }
  int bounded = 0;
  for (const Pair& p : pairs) {
    const std::string name = model.bodyNames[p.a] + " / " + model.bodyNames[p.b];
    ASSERT_GE(p.low, p.range.lower - 1e-12) << name;
    ASSERT_LE(p.high, p.range.upper + 1e-12) << name;
    if (p.range.lower > 0.0 || p.range.upper < std::numbers::pi) ++bounded;
  }
  EXPECT_GT(bounded, 0);  // some pairs are bounded: the test tests something
}

// Two joints about the same axis, each within [0, 0.5] rad: a direction across the
// axis on the last body turns 0 to 1 rad from the base's, one along it not at all;
// with three joints allowed but one asked for, nothing is known.
TEST(Reach, DirectionAngleRangeOfTwoJointsAboutOneAxis) {
  ModelBuilder builder(RootJoint::Fixed, "base");
  JointLimits half{0.0, 0.5, 1.0, 1.0};
  Inertia inertia;
  inertia.mass = 1.0;
  inertia.rotational = Matrix3::Identity() * 0.01;
  const Transform up(Matrix3::Identity(), Vector3(0.0, 0.0, 0.3));
  const Index first = builder.addBody(0, "first", "j1", JointType::Revolute, Vector3::UnitZ(), up, half, inertia);
  const Index second = builder.addBody(first, "second", "j2", JointType::Revolute, Vector3::UnitZ(), up, half, inertia);
  const Model model = builder.build();
  const AngleRange across = directionAngleRange(model, 0, Vector3::UnitX(), second, Vector3::UnitX(), 1e-3, 3);
  EXPECT_LE(across.lower, 0.0 + 1e-12);
  EXPECT_GE(across.lower, -1e-12);
  EXPECT_GE(across.upper, 1.0 - 1e-12);
  EXPECT_LE(across.upper, 1.0 + 1e-3);
  // A constant angle is the costly case of the bound (no box is ever ruled out by the
  // others): at a coarser accuracy.
  const AngleRange along = directionAngleRange(model, second, Vector3::UnitZ(), 0, Vector3::UnitX(), 0.05, 3);
  EXPECT_LE(along.lower, std::numbers::pi / 2);
  EXPECT_GE(along.lower, std::numbers::pi / 2 - 0.05);
  EXPECT_GE(along.upper, std::numbers::pi / 2);
  EXPECT_LE(along.upper, std::numbers::pi / 2 + 0.05);
  const AngleRange unknown = directionAngleRange(model, 0, Vector3::UnitX(), second, Vector3::UnitX(), 1e-3, 1);
  EXPECT_EQ(unknown.lower, 0.0);
  EXPECT_EQ(unknown.upper, std::numbers::pi);
}

}  // namespace
}  // namespace stance::kinematics
