#include "stance/kinematics/spatial.hpp"

#include <cmath>

namespace stance::kinematics {

Matrix3 rotationExp(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  double a, b;  // R = I + a [w] + b [w]^2
  if (theta2 < 1e-8) {
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  } else {
    const double theta = std::sqrt(theta2);
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  }
  const Matrix3 k = skew(w);
  return Matrix3::Identity() + a * k + b * k * k;
}

Vector3 rotationLog(const Matrix3& rotation) {
  return quaternionLog(Quaternion(rotation));
}

Quaternion quaternionExp(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  double s, c;  // q = (c, s * w)
  if (theta2 < 1e-8) {
    c = 1.0 - theta2 / 8.0;
    s = 0.5 - theta2 / 48.0;
  } else {
    const double theta = std::sqrt(theta2);
    c = std::cos(0.5 * theta);
    s = std::sin(0.5 * theta) / theta;
  }
  return Quaternion(c, s * w.x(), s * w.y(), s * w.z());
}

Vector3 quaternionLog(const Quaternion& qIn) {
  // q and -q are the same rotation: take the one with w >= 0 for the short path.
  const Quaternion q = qIn.w() < 0.0 ? Quaternion(-qIn.coeffs()) : qIn;
  const Vector3 v = q.vec();
  const double sinHalf = v.norm();
  if (sinHalf < 1e-8) {
    // theta/sin(theta/2) -> 2 + O(theta^2); second-order term keeps log(exp(w)) exact to 1e-16.
    return (2.0 / q.w()) * (1.0 - sinHalf * sinHalf / (3.0 * q.w() * q.w())) * v;
  }
  const double theta = 2.0 * std::atan2(sinHalf, q.w());
  return (theta / sinHalf) * v;
}

Matrix3 rotationLeftJacobian(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  double a, b;  // J = I + a [w] + b [w]^2
  if (theta2 < 1e-8) {
    a = 0.5 - theta2 / 24.0;
    b = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    const double theta = std::sqrt(theta2);
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Matrix3 k = skew(w);
  return Matrix3::Identity() + a * k + b * k * k;
}

Matrix3 rotationLeftJacobianInverse(const Vector3& w) {
  const double theta2 = w.squaredNorm();
  double b;  // J^-1 = I - [w]/2 + b [w]^2
  if (theta2 < 1e-8) {
    b = 1.0 / 12.0 + theta2 / 720.0;
  } else {
    const double theta = std::sqrt(theta2);
    b = 1.0 / theta2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  }
  const Matrix3 k = skew(w);
  return Matrix3::Identity() - 0.5 * k + b * k * k;
}

Matrix3 rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vector3::UnitZ()) * Eigen::AngleAxisd(pitch, Vector3::UnitY()) *
          Eigen::AngleAxisd(roll, Vector3::UnitX()))
      .toRotationMatrix();
}

}  // namespace stance::kinematics
