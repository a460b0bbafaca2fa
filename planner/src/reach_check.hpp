#pragma once
// A sound infeasibility test that runs before any solve: every pair of contacts must
// lie no farther apart than the robot's kinematic chain between the two surfaces can
// span (kinematics::maximumPointDistance), and the joints between them must be able to
// turn the two surface normals as far apart as their environment surfaces' normals are
// (Robot::normalAngles: a sole and the knee of the same leg never both lie flat on the
// floor). A fixed contact's reference point is known; a free one lies somewhere on its
// environment polygon. A set that fails the test has no posture at all, so the
// generator reports it infeasible in microseconds instead of letting the solver
// discover it in a hundred iterations.
#include <string>

#include "stance/planner/contact.hpp"
#include "stance/planner/scene.hpp"

namespace stance::planner::detail {

// Empty when every pair is within reach; otherwise names the first pair that is not,
// with the two distances or angles. `slack` (m) and `angleSlack` (rad) absorb the
// re-check tolerance.
std::string reachConflict(const Scene& scene, const ContactSet& contacts, double slack, double angleSlack);

}  // namespace stance::planner::detail
