#pragma once
/// @file
/// Jacobians. All need forwardKinematics() first.
///
/// Frame convention ("world-aligned"): a 6 x nv Jacobian maps v to [linear; angular]
/// where linear is the velocity of the point itself and both parts are expressed in
/// world axes. A 3 x nv point Jacobian is the linear part only. Columns of joints not
/// on the body's path to the root are zero.
#include "stance/kinematics/model.hpp"

namespace stance::kinematics {

using Matrix6X = Eigen::Matrix<double, 6, Eigen::Dynamic>;
using Matrix3X = Eigen::Matrix<double, 3, Eigen::Dynamic>;

/// All joint Jacobians in one pass, into data.jointJacobians (see Data for the layout:
/// spatial columns taken at the world origin).
void computeJointJacobians(const Model& model, Data& data);

/// World axis of a body's joint (unit), after forwardKinematics.
Vector3 jointAxisInWorld(const Model& model, const Data& data, Index body);

/// 6 x nv Jacobian of a frame's origin.
void frameJacobian(const Model& model, const Data& data, Index frame, Eigen::Ref<Matrix6X> jacobian);

/// 3 x nv Jacobian of a point fixed on `body`, given by its world position.
void pointJacobian(const Model& model, const Data& data, Index body, const Vector3& pointWorld,
                   Eigen::Ref<Matrix3X> jacobian);

/// row += scale * direction' * J(point): the gradient of a distance along a world
/// direction, touching only the columns of the body's support path. For collision
/// distance gradients without forming a 3 x nv matrix.
void addPointJacobianProjection(const Model& model, const Data& data, Index body,
                                const Vector3& pointWorld, const Vector3& directionWorld,
                                double scale, Eigen::Ref<Eigen::RowVectorXd> row);

/// row += scale * direction' * J_angular(body): the gradient of an angle about a
/// world direction (e.g. of n.e for a body-fixed axis n: direction = n x e).
void addAngularJacobianProjection(const Model& model, const Data& data, Index body,
                                  const Vector3& directionWorld, double scale,
                                  Eigen::Ref<Eigen::RowVectorXd> row);

/// 3 x nv Jacobian of the angular velocity of a body (world axes).
void angularJacobian(const Model& model, const Data& data, Index body, Eigen::Ref<Matrix3X> jacobian);

}  // namespace stance::kinematics
