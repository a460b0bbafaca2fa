#include "stance/planner/scene.hpp"

namespace stance::planner {

Scene makeScene(const Robot& robot, Environment environment) {
  Scene scene;
  scene.robot = &robot;
  scene.collision = robot.collision;
  for (const EnvironmentObject& object : environment.objects()) {
    if (object.kind == ObjectKind::Floor) {
      scene.objectShape.push_back(scene.collision.addPlane(object.name, object.worldFromObject));
    } else {
      scene.objectShape.push_back(scene.collision.addBox(object.name, object.worldFromObject, object.size));
    }
  }
  scene.environment = std::move(environment);
  return scene;
}

}  // namespace stance::planner
