#pragma once
/// @file
/// A plan file (docs/plan-schema.md) read back, every field checked on the way in:
/// what the viewer, the figures, `stance export` and `stance simulate` use, by name
/// (surfaces, joints) as the file holds it; and the writer of a planner::Plan. Both
/// ends use the same JSON library.
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "stance/kinematics/spatial.hpp"
#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::formats {

using kinematics::Transform;
using kinematics::Vector3;

struct PlanContact {
  std::string robotSurface;
  std::string environmentSurface;
  bool fixed = true;  ///< false: the contact created at this node
};

/// Static joint torques by joint name, in the file's order (empty: the plan has none).
using JointTorques = std::vector<std::pair<std::string, double>>;

struct PlanFileNode {
  int id = 0;
  int parent = -1;  ///< the node before's id (-1: the root)
  double potential = 0.0;
  std::vector<PlanContact> contacts;
  Eigen::VectorXd q;
  JointTorques torques;
};

struct PlanFileObject {
  std::string name;
  bool floor = false;  ///< the plane z = position.z, solid below; else a box
  Transform worldFromObject;
  Vector3 size = Vector3::Zero();  ///< box full edge lengths
};

struct PlanFileSurface {
  std::string name;
  std::string object;  ///< the environment object it lies on
  Transform worldFromSurface;
  std::vector<Eigen::Vector2d> polygon;  ///< in the surface frame
  double friction = 0.0;  ///< Coulomb coefficient
};

struct ExploredWaist {
  Vector3 waist = Vector3::Zero();
  bool kept = true;
};

/// A contact held at a motion sample: loaded ones carry the robot; unloaded ones touch
/// (clearance 0) or hover that far off: straight off the node's placement (fixed), or
/// only above the surface, in any pose (not fixed).
struct PlanHeldContact {
  std::string robotSurface;
  std::string environmentSurface;
  bool loaded = true;
  double clearance = 0.0;  ///< m
  bool fixed = true;
};

/// One sample of the plan's motion.
struct PlanMotionSample {
  int transition = 0;  ///< index of its transition (between nodes transition and transition + 1)
  double time = 0.0;   ///< s
  Eigen::VectorXd q;
  std::vector<PlanHeldContact> contacts;
  JointTorques torques;
};

struct PlanFile {
  std::string path;
  std::string scenario;
  std::string robot;
  std::vector<std::string> qNames;
  std::vector<std::string> heldTools;
  bool bodyFields = true;
  bool partial = false;  ///< the nodes end short of the goal (PlanStatistics::partial)
  int nodesGenerated = 0;
  double seconds = 0.0;
  std::vector<PlanFileNode> nodes;
  std::vector<ExploredWaist> exploration;
  /// The motion, when the plan has one: its samples in time order (a transition's first
  /// sample, equal to the previous one's last, left out), and whether it is complete.
  bool hasMotion = false;
  bool motionComplete = false;
  std::vector<PlanMotionSample> motion;
  std::vector<bool> transitionOk;  ///< per transition: made (its samples reach the next node)
  std::vector<PlanFileObject> objects;
  std::vector<PlanFileSurface> surfaces;
};

/// Reads PLAN.json. Throws std::runtime_error "<path>: <field>: expected ..." for a
/// missing file, malformed JSON (with line and column) or a missing or mistyped field.
PlanFile readPlanFile(const std::string& path);
PlanFile parsePlanText(const std::string& text, const std::string& path);

/// Writes the plan as JSON (schema: docs/plan-schema.md): whole or not at all (a
/// temporary file renamed into place). Throws std::runtime_error naming the path.
void writePlanJson(const planner::Plan& plan, const planner::Scenario& scenario, const std::string& path);

}  // namespace stance::formats
