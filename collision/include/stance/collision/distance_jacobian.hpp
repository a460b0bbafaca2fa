#pragma once
/// @file
/// Gradient of a pair distance with respect to the configuration (tangent layout of
/// kinematics/model.hpp): with the witness points and normal of a DistanceResult,
///   d(distance)/dv = normal' * (J_B(pointB) - J_A(pointA)),
/// J_X(p) the point Jacobian of the body carrying shape X at p. Exact where the
/// witness points are unique; elsewhere (parallel features) it is one element of the
/// generalised gradient (see README.md). Needs forwardKinematics first.
#include <Eigen/Core>

#include "stance/collision/distance.hpp"
#include "stance/kinematics/model.hpp"

namespace stance::collision {

using JointMotions = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// row += d(distance)/dv. bodyA / bodyB is kinematics::kNoIndex for a shape fixed in
/// the world (environment). Touches only the columns of the bodies' support paths.
void addDistanceJacobian(const kinematics::Model& model, const kinematics::Data& data,
                         kinematics::Index bodyA, kinematics::Index bodyB,
                         const DistanceResult& result, Eigen::Ref<Eigen::RowVectorXd> row);

/// The motion of every tangent coordinate at one configuration (6 x nv): column k is
/// [velocity of the point at the world origin; angular velocity], world axes, for
/// v = e_k; the layout of kinematics::Data::jointJacobians. Computed once per
/// configuration, it makes each pair's gradient one dot product per column.
void computeJointMotions(const kinematics::Model& model, const kinematics::Data& data, JointMotions& motions);

/// row = d(distance)/dv from precomputed joint motions (overwrites the whole row).
/// Columns shared by both bodies' paths cost one 3-vector dot: there the two witness
/// points move together and only (pointB - pointA) x normal remains.
void setDistanceJacobian(const kinematics::Model& model, const JointMotions& motions, kinematics::Index bodyA,
                         kinematics::Index bodyB, const DistanceResult& result, Eigen::Ref<Eigen::RowVectorXd> row);

}  // namespace stance::collision
