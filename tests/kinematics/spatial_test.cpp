#include <gtest/gtest.h>

#include <numbers>

#include "stance/kinematics/spatial.hpp"

namespace stance::kinematics {
namespace {

TEST(Spatial, RotationExpMatchesAngleAxisAndLogInvertsIt) {
  std::srand(3);
  for (int i = 0; i < 1000; ++i) {
    Vector3 w = Vector3::Random() * 3.0;
    if (w.norm() > std::numbers::pi - 1e-6) w *= (std::numbers::pi - 1e-3) / w.norm();
    const Matrix3 expected = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
    EXPECT_LE((rotationExp(w) - expected).norm(), 1e-12);
    EXPECT_LE((rotationLog(rotationExp(w)) - w).norm(), 1e-9);
    EXPECT_LE((quaternionLog(quaternionExp(w)) - w).norm(), 1e-12);
    EXPECT_LE((quaternionExp(w).toRotationMatrix() - expected).norm(), 1e-12);
  }
}

TEST(Spatial, SmallAnglesStayAccurate) {
  for (double scale : {0.0, 1e-12, 1e-9, 1e-6, 1e-4}) {
    const Vector3 w = Vector3(0.3, -0.5, 0.8) * scale;
    EXPECT_LE((quaternionLog(quaternionExp(w)) - w).norm(), 1e-15 + 1e-12 * scale);
    EXPECT_LE((rotationExp(w) - (Matrix3::Identity() + skew(w))).norm(), 1e-15 + scale * scale);
  }
}

TEST(Spatial, QuaternionLogTakesTheShortWay) {
  const Vector3 w(0.1, 0.2, -0.3);
  const Quaternion q = quaternionExp(w);
  EXPECT_LE((quaternionLog(Quaternion(-q.coeffs())) - w).norm(), 1e-12);
}

TEST(Spatial, LeftJacobianMapsChartStepsToWorldRotations) {
  for (const Vector3& w : {Vector3(0.3, -1.2, 0.5), Vector3(1e-6, 0, 2e-6), Vector3(0, 0, 0), Vector3(2.0, 1.0, -1.5)}) {
    const Matrix3 j = rotationLeftJacobian(w);
    for (int k = 0; k < 3; ++k) {
      const double h = 1e-6;
      const Vector3 e = Vector3::Unit(k) * h;
      const Vector3 numeric = rotationLog(rotationExp(w + e) * rotationExp(w - e).transpose()) / (2 * h);
      EXPECT_LE((numeric - j.col(k)).norm(), 1e-8);
    }
    EXPECT_LE((rotationLeftJacobianInverse(w) * j - Matrix3::Identity()).norm(), 1e-10);
  }
}

TEST(Spatial, RpyFollowsUrdfConvention) {
  const Matrix3 r = rotationFromRpy(0.1, -0.2, 0.3);
  const Matrix3 expected = Eigen::AngleAxisd(0.3, Vector3::UnitZ()).toRotationMatrix() *
                           Eigen::AngleAxisd(-0.2, Vector3::UnitY()).toRotationMatrix() *
                           Eigen::AngleAxisd(0.1, Vector3::UnitX()).toRotationMatrix();
  EXPECT_LE((r - expected).norm(), 1e-15);
}

TEST(Spatial, TransformComposeInverseAndAct) {
  const Transform a(rotationExp(Vector3(0.3, 0.1, -0.2)), Vector3(1, 2, 3));
  const Transform b(rotationExp(Vector3(-0.5, 0.4, 0.9)), Vector3(-0.2, 0.5, 0.1));
  const Vector3 p(0.3, -0.7, 0.2);
  EXPECT_LE(((a * b).act(p) - a.act(b.act(p))).norm(), 1e-14);
  EXPECT_TRUE((a * a.inverse()).isApprox(Transform::Identity()));
  EXPECT_LE((a.actInverse(a.act(p)) - p).norm(), 1e-14);
}

TEST(Spatial, MotionAndForceTransformsPreservePower) {
  const Transform aFromB(rotationExp(Vector3(0.2, -0.4, 0.6)), Vector3(0.5, -1.0, 0.3));
  const Motion m{Vector3(0.1, 0.2, 0.3), Vector3(-0.3, 0.5, 0.2)};
  const Force f{Vector3(3, -1, 2), Vector3(0.5, 0.1, -0.4)};
  EXPECT_NEAR(f.dot(m), transformForce(aFromB, f).dot(transformMotion(aFromB, m)), 1e-12);
  const Vector3 offset(0.3, 0.2, -0.1);
  EXPECT_NEAR(f.dot(m), f.shiftedBy(offset).dot(m.shiftedBy(offset)), 1e-12);
  // The spatial cross product of a motion with itself vanishes.
  EXPECT_LE(m.cross(m).toVector().norm(), 1e-15);
}

}  // namespace
}  // namespace stance::kinematics
