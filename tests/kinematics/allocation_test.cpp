// The hot paths allocate nothing once Data exists.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "allocation_counter.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/kinematics/static_torques.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

TEST(Allocation, KinematicsHotPathsDoNotAllocate) {
  for (const std::string& path : stance::testing::kinematicsTestModels()) {
    const Model model = loadUrdfFile(path);
    Data data(model);
    std::mt19937_64 random(1);
    Eigen::VectorXd q(model.nq), q2(model.nq), v(model.nv);
    Matrix6X frame(6, model.nv);
    Matrix3X point(3, model.nv), com(3, model.nv);
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(model.nv);
    Eigen::VectorXd tau(model.nv);
    StaticTorques torques(model);
    randomConfiguration(model, random, q);
    randomConfiguration(model, random, q2);

    stance::testing::AllocationScope scope;
    forwardKinematics(model, data, q);
    computeJointJacobians(model, data);
    frameJacobian(model, data, static_cast<Index>(model.frames.size() - 1), frame);
    pointJacobian(model, data, model.bodyCount() - 1, Vector3(0.1, 0.2, 0.3), point);
    angularJacobian(model, data, model.bodyCount() - 1, point);
    addPointJacobianProjection(model, data, model.bodyCount() - 1, Vector3(0.1, 0.2, 0.3),
                               Vector3::UnitX(), 1.0, row);
    centerOfMass(model, data);
    centerOfMassJacobian(model, data, com);
    torques.reset(model, data);
    torques.addForce(model.bodyCount() - 1, Vector3(0.1, 0.2, 0.3), Vector3(1.0, 2.0, 3.0));
    torques.torques(model, data, tau);
    torques.addJointTorqueGradient(model, data, model.bodyCount() - 1, 1.0, row);
    difference(model, q, q2, v);
    integrate(model, q, v, q2);
    interpolate(model, q, q2, 0.3, q2);
    clampToLimits(model, q2);
    (void)distance(model, q, q2);
    (void)isWithinLimits(model, q2);
    randomConfiguration(model, random, q2);
    EXPECT_EQ(scope.allocations(), 0u) << path;
  }
}

TEST(Allocation, CounterSeesAllocations) {
  stance::testing::AllocationScope scope;
  volatile std::size_t size = 3;
  std::vector<int> values(size, 1);
  EXPECT_EQ(values[2], 1);
  EXPECT_EQ(scope.allocations(), 1u);
}

}  // namespace
}  // namespace stance::kinematics
