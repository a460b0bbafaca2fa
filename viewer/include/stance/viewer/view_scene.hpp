#pragma once
/// @file
/// What the viewer page draws, computed in C++ from a plan: the robot's collision
/// shapes placed by forward kinematics at every node, the active contacts, the
/// support polygon, the centre of mass and the axes of held tools.
#include <string>
#include <vector>

#include "stance/collision/collision_model.hpp"
#include "stance/planner/robot.hpp"
#include "stance/formats/plan_file.hpp"

namespace stance::viewer {

using kinematics::Transform;
using kinematics::Vector3;

struct ViewContact {
  std::string robotSurface;
  std::string environmentSurface;
  bool created = false;          ///< the contact made at this node
  std::vector<Vector3> polygon;  ///< the robot surface's polygon, world
  std::vector<int> shapes;       ///< robot shapes on the body that carries the surface
};

struct ToolAxis {
  std::string name;
  Vector3 origin = Vector3::Zero();
  Vector3 axis = Vector3::UnitZ();  ///< unit, world
};

struct ViewNode {
  int id = 0;
  double potential = 0.0;
  std::vector<Transform> worldFromShape;  ///< per collision::CollisionModel::robotShapes()
  Vector3 centerOfMass = Vector3::Zero();
  std::vector<ViewContact> contacts;
  /// Convex hull of the contact polygons seen from above (CCW, xy), drawn at height
  /// supportHeight (the lowest contact vertex): the static support region on flat
  /// ground, and its horizontal shadow when hands or knees help.
  std::vector<Eigen::Vector2d> supportPolygon;
  double supportHeight = 0.0;
  std::vector<ToolAxis> tools;
};

/// One frame of the plan's motion: the robot's shapes at a motion sample.
struct ViewFrame {
  double time = 0.0;
  int transition = 0;  ///< between nodes transition and transition + 1
  std::vector<Transform> worldFromShape;
  Vector3 centerOfMass = Vector3::Zero();
};

struct ViewScene {
  const formats::PlanFile* plan = nullptr;
  const collision::CollisionModel* collision = nullptr;
  std::vector<ViewNode> nodes;
  /// The motion, at most kMaxFrames samples of it (evenly thinned, the last kept):
  /// enough to watch, and the page stays a few megabytes.
  std::vector<ViewFrame> motion;
  static constexpr int kMaxFrames = 1500;
};

/// Checks the plan against the robot (q names and sizes, surface and tool names) and
/// runs forward kinematics for every node. Throws std::runtime_error naming the plan
/// file and the field. The plan and the collision model must outlive the scene.
ViewScene buildViewScene(const formats::PlanFile& plan, const planner::Robot& robot,
                         const collision::CollisionModel& collision);

/// The scene as compact JSON for the page (the format is private to viewer/web).
std::string viewSceneJson(const ViewScene& scene);

}  // namespace stance::viewer
