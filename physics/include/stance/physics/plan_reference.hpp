#pragma once
/// @file
/// What a simulation follows: the plan's motion (time, q, static torques and the
/// contacts held at each sample) and its nodes, in the robot's model, with the scene as
/// MuJoCo obstacles. Read from a plan file with every name resolved.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "stance/physics/mujoco_model.hpp"
#include "stance/planner/robot.hpp"
#include "stance/formats/plan_file.hpp"

namespace stance::physics {

struct HeldContact {
  int id = 0;              ///< the same robot surface on the same scene surface has the same id
  Index frame = 0;         ///< the robot surface's kinematics frame
  Vector3 pointInFrame = Vector3::Zero();  ///< its reference point (polygon centroid)
  int obstacle = 0;        ///< index into PlanReference::obstacles of the scene surface's object
  bool loaded = true;      ///< carries the robot (else touches or hovers)
};

struct ReferenceSample {
  double time = 0.0;        ///< s
  Eigen::VectorXd q;        ///< stance layout
  Eigen::VectorXd torques;  ///< static torques (nv); zero where the plan gives none
  std::vector<HeldContact> contacts;
};

struct PlanReference {
  std::vector<Obstacle> obstacles;
  std::vector<std::string> contactNames;  ///< by HeldContact::id: "robot surface on scene surface"
  /// The motion up to the first transition the plan could not make (all of it when
  /// complete), and how many nodes it reaches (node 0 included).
  std::vector<ReferenceSample> motion;
  bool motionComplete = false;
  int nodesReached = 0;
  std::vector<ReferenceSample> nodes;  ///< each node's witness, all its contacts loaded
};

/// Throws std::runtime_error "<plan path>: <field>: ..." when the plan has no motion,
/// or names a joint, surface or object the robot or the plan's scene lacks, or its q
/// does not fit the robot.
PlanReference planReference(const formats::PlanFile& plan, const planner::Robot& robot);

/// The robot's contact surfaces as pads 4 mm thick, their outer faces on the surfaces.
std::vector<ContactPad> contactPads(const planner::Robot& robot);

}  // namespace stance::physics
