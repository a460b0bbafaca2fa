#pragma once
/// @file
/// Robot files: a stance sidecar (robots/README.md) and the URDF it names. The URDF
/// alone is read by kinematics::loadUrdfFile, so that a kinematics user needs
/// nothing beyond Eigen and urdfdom; everything else a robot file holds is read here.
#include <string>

#include "stance/collision/collision_model.hpp"
#include "stance/planner/robot.hpp"

namespace stance::formats {

/// Reads the sidecar and the URDF it names: the kinematic model, the collision shapes
/// and self-collision filters, the contact surfaces, tools and named postures. Throws
/// std::runtime_error "<file>:<line>:<column>: <element>: expected ...".
planner::Robot loadRobot(const std::string& sidecarPath);

/// Where the sidecar of robot `name` (as a plan names it) lives under robotsDirectory:
/// `<name>/<name>.stance.yaml`. Throws naming `fileNaming` (the plan) and the robot
/// when the name is not a plain name or there is no such file.
std::string robotSidecarPath(const std::string& robotsDirectory, const std::string& name,
                             const std::string& fileNaming);

/// The collision part of a sidecar alone (shapes and self-collision filters), for a
/// model read elsewhere. Errors as loadRobot's.
collision::CollisionModel loadCollisionModel(const kinematics::Model& model, const std::string& sidecarPath);
/// The same from the sidecar's text; `sourceName` names it in errors.
collision::CollisionModel loadCollisionModelFromString(const kinematics::Model& model, const std::string& yaml,
                                                       const std::string& sourceName);

}  // namespace stance::formats
