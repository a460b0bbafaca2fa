#include "stance/planner/task.hpp"

#include <cmath>
#include <stdexcept>

#include "stance/kinematics/forward_kinematics.hpp"
#include "stance/kinematics/jacobians.hpp"
#include "stereographic.hpp"

namespace stance::planner {
namespace {

using kinematics::Matrix3X;

class KeepAxisVertical final : public Task {
 public:
  KeepAxisVertical(Tool tool, double minimumUp) : tool_(std::move(tool)), minimumUp_(minimumUp) {}
  std::string name() const override { return "keep '" + tool_.name + "' vertical"; }
  int equalityCount() const override { return 2; }
  int inequalityCount() const override { return 1; }
  const Tool* heldTool() const override { return &tool_; }

  void evaluate(const kinematics::Model& model, const kinematics::Data& data, const TaskContext& context,
                Eigen::Ref<Eigen::VectorXd> g, Eigen::Ref<RowMatrix> gRows, Eigen::Ref<Eigen::VectorXd> h,
                Eigen::Ref<RowMatrix> hRows) const override {
    const kinematics::Frame& frame = model.frames[tool_.frame];
    const Vector3 n = data.worldFromBody[frame.body].rotation * (frame.bodyFromFrame.rotation * tool_.axis);
    Matrix3X& angular = *context.scratchA;
    kinematics::angularJacobian(model, data, frame.body, angular);
    // n.i = n.j = 0 of eq. 10 in stereographic form from the pole -k (stereographic.hpp):
    // a glass lying along i at the start still gets a gradient that raises it.
    for (int i = 0; i < 2; ++i) {
      const detail::StereographicRow row = detail::stereographicRow(n, -Vector3::UnitZ(), Vector3::Unit(i));
      g[i] = row.value;
      gRows.row(i).noalias() = row.angular.transpose() * angular;
    }
    h[0] = minimumUp_ - n.z();
    hRows.row(0).noalias() = -n.cross(Vector3::UnitZ()).transpose() * angular;
  }

 private:
  Tool tool_;
  double minimumUp_;
};

// h = cos(halfAngle) |r| - r.x <= 0 with r = target - eye, x the gaze axis.
void gazeRow(const Vector3& r, const Vector3& x, double cosHalfAngle, const Matrix3X& eyeJacobian,
             const Matrix3X& angularJacobian, const Matrix3X* targetJacobian, double& value,
             Eigen::Ref<Eigen::RowVectorXd> row) {
  const double distance = std::max(r.norm(), 1e-9);
  const Vector3 unit = r / distance;
  value = cosHalfAngle * distance - r.dot(x);
  // dr = J_target - J_eye; dx = w x x, so d(r.x) = x'dr + (x x r)'w.
  const Vector3 rowOfDr = cosHalfAngle * unit - x;
  row.noalias() = -rowOfDr.transpose() * eyeJacobian;
  row.noalias() -= x.cross(r).transpose() * angularJacobian;
  if (targetJacobian) row.noalias() += rowOfDr.transpose() * *targetJacobian;
}

class GazeAtPoint final : public Task {
 public:
  GazeAtPoint(Index frame, Vector3 target, double halfAngle, bool targetIsNewContact)
      : frame_(frame), target_(target), cos_(std::cos(halfAngle)), followContact_(targetIsNewContact) {}
  std::string name() const override { return followContact_ ? "look at the new contact" : "gaze at a point"; }
  int equalityCount() const override { return 0; }
  int inequalityCount() const override { return 1; }

  void evaluate(const kinematics::Model& model, const kinematics::Data& data, const TaskContext& context,
                Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<RowMatrix>, Eigen::Ref<Eigen::VectorXd> h,
                Eigen::Ref<RowMatrix> hRows) const override {
    const kinematics::Frame& frame = model.frames[frame_];
    const Transform eye = data.worldFromBody[frame.body] * frame.bodyFromFrame;
    Vector3 target = target_;
    const Matrix3X* targetJacobian = nullptr;
    if (followContact_) {
      int newest = -1;
      for (int i = static_cast<int>(context.contacts->size()) - 1; i >= 0; --i) {
        if (!(*context.contacts)[i].fixed && (*context.contacts)[i].loaded) {
          newest = i;
          break;
        }
      }
      if (newest < 0) {  // nothing being created: the row is inactive
        h[0] = -1.0;
        hRows.row(0).setZero();
        return;
      }
      const RobotSurface& surface = context.robot->surfaces[(*context.contacts)[newest].robotSurface];
      target = (*context.contactPoints)[newest];
      kinematics::pointJacobian(model, data, model.frames[surface.frame].body, target, *context.scratchC);
      targetJacobian = context.scratchC;
    }
    kinematics::pointJacobian(model, data, frame.body, eye.translation, *context.scratchA);
    kinematics::angularJacobian(model, data, frame.body, *context.scratchB);
    double value = 0.0;
    gazeRow(target - eye.translation, eye.rotation.col(0), cos_, *context.scratchA, *context.scratchB,
            targetJacobian, value, hRows.row(0));
    h[0] = value;
  }

 private:
  Index frame_;
  Vector3 target_;
  double cos_;
  bool followContact_;
};

Index frameOrThrow(const Robot& robot, const std::string& name) {
  const Index frame = robot.model.frameIndex(name);
  if (frame == kinematics::kNoIndex) {
    throw std::invalid_argument("robot '" + robot.name + "' has no frame named '" + name + "'");
  }
  return frame;
}

}  // namespace

// h_k = height - z(p_k) <= 0 for each vertex p_k of the surface's polygon.
class SurfaceAbove final : public Task {
 public:
  SurfaceAbove(const RobotSurface& surface, Index body, double height)
      : surface_(surface), body_(body), height_(height) {}
  std::string name() const override { return "keep '" + surface_.name + "' above " + std::to_string(height_) + " m"; }
  int equalityCount() const override { return 0; }
  int inequalityCount() const override { return static_cast<int>(surface_.polygon.size()); }

  void evaluate(const kinematics::Model& model, const kinematics::Data& data, const TaskContext&,
                Eigen::Ref<Eigen::VectorXd>, Eigen::Ref<RowMatrix>, Eigen::Ref<Eigen::VectorXd> h,
                Eigen::Ref<RowMatrix> hRows) const override {
    const Transform surface = kinematics::frameTransform(model, data, surface_.frame);
    for (std::size_t k = 0; k < surface_.polygon.size(); ++k) {
      const Vector3 p = surface.act(Vector3(surface_.polygon[k].x(), surface_.polygon[k].y(), 0.0));
      const auto row = static_cast<Eigen::Index>(k);
      h[row] = height_ - p.z();
      hRows.row(row).setZero();
      kinematics::addPointJacobianProjection(model, data, body_, p, Vector3::UnitZ(), -1.0, hRows.row(row));
    }
  }

 private:
  RobotSurface surface_;
  Index body_;
  double height_;
};

std::shared_ptr<Task> makeSurfaceAboveTask(const Robot& robot, int robotSurface, double height) {
  if (robotSurface < 0 || robotSurface >= static_cast<int>(robot.surfaces.size())) {
    throw std::invalid_argument("robot '" + robot.name + "' has no contact surface " + std::to_string(robotSurface));
  }
  const RobotSurface& surface = robot.surfaces[static_cast<std::size_t>(robotSurface)];
  return std::make_shared<SurfaceAbove>(surface, robot.model.frames[surface.frame].body, height);
}

std::shared_ptr<Task> makeKeepAxisVerticalTask(const Robot& robot, const std::string& toolName,
                                               double minimumUpComponent) {
  const int tool = robot.toolIndex(toolName);
  if (tool < 0) throw std::invalid_argument("robot '" + robot.name + "' has no tool named '" + toolName + "'");
  return std::make_shared<KeepAxisVertical>(robot.tools[tool], minimumUpComponent);
}

std::shared_ptr<Task> makeGazeAtPointTask(const Robot& robot, const std::string& gazeFrame, const Vector3& target,
                                          double halfAngle) {
  return std::make_shared<GazeAtPoint>(frameOrThrow(robot, gazeFrame), target, halfAngle, false);
}

std::shared_ptr<Task> makeLookAtNewContactTask(const Robot& robot, const std::string& gazeFrame, double halfAngle) {
  return std::make_shared<GazeAtPoint>(frameOrThrow(robot, gazeFrame), Vector3::Zero(), halfAngle, true);
}

}  // namespace stance::planner
