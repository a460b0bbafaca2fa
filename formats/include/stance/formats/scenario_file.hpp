#pragma once
/// @file
/// Scenario files (format: scenarios/README.md): the robot, the environment, the
/// start, the goal, the guide, the tasks and the planner's settings. A scenario can
/// also be built in code (planner::ScenarioBuilder); a file is one way to build it.
#include <string>

#include "stance/planner/scenario.hpp"

namespace stance::formats {

/// Reads the scenario and the robot it names (its path relative to the scenario's
/// directory). Every key is checked against the keys its section allows. Throws
/// std::runtime_error "<file>:<line>:<column>: <field>: expected ...".
planner::Scenario loadScenario(const std::string& path);

}  // namespace stance::formats
