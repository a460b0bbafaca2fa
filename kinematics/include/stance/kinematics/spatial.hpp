#pragma once
/// @file
/// Spatial algebra: rigid transforms, rotations and 6D motion/force vectors.
///
/// Conventions (used everywhere in stance):
///  - A transform named aFromB maps coordinates in frame B to frame A:
///    p_A = aFromB.rotation * p_B + aFromB.translation.
///  - Quaternions are Eigen's (coefficients stored x, y, z, w), unit norm.
///  - A 6D motion vector stacks [linear; angular], a force [force; torque].
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace stance::kinematics {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Quaternion = Eigen::Quaterniond;
using Vector6 = Eigen::Matrix<double, 6, 1>;

/// Skew-symmetric matrix: skew(a) * b == a.cross(b).
inline Matrix3 skew(const Vector3& a) {
  Matrix3 s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

/// Rotation exponential map (Rodrigues): rotation by |w| radians about w/|w|.
Matrix3 rotationExp(const Vector3& w);
/// Inverse of rotationExp on the principal branch, |result| <= pi.
Vector3 rotationLog(const Matrix3& rotation);
/// Quaternion exponential map: the unit quaternion of rotationExp(w).
Quaternion quaternionExp(const Vector3& w);
/// Rotation vector of a unit quaternion, on the shortest path (|result| <= pi).
Vector3 quaternionLog(const Quaternion& q);
/// Left Jacobian of SO(3): exp(w + dw) = exp(J(w) dw) exp(w) to first order, so a
/// rotation-vector chart R = exp(w) R0 moves with world angular velocity J(w) dw.
Matrix3 rotationLeftJacobian(const Vector3& w);
/// Its inverse: d log(R) = J^-1(log R) * (world angular velocity).
Matrix3 rotationLeftJacobianInverse(const Vector3& w);
/// Rotation from roll-pitch-yaw (URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)).
Matrix3 rotationFromRpy(double roll, double pitch, double yaw);

/// Rigid transform (element of SE(3)).
struct Transform {
  Matrix3 rotation = Matrix3::Identity();
  Vector3 translation = Vector3::Zero();

  static Transform Identity() { return {}; }
  Transform() = default;
  Transform(const Matrix3& r, const Vector3& t) : rotation(r), translation(t) {}

  /// Maps a point given in the source frame into the target frame.
  Vector3 act(const Vector3& point) const { return rotation * point + translation; }
  /// Inverse map of act().
  Vector3 actInverse(const Vector3& point) const {
    return rotation.transpose() * (point - translation);
  }
  Transform inverse() const {
    const Matrix3 rt = rotation.transpose();
    return {rt, -(rt * translation)};
  }
  Transform operator*(const Transform& other) const {
    return {rotation * other.rotation, rotation * other.translation + translation};
  }
  bool isApprox(const Transform& other, double tolerance = 1e-12) const {
    return rotation.isApprox(other.rotation, tolerance) &&
           (translation - other.translation).norm() <= tolerance * (1.0 + translation.norm());
  }
};

/// Spatial velocity (twist) [linear; angular] of a body, expressed at some point.
struct Motion {
  Vector3 linear = Vector3::Zero();
  Vector3 angular = Vector3::Zero();

  Vector6 toVector() const {
    Vector6 v;
    v << linear, angular;
    return v;
  }
  /// The same rigid motion described at a point displaced by `offset`:
  /// v_B = v_A + w x (B - A).
  Motion shiftedBy(const Vector3& offset) const {
    return {linear + angular.cross(offset), angular};
  }
  /// Spatial cross product (motion x motion), [v1; w1] x [v2; w2].
  Motion cross(const Motion& m) const {
    return {angular.cross(m.linear) + linear.cross(m.angular), angular.cross(m.angular)};
  }
};

/// Spatial force (wrench) [force; torque], torque taken about some point.
struct Force {
  Vector3 force = Vector3::Zero();
  Vector3 torque = Vector3::Zero();

  Vector6 toVector() const {
    Vector6 f;
    f << force, torque;
    return f;
  }
  /// Torque about a point displaced by `offset`: tau_B = tau_A - offset x f.
  Force shiftedBy(const Vector3& offset) const { return {force, torque - offset.cross(force)}; }
  /// Power of this wrench on a motion taken at the same point.
  double dot(const Motion& m) const { return force.dot(m.linear) + torque.dot(m.angular); }
};

/// Changes the frame of a motion given at the origin of frame B into frame A.
inline Motion transformMotion(const Transform& aFromB, const Motion& m) {
  const Vector3 w = aFromB.rotation * m.angular;
  return {aFromB.rotation * m.linear + aFromB.translation.cross(w), w};
}
/// Changes the frame of a wrench given at the origin of frame B into frame A.
inline Force transformForce(const Transform& aFromB, const Force& f) {
  const Vector3 force = aFromB.rotation * f.force;
  return {force, aFromB.rotation * f.torque + aFromB.translation.cross(force)};
}

}  // namespace stance::kinematics
