#include <gtest/gtest.h>

#include <random>

#include "reference_kinematics.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

class CenterOfMassTest : public ::testing::TestWithParam<std::string> {};

TEST_P(CenterOfMassTest, MatchesMassWeightedMeanOfUrdfLinks) {
  const Model model = loadUrdfFile(GetParam());
  Data data(model);
  std::mt19937_64 random(11);
  Eigen::VectorXd q(model.nq);
  for (int trial = 0; trial < 50; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, data, q);
    const Vector3 com = centerOfMass(model, data);
    EXPECT_LE((com - stance::testing::referenceCenterOfMass(GetParam(), model, q)).norm(), 1e-12);
  }
}

TEST_P(CenterOfMassTest, TotalMassIsTheSumOfLinkMasses) {
  const Model model = loadUrdfFile(GetParam());
  const urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDFFile(GetParam());
  std::vector<urdf::LinkSharedPtr> links;
  urdf->getLinks(links);
  double mass = 0.0;
  for (const auto& link : links) mass += link->inertial ? link->inertial->mass : 0.0;
  EXPECT_NEAR(model.totalMass, mass, 1e-12);
  EXPECT_NEAR(model.subtreeMass[0], mass, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Models, CenterOfMassTest, ::testing::ValuesIn(stance::testing::kinematicsTestModels()),
                         stance::testing::modelTestName);

}  // namespace
}  // namespace stance::kinematics
