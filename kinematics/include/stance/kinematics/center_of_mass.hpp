#pragma once
#include "stance/kinematics/jacobians.hpp"

namespace stance::kinematics {

/// World centre of mass of the whole robot, after forwardKinematics. Also fills
/// data.subtreeMassMoment, which centerOfMassJacobian reuses: O(n) in all.
const Vector3& centerOfMass(const Model& model, Data& data);

/// 3 x nv Jacobian of the centre of mass (world axes), after centerOfMass().
void centerOfMassJacobian(const Model& model, const Data& data, Eigen::Ref<Matrix3X> jacobian);

}  // namespace stance::kinematics
