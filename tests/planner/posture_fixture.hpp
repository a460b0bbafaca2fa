#pragma once
// Shared set-up of the posture tests: hrp2c in a small world with a floor, a table
// and a chair, and helpers to build contact sets.
#include <gtest/gtest.h>

#include <memory>

#include "stance/kinematics/kinematics.hpp"

#include "stance/planner/posture_check.hpp"
#include "stance/planner/posture_generator.hpp"

namespace stance::testing {

using namespace stance::planner;
using kinematics::Quaternion;

inline const Robot& hrp2c() {
  static const Robot robot = loadRobot(std::string(STANCE_SOURCE_DIR) + "/robots/hrp2c/hrp2c.stance.yaml");
  return robot;
}

// Floor; a table (top 0.72 m) 0.45 m in front; a chair (seat 0.45 m) behind the robot;
// a low table (underside 0.65 m) far to the side for crawling.
inline Environment catalogueEnvironment() {
  Environment env;
  env.addFloor("floor");
  env.addBox("table_top", Transform(Matrix3::Identity(), Vector3(0.75, 0.0, 0.70)), Vector3(0.6, 1.0, 0.04));
  env.addBoxFaceSurface("table", "table_top", BoxFace::PlusZ, 0.7, 0.02);
  env.addBox("chair_seat", Transform(Matrix3::Identity(), Vector3(-0.35, 0.0, 0.43)), Vector3(0.4, 0.45, 0.04));
  env.addBoxFaceSurface("chair", "chair_seat", BoxFace::PlusZ, 0.7, 0.01);
  env.addBox("wall", Transform(Matrix3::Identity(), Vector3(0.0, 2.5, 1.0)), Vector3(2.0, 0.1, 2.0));
  env.addBoxFaceSurface("wall_face", "wall", BoxFace::MinusY, 0.7, 0.05);
  // Out of reach: a table 3 m away, a step 2.2 m to the side.
  env.addBox("far_table_top", Transform(Matrix3::Identity(), Vector3(3.5, 0.0, 0.70)), Vector3(0.6, 1.0, 0.04));
  env.addBoxFaceSurface("far_table", "far_table_top", BoxFace::PlusZ, 0.7, 0.02);
  env.addBox("far_step_box", Transform(Matrix3::Identity(), Vector3(0.0, -2.2, 0.05)), Vector3(0.4, 0.4, 0.1));
  env.addBoxFaceSurface("far_step", "far_step_box", BoxFace::PlusZ, 0.7, 0.0);
  // A low table far behind, for crawling under (underside at 0.62 m).
  env.addBox("low_table_top", Transform(Matrix3::Identity(), Vector3(-1.0, -1.0, 0.64)), Vector3(1.2, 1.0, 0.04));
  return env;
}

inline Contact contact(const Scene& scene, const std::string& robotSurface, const std::string& envSurface) {
  Contact c;
  c.robotSurface = scene.robot->surfaceIndex(robotSurface);
  c.environmentSurface = scene.environment.surfaceIndex(envSurface);
  EXPECT_GE(c.robotSurface, 0) << robotSurface;
  EXPECT_GE(c.environmentSurface, 0) << envSurface;
  return c;
}

}  // namespace stance::testing
