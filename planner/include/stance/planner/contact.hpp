#pragma once
// Contacts and contact sets: which robot surface lies on which environment surface.
#include <vector>

#include "stance/kinematics/spatial.hpp"

namespace stance::planner {

struct Contact {
  int robotSurface = -1;        // index into Robot::surfaces
  int environmentSurface = -1;  // index into Environment::surfaces()
  // A fixed contact keeps its placement (carried from the parent node); a free one
  // lets the posture generator choose where on the surface and with which yaw.
  bool fixed = false;
  kinematics::Transform worldFromRobotSurface;  // the placement, when fixed

  bool sameSurfaces(const Contact& other) const {
    return robotSurface == other.robotSurface && environmentSurface == other.environmentSurface;
  }
};

using ContactSet = std::vector<Contact>;

}  // namespace stance::planner
