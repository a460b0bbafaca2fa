#pragma once
/// @file
/// A robot as the planner sees it: the kinematic model, its collision shapes, its
/// contact surfaces, the tools it carries and its named postures, read from a URDF
/// and its stance sidecar (robots/README.md) by formats::loadRobot.
#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "stance/collision/collision_model.hpp"
#include "stance/kinematics/model.hpp"
#include "stance/kinematics/reach.hpp"

namespace stance::planner {

using kinematics::Index;
using kinematics::Matrix3;
using kinematics::Transform;
using kinematics::Vector3;
using Vector2 = Eigen::Vector2d;

/// A planar convex polygon on a robot link: it lies in the xy-plane of `frame`, whose
/// +z axis is the outward normal. Vertices counter-clockwise seen from +z.
struct RobotSurface {
  std::string name;
  Index frame = 0;  ///< kinematics frame
  std::vector<Vector2> polygon;
  Vector2 centre = Vector2::Zero();  ///< the contact's reference point (polygon centroid)
};

/// A carried object: `axis` (unit, in `frame`) is the object's axis n(q) (eq. 10).
struct Tool {
  std::string name;
  Index frame = 0;
  Vector3 axis = Vector3::UnitZ();
};

struct Robot {
  std::string name;
  std::string sidecarPath;
  std::string urdfPath;
  kinematics::Model model;
  /// The robot's shapes and self-collision filters, no environment: each Scene
  /// copies it and adds its environment's objects.
  collision::CollisionModel collision;
  std::vector<RobotSurface> surfaces;
  std::vector<Tool> tools;
  /// Named postures as full configurations (root at the origin, upright, at the
  /// sidecar's root_height when given).
  std::map<std::string, Eigen::VectorXd> postures;
  /// For surfaces i and j, entry i * surfaces.size() + j: the angles their normals can
  /// make over the joint limits (kinematics::directionAngleRange). Filled by
  /// formats::loadRobot (computeNormalAngles); of any other size than surfaces² (left empty),
  /// nothing is known.
  std::vector<kinematics::AngleRange> normalAngles;

  int surfaceIndex(const std::string& name) const;  ///< -1 when absent
  int toolIndex(const std::string& name) const;     ///< -1 when absent
};

/// Fills robot.normalAngles for its surfaces.
void computeNormalAngles(Robot& robot);


}  // namespace stance::planner
