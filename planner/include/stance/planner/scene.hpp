#pragma once
/// @file
/// A robot in an environment: the collision model of both, and which collision
/// object carries each environment surface.
#include <vector>

#include "stance/collision/collision_model.hpp"
#include "stance/planner/environment.hpp"
#include "stance/planner/robot.hpp"

namespace stance::planner {

struct Scene {
  const Robot* robot = nullptr;
  Environment environment;
  collision::CollisionModel collision;
  /// environment object -> index among collision.environmentShapes()
  std::vector<int> objectShape;
};

/// The collision model of the robot's shapes and the environment's objects.
/// The robot must outlive the scene.
Scene makeScene(const Robot& robot, Environment environment);

}  // namespace stance::planner
