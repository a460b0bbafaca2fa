#pragma once
/// @file
/// Contacts and contact sets: which robot surface lies on which environment surface.
#include <vector>

#include "stance/kinematics/spatial.hpp"

namespace stance::planner {

struct Contact {
  int robotSurface = -1;        ///< index into Robot::surfaces
  int environmentSurface = -1;  ///< index into Environment::surfaces()
  /// A fixed contact keeps its placement (carried from the parent node); a free one
  /// lets the posture generator choose where on the surface and with which yaw.
  bool fixed = false;
  kinematics::Transform worldFromRobotSurface;  ///< the placement, when fixed
  /// An unloaded contact carries no force: a body that touches down, or is about to
  /// lift off, while the others hold the robot. Fixed, it is held at its placement;
  /// not fixed, only above its surface (see `clearance`), in any pose.
  bool loaded = true;
  /// For an unloaded contact: how far (m) the robot surface is off the environment
  /// surface. Fixed: held that far along its normal from the placement (a body lifting
  /// straight off or landing); 0: touching. Not fixed: every vertex of the robot
  /// polygon at least that far above the environment surface's plane, the pose free (a
  /// body that cannot rise straight, as a knee pad whose shank is folded against its
  /// thigh, tilts off instead).
  double clearance = 0.0;

  /// Held only above its surface (unloaded, not fixed).
  bool onlyAbove() const { return !loaded && !fixed; }
  bool sameSurfaces(const Contact& other) const {
    return robotSurface == other.robotSurface && environmentSurface == other.environmentSurface;
  }
  /// Where the robot surface is held: the placement, moved off the environment surface
  /// by the clearance (the robot surface's +z is its outward normal, opposed to the
  /// environment surface's).
  kinematics::Transform heldPlacement() const {
    kinematics::Transform held = worldFromRobotSurface;
    held.translation -= clearance * held.rotation.col(2);
    return held;
  }
};

using ContactSet = std::vector<Contact>;

}  // namespace stance::planner
