#pragma once
#include "stance/kinematics/model.hpp"

namespace stance::kinematics {

/// Places every body in the world for configuration q (layout in model.hpp):
/// fills data.worldFromBody. The root quaternion must be unit (see integrate()).
void forwardKinematics(const Model& model, Data& data, const Eigen::Ref<const Eigen::VectorXd>& q);

/// World placement of a frame, after forwardKinematics.
inline Transform frameTransform(const Model& model, const Data& data, Index frame) {
  const Frame& f = model.frames[frame];
  return data.worldFromBody[f.body] * f.bodyFromFrame;
}

/// Rotation of a body relative to its joint frame for joint coordinate value
/// (cos, sin) about a unit axis; used by FK and by tests.
Matrix3 jointRotation(AxisKind kind, const Vector3& axis, double cosine, double sine);

}  // namespace stance::kinematics
