// Arguments of the wrong size at the kinematics entry points, a Data made for another
// model and indices out of range: each is a std::invalid_argument naming the function
// and the argument, never a read or write out of bounds.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <stdexcept>
#include <string>

#include "stance/kinematics/kinematics.hpp"
#include "stance/kinematics/static_torques.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

void expectRefused(const std::function<void()>& call, const std::string& expected) {
  try {
    call();
    FAIL() << "accepted: expected '" << expected << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

TEST(ArgumentCheck, WrongSizesDataOfAnotherModelAndIndicesOutOfRangeAreRefused) {
  const std::vector<std::string> paths = stance::testing::kinematicsTestModels();
  const Model model = loadUrdfFile(paths[0]);  // hrp2c: a free flyer
  const Model other = loadUrdfFile(paths[1]);
  ASSERT_NE(model.bodyCount(), other.bodyCount());
  Data data(model), otherData(other);
  const Eigen::VectorXd q = neutralConfiguration(model);
  const Eigen::VectorXd shortQ = q.head(model.nq - 1);
  Eigen::VectorXd out(model.nq), v = Eigen::VectorXd::Zero(model.nv), shortV = v.head(model.nv - 1);
  Matrix6X frame(6, model.nv), narrowFrame(6, model.nv - 1);
  Matrix3X point(3, model.nv), narrowPoint(3, model.nv + 1);
  Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(model.nv), shortRow = Eigen::RowVectorXd::Zero(3);
  const std::string nq = std::to_string(model.nq), nv = std::to_string(model.nv);
  const std::string bodies = std::to_string(model.bodyCount());
  const std::string last = std::to_string(model.bodyCount() - 1);
  forwardKinematics(model, data, q);
  computeJointJacobians(model, data);

  expectRefused([&] { forwardKinematics(model, data, shortQ); },
                "forwardKinematics: q has size " + std::to_string(model.nq - 1) + ", expected " + nq);
  expectRefused([&] { forwardKinematics(model, otherData, q); },
                "forwardKinematics: data (bodies of its model) has size " + std::to_string(other.bodyCount()) +
                    ", expected " + bodies);
  expectRefused([&] { computeJointJacobians(model, otherData); },
                "computeJointJacobians: data (bodies of its model) has size " + std::to_string(other.bodyCount()) +
                    ", expected " + bodies);
  expectRefused([&] { frameJacobian(model, data, static_cast<Index>(model.frames.size()), frame); },
                "frameJacobian: frame " + std::to_string(model.frames.size()) + " is out of range (expected 0 to " +
                    std::to_string(model.frames.size() - 1) + ")");
  expectRefused([&] { frameJacobian(model, data, 0, narrowFrame); },
                "frameJacobian: jacobian (columns) has size " + std::to_string(model.nv - 1) + ", expected " + nv);
  expectRefused([&] { pointJacobian(model, data, model.bodyCount(), Vector3::Zero(), point); },
                "pointJacobian: body " + bodies + " is out of range (expected 0 to " + last + ")");
  expectRefused([&] { pointJacobian(model, data, 1, Vector3::Zero(), narrowPoint); },
                "pointJacobian: jacobian (columns) has size " + std::to_string(model.nv + 1) + ", expected " + nv);
  expectRefused([&] { angularJacobian(model, data, -1, point); },
                "angularJacobian: body -1 is out of range (expected 0 to " + last + ")");
  expectRefused([&] { addPointJacobianProjection(model, data, 1, Vector3::Zero(), Vector3::UnitX(), 1.0, shortRow); },
                "addPointJacobianProjection: row has size 3, expected " + nv);
  expectRefused([&] { addAngularJacobianProjection(model, data, model.bodyCount(), Vector3::UnitX(), 1.0, row); },
                "addAngularJacobianProjection: body " + bodies + " is out of range (expected 0 to " + last + ")");
  expectRefused([&] { jointAxisInWorld(model, data, -2); },
                "jointAxisInWorld: body -2 is out of range (expected 0 to " + last + ")");
  expectRefused([&] { centerOfMass(model, otherData); },
                "centerOfMass: data (bodies of its model) has size " + std::to_string(other.bodyCount()) +
                    ", expected " + bodies);
  expectRefused([&] { centerOfMassJacobian(model, data, narrowPoint); },
                "centerOfMassJacobian: jacobian (columns) has size " + std::to_string(model.nv + 1) + ", expected " + nv);
  expectRefused([&] { integrate(model, q, shortV, out); },
                "integrate: v has size " + std::to_string(model.nv - 1) + ", expected " + nv);
  expectRefused([&] { difference(model, q, shortQ, v); },
                "difference: q1 has size " + std::to_string(model.nq - 1) + ", expected " + nq);
  expectRefused([&] { (void)distance(model, shortQ, q); },
                "distance: q0 has size " + std::to_string(model.nq - 1) + ", expected " + nq);
  expectRefused([&] { interpolate(model, q, q, 0.5, v); },
                "interpolate: qOut has size " + nv + ", expected " + nq);
  Eigen::VectorXd clamped = shortQ;
  expectRefused([&] { clampToLimits(model, clamped); },
                "clampToLimits: q has size " + std::to_string(model.nq - 1) + ", expected " + nq);
  expectRefused([&] { (void)isWithinLimits(model, shortQ); },
                "isWithinLimits: q has size " + std::to_string(model.nq - 1) + ", expected " + nq);
  std::mt19937_64 random(1);
  expectRefused([&] { randomConfiguration(model, random, v); },
                "randomConfiguration: qOut has size " + nv + ", expected " + nq);

  StaticTorques torques(model);
  torques.reset(model, data);
  Eigen::VectorXd tau(model.nv);
  expectRefused([&] { torques.reset(other, otherData); },
                "StaticTorques::reset: model (bodies of the model it was made for) has size " +
                    std::to_string(other.bodyCount()) + ", expected " + bodies);
  expectRefused([&] { torques.addForce(model.bodyCount(), Vector3::Zero(), Vector3::UnitZ()); },
                "StaticTorques::addForce: body " + bodies + " is out of range (expected 0 to " + last + ")");
  expectRefused([&] { torques.torques(model, data, v.head(3)); }, "StaticTorques::torques: tau has size 3, expected " + nv);
  torques.torques(model, data, tau);
  expectRefused([&] { torques.addJointTorqueGradient(model, data, 0, 1.0, row); },
                "StaticTorques::addJointTorqueGradient: body (the joint's child) 0 is out of range (expected 1 to " +
                    last + ")");
  // The right sizes still pass.
  EXPECT_NO_THROW(torques.addJointTorqueGradient(model, data, 1, 1.0, row));
  EXPECT_NO_THROW(forwardKinematics(model, data, q));
}

}  // namespace
}  // namespace stance::kinematics
