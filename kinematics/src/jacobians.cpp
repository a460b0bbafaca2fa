#include "stance/kinematics/jacobians.hpp"
#include "stance/kinematics/detail/argument_check.hpp"

namespace stance::kinematics {
namespace {

inline Vector3 axisInWorld(const Model& model, const Data& data, Index b) {
  const Matrix3& r = data.worldFromBody[b].rotation;
  switch (model.axisKind[b]) {
    case AxisKind::X: return r.col(0);
    case AxisKind::Y: return r.col(1);
    case AxisKind::Z: return r.col(2);
    case AxisKind::General: break;
  }
  return r * model.jointAxis[b];
}

// Support path of a body as a [begin, end) range of body indices.
struct Path {
  const Index* begin;
  const Index* end;
};
inline Path supportPath(const Model& model, Index body) {
  const Index* base = model.supportBodies.data();
  return {base + model.supportOffset[body], base + model.supportOffset[body + 1]};
}

// Linear and angular columns of `body`'s Jacobian at a world point (no zeroing).
template <typename Linear, typename Angular>
void writePointColumns(const Model& model, const Data& data, Index body, const Vector3& point,
                       Linear&& linear, Angular&& angular, bool withAngular) {
  if (model.hasFreeFlyer()) {
    const Vector3 r = point - data.worldFromBody[0].translation;
    linear.template leftCols<3>().setIdentity();
    linear.template middleCols<3>(3) = -skew(r);  // e_k x r
    if (withAngular) angular.template middleCols<3>(3).setIdentity();
  }
  for (Path p = supportPath(model, body); p.begin != p.end; ++p.begin) {
    const Index b = *p.begin;
    const Index col = model.vIndex[b];
    const Vector3 a = axisInWorld(model, data, b);
    if (model.jointType[b] == JointType::Prismatic) {
      linear.col(col) = a;
    } else {
      linear.col(col) = a.cross(point - data.worldFromBody[b].translation);
      if (withAngular) angular.col(col) = a;
    }
  }
}

}  // namespace

Vector3 jointAxisInWorld(const Model& model, const Data& data, Index body) {
  detail::checkIndex("jointAxisInWorld", "body", body, model.bodyCount());
  return axisInWorld(model, data, body);
}

void computeJointJacobians(const Model& model, Data& data) {
  detail::checkData("computeJointJacobians", model, data);
  auto& j = data.jointJacobians;
  if (model.hasFreeFlyer()) {
    j.leftCols<6>().setZero();
    j.block<3, 3>(0, 0).setIdentity();
    j.block<3, 3>(0, 3) = skew(data.worldFromBody[0].translation);  // p x e_k
    j.block<3, 3>(3, 3).setIdentity();
  }
  const int n = model.bodyCount();
  for (Index b = 1; b < n; ++b) {
    const Index col = model.vIndex[b];
    const Vector3 a = axisInWorld(model, data, b);
    if (model.jointType[b] == JointType::Prismatic) {
      j.col(col).head<3>() = a;
      j.col(col).tail<3>().setZero();
    } else {
      j.col(col).head<3>() = data.worldFromBody[b].translation.cross(a);
      j.col(col).tail<3>() = a;
    }
  }
}

void frameJacobian(const Model& model, const Data& data, Index frame, Eigen::Ref<Matrix6X> jacobian) {
  detail::checkData("frameJacobian", model, data);
  detail::checkIndex("frameJacobian", "frame", frame, static_cast<long long>(model.frames.size()));
  detail::checkSize("frameJacobian", "jacobian (columns)", jacobian.cols(), model.nv);
  jacobian.setZero();
  const Frame& f = model.frames[frame];
  const Vector3 point = data.worldFromBody[f.body].act(f.bodyFromFrame.translation);
  writePointColumns(model, data, f.body, point, jacobian.topRows<3>(), jacobian.bottomRows<3>(), true);
}

void pointJacobian(const Model& model, const Data& data, Index body, const Vector3& pointWorld,
                   Eigen::Ref<Matrix3X> jacobian) {
  detail::checkData("pointJacobian", model, data);
  detail::checkIndex("pointJacobian", "body", body, model.bodyCount());
  detail::checkSize("pointJacobian", "jacobian (columns)", jacobian.cols(), model.nv);
  jacobian.setZero();
  writePointColumns(model, data, body, pointWorld, jacobian, jacobian, false);
}

void angularJacobian(const Model& model, const Data& data, Index body, Eigen::Ref<Matrix3X> jacobian) {
  detail::checkData("angularJacobian", model, data);
  detail::checkIndex("angularJacobian", "body", body, model.bodyCount());
  detail::checkSize("angularJacobian", "jacobian (columns)", jacobian.cols(), model.nv);
  jacobian.setZero();
  if (model.hasFreeFlyer()) jacobian.middleCols<3>(3).setIdentity();
  for (Path p = supportPath(model, body); p.begin != p.end; ++p.begin) {
    const Index b = *p.begin;
    if (model.jointType[b] != JointType::Prismatic) {
      jacobian.col(model.vIndex[b]) = axisInWorld(model, data, b);
    }
  }
}

void addAngularJacobianProjection(const Model& model, const Data& data, Index body,
                                  const Vector3& directionWorld, double scale,
                                  Eigen::Ref<Eigen::RowVectorXd> row) {
  detail::checkIndex("addAngularJacobianProjection", "body", body, model.bodyCount());
  detail::checkSize("addAngularJacobianProjection", "row", row.size(), model.nv);
  const Vector3 d = scale * directionWorld;
  if (model.hasFreeFlyer()) row.segment<3>(3) += d.transpose();
  for (Path p = supportPath(model, body); p.begin != p.end; ++p.begin) {
    const Index b = *p.begin;
    if (model.jointType[b] != JointType::Prismatic) row[model.vIndex[b]] += axisInWorld(model, data, b).dot(d);
  }
}

void addPointJacobianProjection(const Model& model, const Data& data, Index body,
                                const Vector3& pointWorld, const Vector3& directionWorld,
                                double scale, Eigen::Ref<Eigen::RowVectorXd> row) {
  detail::checkIndex("addPointJacobianProjection", "body", body, model.bodyCount());
  detail::checkSize("addPointJacobianProjection", "row", row.size(), model.nv);
  const Vector3 d = scale * directionWorld;
  if (model.hasFreeFlyer()) {
    const Vector3 r = pointWorld - data.worldFromBody[0].translation;
    row.head<3>() += d.transpose();
    row.segment<3>(3) += r.cross(d).transpose();  // d . (e_k x r) = e_k . (r x d)
  }
  for (Path p = supportPath(model, body); p.begin != p.end; ++p.begin) {
    const Index b = *p.begin;
    const Vector3 a = axisInWorld(model, data, b);
    if (model.jointType[b] == JointType::Prismatic) {
      row[model.vIndex[b]] += a.dot(d);
    } else {
      row[model.vIndex[b]] += a.dot((pointWorld - data.worldFromBody[b].translation).cross(d));
    }
  }
}

}  // namespace stance::kinematics
