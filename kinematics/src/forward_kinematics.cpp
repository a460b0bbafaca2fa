#include "stance/kinematics/forward_kinematics.hpp"
#include "stance/kinematics/detail/argument_check.hpp"

#include <cmath>

#include "batch_sincos.hpp"

namespace stance::kinematics {
namespace {

// R <- R * Rot_axis(angle) for a coordinate axis: only two columns change.
// Axis X rotates columns (1, 2), Y (2, 0), Z (0, 1).
inline void rotateColumns(Matrix3& r, AxisKind kind, double c, double s) {
  const int i = kind == AxisKind::X ? 1 : (kind == AxisKind::Y ? 2 : 0);
  const int j = kind == AxisKind::X ? 2 : (kind == AxisKind::Y ? 0 : 1);
  const Vector3 ci = r.col(i);
  const Vector3 cj = r.col(j);
  r.col(i) = c * ci + s * cj;
  r.col(j) = c * cj - s * ci;
}

}  // namespace

Matrix3 jointRotation(AxisKind kind, const Vector3& axis, double c, double s) {
  Matrix3 r = Matrix3::Identity();
  if (kind != AxisKind::General) {
    rotateColumns(r, kind, c, s);
    return r;
  }
  const Matrix3 k = skew(axis);
  return r + s * k + (1.0 - c) * k * k;
}

void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q) {
  detail::checkData("forwardKinematics", model, data);
  detail::checkSize("forwardKinematics", "q", q.size(), model.nq);
  const int n = model.bodyCount();
  Transform& root = data.worldFromBody[0];
  if (model.hasFreeFlyer()) {
    root.translation = q.head<3>();
    root.rotation = Quaternion(q[6], q[3], q[4], q[5]).toRotationMatrix();
  } else {
    root = Transform::Identity();
  }
  // Sines and cosines of all joint coordinates first, in one vectorised pass (joint
  // coordinates are contiguous in q, in body order). Prismatic entries are unused.
  double* sines = data.jointSin.data();
  double* cosines = data.jointCos.data();
  if (n > 1) detail::batchSinCos(q.data() + model.qIndex[1], n - 1, sines + 1, cosines + 1);
  for (int b = 1; b < n; ++b) {
    const Transform& parent = data.worldFromBody[model.parent[b]];
    const Transform& placement = model.parentFromJointFrame[b];
    Transform& out = data.worldFromBody[b];
    if (model.jointType[b] == JointType::Prismatic) {
      const Vector3 slide = placement.translation +
                            placement.rotation * (model.jointAxis[b] * q[model.qIndex[b]]);
      out.translation = parent.rotation * slide + parent.translation;
      out.rotation = model.placementRotationIsIdentity[b] ? parent.rotation
                                                          : Matrix3(parent.rotation * placement.rotation);
      continue;
    }
    out.translation = parent.rotation * placement.translation + parent.translation;
    const AxisKind kind = model.axisKind[b];
    if (kind != AxisKind::General && model.placementRotationIsIdentity[b]) {
      out.rotation = parent.rotation;
      rotateColumns(out.rotation, kind, cosines[b], sines[b]);
    } else {
      const Matrix3 local = placement.rotation * jointRotation(kind, model.jointAxis[b], cosines[b], sines[b]);
      out.rotation.noalias() = parent.rotation * local;
    }
  }
}

}  // namespace stance::kinematics
