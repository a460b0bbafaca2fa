#pragma once
/// @file
/// Scenario files (format: scenarios/README.md): the robot, the environment, the
/// start, the goal, the guide, the tasks and the planner's settings. A scenario can
/// also be built in code (planner::ScenarioBuilder); a file is one way to build it.
#include <functional>
#include <string>

#include "stance/planner/scenario.hpp"

namespace stance::formats {

/// Reads the scenario and the robot it names (its path relative to the scenario's
/// directory). Every key is checked against the keys its section allows. Throws
/// std::runtime_error "<file>:<line>:<column>: <field>: expected ...".
planner::Scenario loadScenario(const std::string& path);

/// Reads a robot sidecar for loadScenario: formats::loadRobot, or a cache of robots
/// already loaded when many scenarios share one (a robot's load, its URDF and the
/// angle ranges of its surfaces' normals, costs several times the rest of a scenario).
using RobotLoader = std::function<planner::Robot(const std::string& sidecarPath)>;

/// loadScenario with the robot read by `loadRobotFile` (given the sidecar's path,
/// relative paths resolved, after checking the file exists); what it throws is
/// reported as the scenario's `robot` field.
planner::Scenario loadScenario(const std::string& path, const RobotLoader& loadRobotFile);

}  // namespace stance::formats
