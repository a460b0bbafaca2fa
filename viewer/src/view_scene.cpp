// Forward kinematics of every plan node into world poses of the collision shapes,
// contacts, support polygon and tool axes (the page only draws them).
#include "stance/formats/plan_file.hpp"
#include "stance/viewer/view_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stance/kinematics/center_of_mass.hpp"
#include "stance/kinematics/forward_kinematics.hpp"
#include "support_polygon.hpp"

namespace stance::viewer {
namespace {

using kinematics::Model;

[[noreturn]] void fail(const formats::PlanFile& plan, const std::string& field, const std::string& what) {
  throw std::runtime_error(plan.path + ": " + field + ": " + what);
}

// A configuration of the robot: its size, a unit root quaternion, every joint within
// its limits (to the planner's re-check tolerance, with room for rounding).
void checkConfiguration(const formats::PlanFile& plan, const Model& model, const std::string& robotName,
                        const Eigen::VectorXd& q, const std::string& field) {
  if (q.size() != model.nq) {
    fail(plan, field, "expected " + std::to_string(model.nq) + " numbers (robot '" + robotName + "'), got " +
                          std::to_string(q.size()));
  }
  if (model.hasFreeFlyer() && std::abs(q.segment<4>(3).norm() - 1.0) > 1e-6) {
    fail(plan, field, "the root quaternion q[3..6] is not unit");
  }
  constexpr double kSlack = 1e-5;
  for (kinematics::Index i = model.hasFreeFlyer() ? 7 : 0; i < model.nq; ++i) {
    if (q[i] < model.lowerLimit[i] - kSlack || q[i] > model.upperLimit[i] + kSlack) {
      fail(plan, field + "[" + std::to_string(i) + "]",
           "expected " + plan.qNames[static_cast<std::size_t>(i)] + " within its limits [" +
               std::to_string(model.lowerLimit[i]) + ", " + std::to_string(model.upperLimit[i]) + "], got " +
               std::to_string(q[i]));
    }
  }
}

// The plan's q must be laid out as the robot's (a plan of another robot version
// would otherwise play garbage).
void checkConfigurationNames(const formats::PlanFile& plan, const Model& model) {
  if (static_cast<int>(plan.qNames.size()) != model.nq) {
    fail(plan, "q_names", "robot '" + plan.robot + "' has nq = " + std::to_string(model.nq) + ", the plan has " +
                              std::to_string(plan.qNames.size()) + " names");
  }
  for (kinematics::Index body = 1; body < model.bodyCount(); ++body) {
    const int i = model.qIndex[body];
    if (plan.qNames[i] != model.jointNames[body]) {
      fail(plan, "q_names[" + std::to_string(i) + "]",
           "expected '" + model.jointNames[body] + "' (robot '" + plan.robot + "'), got '" + plan.qNames[i] + "'");
    }
  }
}

const planner::RobotSurface& robotSurface(const formats::PlanFile& plan, const planner::Robot& robot, const std::string& name,
                                          const std::string& field) {
  const int index = robot.surfaceIndex(name);
  if (index < 0) fail(plan, field, "robot '" + robot.name + "' has no contact surface '" + name + "'");
  return robot.surfaces[index];
}

ViewContact viewContact(const formats::PlanFile& plan, const planner::Robot& robot, const collision::CollisionModel& collision,
                        const kinematics::Data& data, const formats::PlanContact& contact, const std::string& field) {
  const planner::RobotSurface& surface = robotSurface(plan, robot, contact.robotSurface, field + ".robot_surface");
  const Transform world = kinematics::frameTransform(robot.model, data, surface.frame);
  ViewContact out{contact.robotSurface, contact.environmentSurface, !contact.fixed, {}, {}};
  for (const Eigen::Vector2d& v : surface.polygon) out.polygon.push_back(world.act(Vector3(v.x(), v.y(), 0.0)));
  const kinematics::Index body = robot.model.frames[surface.frame].body;
  for (std::size_t s = 0; s < collision.robotShapes().size(); ++s) {
    if (collision.robotShapes()[s].body == body) out.shapes.push_back(static_cast<int>(s));
  }
  return out;
}

// Forward kinematics of q: every collision shape's world pose, and the CoM.
void placeShapes(const kinematics::Model& model, const collision::CollisionModel& collision, kinematics::Data& data,
                 const Eigen::VectorXd& q, std::vector<Transform>& worldFromShape, Vector3& centerOfMass) {
  kinematics::forwardKinematics(model, data, q);
  worldFromShape.clear();
  for (const collision::RobotShape& shape : collision.robotShapes()) {
    worldFromShape.push_back(data.worldFromBody[shape.body] * shape.bodyFromShape);
  }
  centerOfMass = kinematics::centerOfMass(model, data);
}

void addSupportPolygon(ViewNode& node) {
  std::vector<Eigen::Vector2d> shadow;
  node.supportHeight = kinematics::kInfinity;
  for (const ViewContact& contact : node.contacts) {
    for (const Vector3& v : contact.polygon) {
      shadow.emplace_back(v.x(), v.y());
      node.supportHeight = std::min(node.supportHeight, v.z());
    }
  }
  if (shadow.empty()) node.supportHeight = 0.0;
  node.supportPolygon = convexHull2d(std::move(shadow));
}

}  // namespace

ViewScene buildViewScene(const formats::PlanFile& plan, const planner::Robot& robot, const collision::CollisionModel& collision) {
  const Model& model = robot.model;
  checkConfigurationNames(plan, model);
  std::vector<const planner::Tool*> tools;
  for (std::size_t i = 0; i < plan.heldTools.size(); ++i) {
    const int index = robot.toolIndex(plan.heldTools[i]);
    if (index < 0) {
      fail(plan, "held_tools[" + std::to_string(i) + "]", "robot '" + robot.name + "' has no tool '" + plan.heldTools[i] + "'");
    }
    tools.push_back(&robot.tools[index]);
  }

  ViewScene scene{&plan, &collision, {}, {}};
  kinematics::Data data(model);
  for (std::size_t n = 0; n < plan.nodes.size(); ++n) {
    const formats::PlanFileNode& source = plan.nodes[n];
    const std::string field = "nodes[" + std::to_string(n) + "]";
    checkConfiguration(plan, model, robot.name, source.q, field + ".q");
    ViewNode node;
    node.id = source.id;
    node.potential = source.potential;
    placeShapes(model, collision, data, source.q, node.worldFromShape, node.centerOfMass);
    for (std::size_t c = 0; c < source.contacts.size(); ++c) {
      node.contacts.push_back(viewContact(plan, robot, collision, data, source.contacts[c], field + ".contacts[" + std::to_string(c) + "]"));
    }
    addSupportPolygon(node);
    for (const planner::Tool* tool : tools) {
      const Transform world = kinematics::frameTransform(model, data, tool->frame);
      node.tools.push_back({tool->name, world.translation, (world.rotation * tool->axis).normalized()});
    }
    scene.nodes.push_back(std::move(node));
  }
  const int samples = static_cast<int>(plan.motion.size());
  const int stride = std::max(1, (samples + ViewScene::kMaxFrames - 1) / ViewScene::kMaxFrames);
  std::vector<int> kept;
  for (int k = 0; k < samples; k += stride) kept.push_back(k);
  if (samples > 0 && kept.back() != samples - 1) kept.push_back(samples - 1);
  for (const int i : kept) {
    const formats::PlanMotionSample& sample = plan.motion[static_cast<std::size_t>(i)];
    if (sample.q.size() != model.nq) {
      fail(plan, "motion", "samples of " + std::to_string(sample.q.size()) + " numbers, robot '" + robot.name +
                               "' has nq = " + std::to_string(model.nq));
    }
    checkConfiguration(plan, model, robot.name, sample.q,
                       "motion (transition " + std::to_string(sample.transition) + ", t = " +
                           std::to_string(sample.time) + " s).q");
    if (sample.transition < 0 || sample.transition + 1 >= static_cast<int>(plan.nodes.size())) {
      fail(plan, "motion", "a transition beyond the plan's nodes");
    }
    ViewFrame frame;
    frame.time = sample.time;
    frame.transition = sample.transition;
    placeShapes(model, collision, data, sample.q, frame.worldFromShape, frame.centerOfMass);
    scene.motion.push_back(std::move(frame));
  }
  return scene;
}

}  // namespace stance::viewer
