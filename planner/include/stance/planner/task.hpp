#pragma once
/// @file
/// Tasks (paper section III, eq. 8): extra equalities g(q) = 0 and inequalities
/// h(q) <= 0 that every witness posture must satisfy, such as keeping a carried
/// glass vertical (eq. 10) or looking at a target.
#include <memory>
#include <string>

#include "stance/kinematics/jacobians.hpp"
#include "stance/planner/contact.hpp"
#include "stance/planner/robot.hpp"

namespace stance::planner {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// What a task may look at besides the configuration.
struct TaskContext {
  const Robot* robot = nullptr;
  const ContactSet* contacts = nullptr;
  /// World reference point of each contact's robot surface, after forward kinematics.
  const std::vector<Vector3>* contactPoints = nullptr;
  kinematics::Matrix3X* scratchA = nullptr;  ///< 3 x nv workspaces
  kinematics::Matrix3X* scratchB = nullptr;
  kinematics::Matrix3X* scratchC = nullptr;
};

class Task {
 public:
  virtual ~Task() = default;
  virtual std::string name() const = 0;
  virtual int equalityCount() const = 0;
  virtual int inequalityCount() const = 0;
  /// The carried object this task constrains (the viewer draws its axis), if any.
  virtual const Tool* heldTool() const { return nullptr; }
  /// After forward kinematics: values and rows d/dv (nv columns, the tangent layout
  /// of kinematics/model.hpp). Writes every entry of its rows.
  virtual void evaluate(const kinematics::Model& model, const kinematics::Data& data, const TaskContext& context,
                        Eigen::Ref<Eigen::VectorXd> equalities, Eigen::Ref<RowMatrix> equalityRows,
                        Eigen::Ref<Eigen::VectorXd> inequalities, Eigen::Ref<RowMatrix> inequalityRows) const = 0;
};

/// Keeps a tool's axis n(q) vertical, pointing up (eq. 10): n.i = 0, n.j = 0 and
/// n.k >= minimumUpComponent (the paper's -n.k < 0, with a margin).
std::shared_ptr<Task> makeKeepAxisVerticalTask(const Robot& robot, const std::string& toolName,
                                               double minimumUpComponent = 0.5);

/// Keeps a world point within `halfAngle` (rad) of the +x axis of a frame (the gaze).
std::shared_ptr<Task> makeGazeAtPointTask(const Robot& robot, const std::string& gazeFrame,
                                          const Vector3& target, double halfAngle);

/// Looks at the reference point of the contact being created (the set's last free
/// contact); inactive when the set has no free contact.
std::shared_ptr<Task> makeLookAtNewContactTask(const Robot& robot, const std::string& gazeFrame,
                                               double halfAngle);

/// Keeps every vertex of a robot surface's polygon at least `height` above the world
/// plane z = 0 (m): a swinging foot or hand kept up, and level enough, over an edge.
std::shared_ptr<Task> makeSurfaceAboveTask(const Robot& robot, int robotSurface, double height);

}  // namespace stance::planner
