#include "stance/collision/distance_jacobian.hpp"

#include "stance/kinematics/jacobians.hpp"

namespace stance::collision {

void addDistanceJacobian(const kinematics::Model& model, const kinematics::Data& data,
                         kinematics::Index bodyA, kinematics::Index bodyB,
                         const DistanceResult& result, Eigen::Ref<Eigen::RowVectorXd> row) {
  if (bodyB != kinematics::kNoIndex)
    kinematics::addPointJacobianProjection(model, data, bodyB, result.pointB, result.normal, 1.0, row);
  if (bodyA != kinematics::kNoIndex)
    kinematics::addPointJacobianProjection(model, data, bodyA, result.pointA, result.normal, -1.0, row);
}

}  // namespace stance::collision
