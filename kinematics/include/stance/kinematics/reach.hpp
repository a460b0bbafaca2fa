#pragma once
/// @file
/// Configuration-independent reach: an upper bound, over every configuration within
/// the joint limits, on the distance between two points fixed on two bodies.
///
/// The bound follows the tree path between the bodies. A revolute or continuous
/// joint's origin is fixed in both its parent and its child, so consecutive origins on
/// the path are a constant distance apart; a prismatic joint adds its largest travel.
/// The triangle inequality along the path gives the bound, which is reached when the
/// chain can be stretched straight. The planner uses it to reject contact sets whose
/// surfaces are farther apart than the robot can span, before any solve.
///
/// directionAngleRange bounds the other half of reach, orientation: the angle between
/// two directions fixed on two bodies (a knee's and a sole's contact normals, say) over
/// the joint box of the joints between them.
#include "stance/kinematics/model.hpp"

namespace stance::kinematics {

/// Upper bound on |p_a(q) - p_b(q)| for pointInA fixed in bodyA's frame and pointInB
/// in bodyB's; the free-flyer's own motion does not matter (it moves both points).
/// Infinity when a prismatic joint on the path is unbounded.
double maximumPointDistance(const Model& model, Index bodyA, const Vector3& pointInA, Index bodyB,
                            const Vector3& pointInB);

/// Every angle (radians) the two directions can make lies in [lower, upper].
struct AngleRange {
  double lower = 0.0;
  double upper = 3.14159265358979323846;  ///< pi (the header stays C++17)
};

/// Bounds on the angle between directionInA (fixed in bodyA's frame) and directionInB
/// (in bodyB's) over every configuration within the joint limits. Each bound is sound
/// (branch and bound: a joint turned by d turns either direction by at most d) and
/// within `accuracy` of the attained extreme, unless 20000 evaluations per bound do not
/// get it there (an angle that a joint's motion leaves constant is the slow case); then
/// it is looser, still sound. [0, pi] when more than `maxJoints` rotating joints lie
/// between the bodies.
AngleRange directionAngleRange(const Model& model, Index bodyA, const Vector3& directionInA, Index bodyB,
                               const Vector3& directionInB, double accuracy, int maxJoints);

}  // namespace stance::kinematics
