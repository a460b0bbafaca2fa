#pragma once
// Whether a start posture holds a contact it is given: the one test of the scenario
// loader and of ScenarioBuilder.
#include <string>

#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/contact.hpp"
#include "stance/planner/environment.hpp"
#include "stance/planner/robot.hpp"

namespace stance::planner::detail {

// Sets c fixed where the posture (forward kinematics in `data`) puts its robot
// surface; "" when that holds it (within 5 mm of the environment surface's plane and
// polygon, normals opposed within 0.05 rad), else what is off.
std::string placeStartContact(const Robot& robot, const Environment& environment, const kinematics::Data& data,
                              Contact& c);

}  // namespace stance::planner::detail
