#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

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

// Pairs with one or two rotating joints between them, their extremes found on a dense
// grid through forward kinematics (the model's own composition of placements and
// joint rotations): each bound holds and lies within the accuracy (plus the grid's
// own error) of the grid's extreme. The models' rotated placements and skewed axes
// make a wrong product order show.
TEST_P(ReachTest, DirectionAngleRangeMatchesADenseGrid) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  std::mt19937_64 random(3);
  std::normal_distribution<double> gauss;
  int checked = 0;
  for (Index a = 0; a < model.bodyCount(); ++a) {
    for (Index b = a + 1; b < model.bodyCount(); ++b) {
      std::vector<Index> joints;  // coordinates of the rotating joints on the path
      for (Index x = a, y = b; x != y;) {
        Index& body = x > y ? x : y;
        if (model.jointType[body] != JointType::Prismatic) joints.push_back(model.qIndex[body]);
        body = model.parent[body];
      }
      if (joints.empty() || joints.size() > 2 || checked >= 40) continue;
      const Vector3 ua = Vector3(gauss(random), gauss(random), gauss(random)).normalized();
      const Vector3 ub = Vector3(gauss(random), gauss(random), gauss(random)).normalized();
      const double accuracy = 0.02;
      const AngleRange range = directionAngleRange(model, a, ua, b, ub, accuracy, 2);
      constexpr int kSteps = 120;
      double low = 10.0, high = -10.0, gridError = 0.0;
      std::vector<double> from, step;
      for (Index q : joints) {
        const bool bounded = std::isfinite(model.lowerLimit[q]) && std::isfinite(model.upperLimit[q]);
        from.push_back(bounded ? model.lowerLimit[q] : -std::numbers::pi);
        step.push_back(((bounded ? model.upperLimit[q] : std::numbers::pi) - from.back()) / kSteps);
        gridError += 0.5 * step.back();
      }
      Eigen::VectorXd q = neutralConfiguration(model);
      const int inner = joints.size() == 2 ? kSteps : 0;
      for (int i = 0; i <= kSteps; ++i) {
        for (int j = 0; j <= inner; ++j) {
          q[joints[0]] = from[0] + i * step[0];
          if (joints.size() == 2) q[joints[1]] = from[1] + j * step[1];
          forwardKinematics(model, data, q);
          const Vector3 wa = data.worldFromBody[a].rotation * ua, wb = data.worldFromBody[b].rotation * ub;
          const double angle = std::atan2(wa.cross(wb).norm(), wa.dot(wb));
          low = std::min(low, angle);
          high = std::max(high, angle);
        }
      }
      const std::string name = model.bodyNames[a] + " / " + model.bodyNames[b];
      EXPECT_LE(range.lower, low + 1e-12) << name;
      EXPECT_GE(range.lower, low - gridError - accuracy) << name;
      EXPECT_GE(range.upper, high - 1e-12) << name;
      EXPECT_LE(range.upper, high + gridError + accuracy) << name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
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
