// Every analytic Jacobian against central finite differences taken through integrate().
#include <gtest/gtest.h>

#include <random>

#include "stance/kinematics/kinematics.hpp"
#include "test_models.hpp"

namespace stance::kinematics {
namespace {

constexpr double kStep = 1e-6;
constexpr double kTolerance = 1e-6;
constexpr int kConfigurations = 100;

class JacobianTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    model = loadUrdfFile(GetParam());
    data.emplace(model);
  }

  // q (+) s e_k
  Eigen::VectorXd displaced(const Eigen::VectorXd& q, int k, double s) const {
    Eigen::VectorXd dv = Eigen::VectorXd::Zero(model.nv);
    dv[k] = s;
    Eigen::VectorXd out(model.nq);
    integrate(model, q, dv, out);
    return out;
  }

  // Central difference of a frame's world pose: [d position; d rotation vector].
  Matrix6X numericFrameJacobian(const Eigen::VectorXd& q, Index frame) {
    Matrix6X j(6, model.nv);
    Data scratch(model);
    for (int k = 0; k < model.nv; ++k) {
      forwardKinematics(model, scratch, displaced(q, k, kStep));
      const Transform plus = frameTransform(model, scratch, frame);
      forwardKinematics(model, scratch, displaced(q, k, -kStep));
      const Transform minus = frameTransform(model, scratch, frame);
      j.col(k).head<3>() = (plus.translation - minus.translation) / (2 * kStep);
      j.col(k).tail<3>() = rotationLog(plus.rotation * minus.rotation.transpose()) / (2 * kStep);
    }
    return j;
  }

  Matrix3X numericComJacobian(const Eigen::VectorXd& q) {
    Matrix3X j(3, model.nv);
    Data scratch(model);
    for (int k = 0; k < model.nv; ++k) {
      forwardKinematics(model, scratch, displaced(q, k, kStep));
      const Vector3 plus = centerOfMass(model, scratch);
      forwardKinematics(model, scratch, displaced(q, k, -kStep));
      const Vector3 minus = centerOfMass(model, scratch);
      j.col(k) = (plus - minus) / (2 * kStep);
    }
    return j;
  }

  Model model;
  std::optional<Data> data;
  std::mt19937_64 random{42};
};

TEST_P(JacobianTest, FrameJacobiansMatchFiniteDifferences) {
  Eigen::VectorXd q(model.nq);
  Matrix6X analytic(6, model.nv);
  for (int trial = 0; trial < kConfigurations; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, *data, q);
    for (Index f = 0; f < static_cast<Index>(model.frames.size()); ++f) {
      frameJacobian(model, *data, f, analytic);
      const Matrix6X numeric = numericFrameJacobian(q, f);
      ASSERT_LE((analytic - numeric).cwiseAbs().maxCoeff(), kTolerance)
          << "frame " << model.frames[f].name << " trial " << trial;
    }
  }
}

TEST_P(JacobianTest, JointJacobiansAreBodyFrameJacobiansAtTheWorldOrigin) {
  Eigen::VectorXd q(model.nq);
  Matrix6X frame(6, model.nv);
  for (int trial = 0; trial < kConfigurations; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, *data, q);
    computeJointJacobians(model, *data);
    for (Index b = 0; b < model.bodyCount(); ++b) {
      const Index f = model.frameIndex(model.bodyNames[b]);
      const Matrix6X numeric = numericFrameJacobian(q, f);
      // Shift the world-origin spatial columns to the body origin: v_p = v_O + w x p.
      const Vector3 p = data->worldFromBody[b].translation;
      for (int k = 0; k < model.nv; ++k) {
        const bool supports = k < model.rootNv || model.isAncestor(
            static_cast<Index>(k - model.rootNv + 1), b);
        if (!supports) {
          EXPECT_LE(numeric.col(k).cwiseAbs().maxCoeff(), kTolerance);
          continue;
        }
        const Vector3 w = data->jointJacobians.col(k).tail<3>();
        const Vector3 v = data->jointJacobians.col(k).head<3>() + w.cross(p);
        ASSERT_LE((v - numeric.col(k).head<3>()).cwiseAbs().maxCoeff(), kTolerance)
            << "body " << model.bodyNames[b] << " column " << k;
        ASSERT_LE((w - numeric.col(k).tail<3>()).cwiseAbs().maxCoeff(), kTolerance);
      }
    }
  }
}

TEST_P(JacobianTest, PointJacobianAndProjectionAgreeWithFrameJacobian) {
  Eigen::VectorXd q(model.nq);
  Matrix6X frame(6, model.nv);
  Matrix3X point(3, model.nv);
  Matrix3X angular(3, model.nv);
  Eigen::RowVectorXd row(model.nv);
  for (int trial = 0; trial < kConfigurations; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, *data, q);
    const Index b = static_cast<Index>(random() % model.bodyCount());
    const Vector3 offset = Vector3::Random() * 0.3;
    const Vector3 world = data->worldFromBody[b].act(offset);
    pointJacobian(model, *data, b, world, point);
    angularJacobian(model, *data, b, angular);
    // The numeric reference: a frame at that point, built by hand.
    Model withFrame = model;
    withFrame.frames.push_back({"probe", b, Transform(Matrix3::Identity(), offset)});
    const Matrix6X numeric = [&] {
      std::swap(model, withFrame);
      Matrix6X j = numericFrameJacobian(q, static_cast<Index>(model.frames.size() - 1));
      std::swap(model, withFrame);
      return j;
    }();
    ASSERT_LE((point - numeric.topRows<3>()).cwiseAbs().maxCoeff(), kTolerance);
    ASSERT_LE((angular - numeric.bottomRows<3>()).cwiseAbs().maxCoeff(), kTolerance);
    const Vector3 direction = Vector3::Random();
    row.setConstant(0.25);
    addPointJacobianProjection(model, *data, b, world, direction, -2.0, row);
    const Eigen::RowVectorXd expected =
        Eigen::RowVectorXd::Constant(model.nv, 0.25) - 2.0 * direction.transpose() * point;
    ASSERT_LE((row - expected).cwiseAbs().maxCoeff(), 1e-12);
    row.setConstant(0.5);
    addAngularJacobianProjection(model, *data, b, direction, 3.0, row);
    const Eigen::RowVectorXd expectedAngular =
        Eigen::RowVectorXd::Constant(model.nv, 0.5) + 3.0 * direction.transpose() * angular;
    ASSERT_LE((row - expectedAngular).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST_P(JacobianTest, CenterOfMassJacobianMatchesFiniteDifferences) {
  Eigen::VectorXd q(model.nq);
  Matrix3X analytic(3, model.nv);
  for (int trial = 0; trial < kConfigurations; ++trial) {
    randomConfiguration(model, random, q);
    forwardKinematics(model, *data, q);
    centerOfMass(model, *data);
    centerOfMassJacobian(model, *data, analytic);
    ASSERT_LE((analytic - numericComJacobian(q)).cwiseAbs().maxCoeff(), kTolerance) << "trial " << trial;
  }
}

INSTANTIATE_TEST_SUITE_P(Models, JacobianTest, ::testing::ValuesIn(stance::testing::kinematicsTestModels()),
                         stance::testing::modelTestName);

}  // namespace
}  // namespace stance::kinematics
