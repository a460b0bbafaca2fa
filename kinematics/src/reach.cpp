#include "stance/kinematics/reach.hpp"

#include <algorithm>
#include <cmath>

namespace stance::kinematics {

namespace {

// Largest distance between the joint origin of `body` and its parent's frame origin.
double jointOffsetBound(const Model& model, Index body) {
  const double fixed = model.parentFromJointFrame[static_cast<std::size_t>(body)].translation.norm();
  if (model.jointType[static_cast<std::size_t>(body)] != JointType::Prismatic) return fixed;
  const Index q = model.qIndex[static_cast<std::size_t>(body)];
  return fixed + std::max(std::abs(model.lowerLimit[q]), std::abs(model.upperLimit[q]));
}

}  // namespace

double maximumPointDistance(const Model& model, Index bodyA, const Vector3& pointInA, Index bodyB,
                            const Vector3& pointInB) {
  // Walk both ends up to their common ancestor. `anchor*` is the point reached so far
  // on each side, expressed in the frame of the body the walk stands on.
  Index a = bodyA, b = bodyB;
  Vector3 anchorA = pointInA, anchorB = pointInB;
  double length = 0.0;
  auto climb = [&](Index& body, Vector3& anchor) {
    // From `anchor` in `body` to the body's joint origin (its frame origin), then to
    // the parent: the origin sits at a bounded offset in the parent's frame.
    length += anchor.norm();
    if (model.jointType[static_cast<std::size_t>(body)] == JointType::Prismatic) {
      length += jointOffsetBound(model, body);
      anchor = Vector3::Zero();  // bounded above: continue from the parent's origin
    } else {
      anchor = model.parentFromJointFrame[static_cast<std::size_t>(body)].translation;
    }
    body = model.parent[static_cast<std::size_t>(body)];
  };
  // Bodies are numbered parents first, so the higher index is never the ancestor.
  while (a != b) {
    if (a > b) {
      climb(a, anchorA);
    } else {
      climb(b, anchorB);
    }
  }
  // Both anchors are now fixed in the common ancestor's frame.
  return length + (anchorA - anchorB).norm();
}

}  // namespace stance::kinematics
