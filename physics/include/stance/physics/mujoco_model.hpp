#pragma once
/// @file
/// The robot and its scene as a MuJoCo model, for checking plans where physics decides.
///
/// The MJCF is written from stance's own kinematic model (the same bodies, joint
/// placements, axes, limits and inertias as the planner uses; not MuJoCo's URDF
/// importer, which would drop the sidecar's collision shapes) and the robot's
/// collision shapes, with the scene's boxes and floor as static geoms:
///  - the root body carries a free joint; every stance joint is a hinge (slide for a
///    prismatic joint) with a torque motor limited to the URDF effort limit;
///  - armature: each joint gets the reflected rotor inertia of a geared actuator,
///    estimated as armaturePerEffort x its effort limit (HRP-2's harmonic drives
///    reflect 0.1-0.4 kg m^2 at 100-300 N m joints); it is what keeps a stiff position
///    servo on a light link stable at a millisecond step, as on the real robot;
///  - the robot's contact surfaces as pads (ContactPad) beside its collision shapes;
///  - contacts: robot against scene through the geoms' type masks, robot against
///    itself only for the pairs the collision model checks (so MuJoCo sees the same
///    self-collision filter as the planner); friction per scene object from its
///    contact surfaces (the least of them, as a box has one coefficient in MuJoCo);
///    elliptic cones; stiff contacts (time constant contactTimeConstant).
/// Rounded shapes keep their outer size (a rounded box becomes a box); a convex
/// hull's rounding is dropped.
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "stance/collision/collision_model.hpp"
#include "stance/kinematics/model.hpp"

struct mjModel_;
struct mjData_;

namespace stance::physics {

using kinematics::Index;
using kinematics::Transform;
using kinematics::Vector3;

/// A scene object as MuJoCo gets it.
struct Obstacle {
  std::string name;
  bool floor = false;               ///< the plane z = 0 of worldFromObject, solid below; else a box
  Transform worldFromObject;
  Vector3 size = Vector3::Zero();   ///< box full edge lengths
  double friction = 0.7;            ///< Coulomb coefficient
};

/// A robot contact surface as a thin box on its body: the support a real robot's soles
/// and knee or forearm pads give, which the collision shapes (capsules round a shank)
/// do not. Its outer face is the surface's polygon's bounding rectangle.
struct ContactPad {
  std::string name;
  Index body = 0;
  Transform bodyFromPad;                 ///< the box's centre and axes
  Vector3 halfExtents = Vector3::Zero();
};

struct ModelSettings {
  double timestep = 0.001;             ///< s
  double contactTimeConstant = 0.005;  ///< s, MuJoCo solref[0]; at least twice the step
  double armaturePerEffort = 1e-3;     ///< kg m^2 per N m of effort limit
  double defaultEffort = 100.0;        ///< N m for a joint whose URDF gives no effort limit

  /// Throws std::invalid_argument naming the field.
  void validate() const;
};

class MujocoModel {
 public:
  /// Throws std::runtime_error with MuJoCo's message when the model does not compile.
  MujocoModel(const kinematics::Model& model, const collision::CollisionModel& robotShapes,
              const std::vector<Obstacle>& obstacles, const std::vector<ContactPad>& pads = {},
              const ModelSettings& settings = {});
  ~MujocoModel();
  MujocoModel(const MujocoModel&) = delete;
  MujocoModel& operator=(const MujocoModel&) = delete;

  const mjModel_* get() const { return model_; }
  const std::string& mjcf() const { return mjcf_; }
  const kinematics::Model& kinematics() const { return *kinematics_; }

  /// MuJoCo body of stance body b.
  int mujocoBody(Index body) const { return mujocoBody_[body]; }
  /// For a MuJoCo geom: the stance body carrying it (-1: a scene geom) and the obstacle
  /// it is (-1: a robot geom).
  int robotBodyOfGeom(int geom) const { return robotBodyOfGeom_[geom]; }
  int obstacleOfGeom(int geom) const { return obstacleOfGeom_[geom]; }
  /// Effort limit of the motor at the joint of stance body b (b >= 1).
  double effort(Index body) const { return effort_[body]; }

  /// Writes q (stance layout) into data->qpos and zeroes the velocities; then runs
  /// MuJoCo's forward pass so positions and contacts are current.
  void setConfiguration(mjData_* data, const Eigen::VectorXd& q) const;
  /// The stance configuration of data->qpos.
  Eigen::VectorXd configuration(const mjData_* data) const;
  /// Position and velocity of the joint of stance body b (b >= 1), and its motor's
  /// command (N m).
  double jointPosition(const mjData_* data, Index body) const;
  double jointVelocity(const mjData_* data, Index body) const;
  double& control(mjData_* data, Index body) const;

 private:
  const kinematics::Model* kinematics_;
  mjModel_* model_ = nullptr;
  std::string mjcf_;
  std::vector<int> mujocoBody_;
  std::vector<int> robotBodyOfGeom_, obstacleOfGeom_;
  std::vector<int> qposOfBody_, dofOfBody_, actuatorOfBody_;
  std::vector<double> effort_;
};

/// The MJCF text MujocoModel compiles (exposed for `stance simulate --save-model`).
std::string writeMjcf(const kinematics::Model& model, const collision::CollisionModel& robotShapes,
                      const std::vector<Obstacle>& obstacles, const std::vector<ContactPad>& pads,
                      const ModelSettings& settings);

}  // namespace stance::physics
