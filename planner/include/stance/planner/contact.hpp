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
  // An unloaded contact (fixed) is held in place but carries no force: a body that
  // touches down, or is about to lift off, while the others hold the robot.
  bool loaded = true;
  // For an unloaded contact: the robot surface held this far (m) off the environment
  // surface, along its normal (a body lifting off or landing); 0: touching.
  double clearance = 0.0;

  bool sameSurfaces(const Contact& other) const {
    return robotSurface == other.robotSurface && environmentSurface == other.environmentSurface;
  }
  // Where the robot surface is held: the placement, moved off the environment surface
  // by the clearance (the robot surface's +z is its outward normal, opposed to the
  // environment surface's).
  kinematics::Transform heldPlacement() const {
    kinematics::Transform held = worldFromRobotSurface;
    held.translation -= clearance * held.rotation.col(2);
    return held;
  }
};

using ContactSet = std::vector<Contact>;

}  // namespace stance::planner
