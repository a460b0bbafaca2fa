// Forward kinematics against an independent composition of the URDF's transforms,
// read straight from urdfdom's tree (no fixed-joint merging, no axis specialisation).
#include <gtest/gtest.h>

#include <random>

#include "stance/kinematics/kinematics.hpp"
#include "reference_kinematics.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

class ForwardKinematicsTest : public ::testing::TestWithParam<std::string> {};

TEST_P(ForwardKinematicsTest, MatchesIndependentCompositionOfUrdfTransforms) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  std::mt19937_64 random(7);
  Eigen::VectorXd q(model.nq);
  for (int trial = 0; trial < 100; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, data, q);
    const auto reference = stance::testing::referenceLinkPoses(GetParam(), model, q);
    ASSERT_EQ(reference.size() + 0, model.frames.size());
    for (const auto& [name, pose] : reference) {
      const Transform t = frameTransform(model, data, model.frameIndexOrThrow(name));
      ASSERT_LE((t.translation - pose.translation()).norm(), 1e-12) << name;
      ASSERT_LE((t.rotation - pose.linear()).norm(), 1e-12) << name;
    }
  }
}

TEST_P(ForwardKinematicsTest, RotationsStayOrthonormal) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  std::mt19937_64 random(8);
  Eigen::VectorXd q(model.nq);
  randomConfiguration(model, random, q);
  forwardKinematics(model, data, q);
  for (const Transform& t : data.worldFromBody) {
    EXPECT_LE((t.rotation * t.rotation.transpose() - Matrix3::Identity()).norm(), 1e-12);
    EXPECT_NEAR(t.rotation.determinant(), 1.0, 1e-12);
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ForwardKinematicsTest,
                         ::testing::ValuesIn(stance::testing::kinematicsTestModels()),
                         stance::testing::modelTestName);

}  // namespace
}  // namespace stance::kinematics
