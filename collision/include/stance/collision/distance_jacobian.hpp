#pragma once
// Gradient of a pair distance with respect to the configuration (tangent layout of
// kinematics/model.hpp): with the witness points and normal of a DistanceResult,
//   d(distance)/dv = normal' * (J_B(pointB) - J_A(pointA)),
// J_X(p) the point Jacobian of the body carrying shape X at p. Exact where the
// witness points are unique; elsewhere (parallel features) it is one element of the
// generalised gradient (see README.md). Needs forwardKinematics first.
#include <Eigen/Core>

#include "stance/collision/distance.hpp"
#include "stance/kinematics/model.hpp"

namespace stance::collision {

// row += d(distance)/dv. bodyA / bodyB is kinematics::kNoIndex for a shape fixed in
// the world (environment). Touches only the columns of the bodies' support paths.
void addDistanceJacobian(const kinematics::Model& model, const kinematics::Data& data,
                         kinematics::Index bodyA, kinematics::Index bodyB,
                         const DistanceResult& result, Eigen::Ref<Eigen::RowVectorXd> row);

}  // namespace stance::collision
