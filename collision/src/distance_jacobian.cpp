#include "stance/collision/distance_jacobian.hpp"
#include "stance/kinematics/detail/argument_check.hpp"

#include "stance/kinematics/jacobians.hpp"

namespace stance::collision {
namespace {

using kinematics::Index;
using Wrench = Eigen::Matrix<double, 6, 1>;

// A unit force along n applied at p, as a wrench at the world origin [n; p x n]:
// its dot product with a joint motion is n . (velocity of p).
inline Wrench wrenchAt(const Vector3& p, const Vector3& n) {
  Wrench w;
  w.head<3>() = n;
  w.tail<3>() = p.cross(n);
  return w;
}

}  // namespace

void addDistanceJacobian(const kinematics::Model& model, const kinematics::Data& data,
                         kinematics::Index bodyA, kinematics::Index bodyB,
                         const DistanceResult& result, Eigen::Ref<Eigen::RowVectorXd> row) {
  if (bodyB != kinematics::kNoIndex)
    kinematics::addPointJacobianProjection(model, data, bodyB, result.pointB, result.normal, 1.0, row);
  if (bodyA != kinematics::kNoIndex)
    kinematics::addPointJacobianProjection(model, data, bodyA, result.pointA, result.normal, -1.0, row);
}

void computeJointMotions(const kinematics::Model& model, const kinematics::Data& data, JointMotions& motions) {
  kinematics::detail::checkData("computeJointMotions", model, data);
  motions.resize(6, model.nv);
  if (model.rootNv == 6) {
    // Root linear velocity moves every point alike; root angular velocity w moves
    // the point at the origin by w x (0 - root) = root x w.
    motions.leftCols<6>().setZero();
    motions.block<3, 3>(0, 0).setIdentity();
    motions.block<3, 3>(0, 3) = kinematics::skew(data.worldFromBody[0].translation);
    motions.block<3, 3>(3, 3).setIdentity();
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    auto column = motions.col(model.vIndex[b]);
    const Vector3 axis = kinematics::jointAxisInWorld(model, data, b);
    if (model.jointType[b] == kinematics::JointType::Prismatic) {
      column.head<3>() = axis;
      column.tail<3>().setZero();
    } else {
      column.head<3>() = data.worldFromBody[b].translation.cross(axis);
      column.tail<3>() = axis;
    }
  }
}

void setDistanceJacobian(const kinematics::Model& model, const JointMotions& motions, kinematics::Index bodyA,
                         kinematics::Index bodyB, const DistanceResult& result, Eigen::Ref<Eigen::RowVectorXd> row) {
  kinematics::detail::checkSize("setDistanceJacobian", "motions (columns)", motions.cols(), model.nv);
  kinematics::detail::checkSize("setDistanceJacobian", "row", row.size(), model.nv);
  kinematics::detail::checkIndex("setDistanceJacobian", "bodyA", bodyA, model.bodyCount(), kinematics::kNoIndex);
  kinematics::detail::checkIndex("setDistanceJacobian", "bodyB", bodyB, model.bodyCount(), kinematics::kNoIndex);
  row.setZero();
  const Vector3& n = result.normal;
  const Index* pathA = nullptr;
  const Index* endA = nullptr;
  const Index* pathB = nullptr;
  const Index* endB = nullptr;
  const Index* support = model.supportBodies.data();
  if (bodyA != kinematics::kNoIndex) {
    pathA = support + model.supportOffset[bodyA];
    endA = support + model.supportOffset[bodyA + 1];
  }
  if (bodyB != kinematics::kNoIndex) {
    pathB = support + model.supportOffset[bodyB];
    endB = support + model.supportOffset[bodyB + 1];
  }
  // Root columns and the common part of the paths (both paths start at the root).
  if (pathA != nullptr && pathB != nullptr) {
    const Vector3 moment = (result.pointB - result.pointA).cross(n);
    if (model.rootNv == 6) row.segment<3>(3) = moment.transpose();  // linear columns: n - n = 0
    for (; pathA != endA && pathB != endB && *pathA == *pathB; ++pathA, ++pathB) {
      const Index k = model.vIndex[*pathA];
      row[k] = moment.dot(motions.col(k).tail<3>());
    }
  } else if (model.rootNv == 6) {
    // One body only: the root columns are that body's.
    const double sign = pathB != nullptr ? 1.0 : -1.0;
    const Wrench w = sign * wrenchAt(pathB != nullptr ? result.pointB : result.pointA, n);
    row.head<6>() = w.transpose() * motions.leftCols<6>();
  }
  if (pathB != nullptr) {
    const Wrench w = wrenchAt(result.pointB, n);
    for (; pathB != endB; ++pathB) {
      const Index k = model.vIndex[*pathB];
      row[k] = w.dot(motions.col(k));
    }
  }
  if (pathA != nullptr) {
    const Wrench w = wrenchAt(result.pointA, n);
    for (; pathA != endA; ++pathA) {
      const Index k = model.vIndex[*pathA];
      row[k] = -w.dot(motions.col(k));
    }
  }
}

}  // namespace stance::collision
