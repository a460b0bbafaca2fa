#pragma once
/// @file
/// Contact surfaces from mc_rtc's robot surface description files (RSDF): each
/// `<planar_surface name link>` with its `<origin>` and `<points><point xy/>...</points>`
/// polygon becomes a robot surface on a new frame named after it.
///
/// An RSDF surface's +z points into the robot (in mc_rtc, a robot surface in contact
/// has the same frame as the environment surface it touches); stance's point out of
/// it, so each frame is turned half a turn about its x axis and the polygon mirrored
/// with it. Cylindrical and gripper surfaces are not planar contacts and are skipped.
#include <string>
#include <vector>

#include "stance/planner/robot.hpp"

namespace stance::formats {

/// Reads the planar surfaces of one RSDF file (or of every *.rsdf file of a directory,
/// by name) onto `robot`: a frame per surface on its link, a contact surface per frame.
/// Throws std::runtime_error "`<file>`:`<line>`: `<element>`: expected ..." for XML that does
/// not parse, an unknown link, a surface name already used by a frame or surface, or a
/// polygon that is not convex with at least 3 vertices.
void addRsdfSurfaces(planner::Robot& robot, const std::string& path);

}  // namespace stance::formats
