#include "stance/formats/plan_file.hpp"
#include "stance/physics/plan_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

namespace stance::physics {
namespace {

class Resolver {
 public:
  Resolver(const formats::PlanFile& plan, const planner::Robot& robot, PlanReference& out)
      : plan_(plan), robot_(robot), out_(out) {
    for (std::size_t o = 0; o < plan.objects.size(); ++o) objectIndex_[plan.objects[o].name] = static_cast<int>(o);
    for (std::size_t s = 0; s < plan.surfaces.size(); ++s) surfaceIndex_[plan.surfaces[s].name] = static_cast<int>(s);
  }

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(plan_.path + ": " + field + ": " + what);
  }

  // Obstacles from the plan's objects; a box's friction is the least of its surfaces'
  // (MuJoCo gives a geom one coefficient); an object without surfaces gets the least
  // of the scene's.
  void obstacles() {
    double least = std::numeric_limits<double>::infinity();
    for (const formats::PlanFileSurface& s : plan_.surfaces) least = std::min(least, s.friction);
    if (!std::isfinite(least)) least = 0.7;
    for (const formats::PlanFileObject& object : plan_.objects) {
      Obstacle o;
      o.name = object.name;
      o.floor = object.floor;
      o.worldFromObject = object.worldFromObject;
      o.size = object.size;
      o.friction = std::numeric_limits<double>::infinity();
      out_.obstacles.push_back(o);
    }
    for (std::size_t s = 0; s < plan_.surfaces.size(); ++s) {
      const auto it = objectIndex_.find(plan_.surfaces[s].object);
      if (it == objectIndex_.end())
        fail("environment.surfaces[" + std::to_string(s) + "].object", "no object named \"" + plan_.surfaces[s].object + "\"");
      double& friction = out_.obstacles[it->second].friction;
      friction = std::min(friction, plan_.surfaces[s].friction);
    }
    for (Obstacle& o : out_.obstacles)
      if (!std::isfinite(o.friction)) o.friction = least;
  }

  HeldContact contact(const std::string& robotSurface, const std::string& sceneSurface, bool loaded,
                      const std::string& field) {
    const int r = robot_.surfaceIndex(robotSurface);
    if (r < 0) fail(field + ".robot_surface", "robot " + robot_.name + " has no surface \"" + robotSurface + "\"");
    const auto s = surfaceIndex_.find(sceneSurface);
    if (s == surfaceIndex_.end())
      fail(field + ".environment_surface", "the plan's environment has no surface \"" + sceneSurface + "\"");
    const std::string name = robotSurface + " on " + sceneSurface;
    auto id = contactId_.find(name);
    if (id == contactId_.end()) {
      id = contactId_.emplace(name, static_cast<int>(out_.contactNames.size())).first;
      out_.contactNames.push_back(name);
    }
    const planner::RobotSurface& surface = robot_.surfaces[r];
    HeldContact c;
    c.id = id->second;
    c.frame = surface.frame;
    c.pointInFrame = Vector3(surface.centre.x(), surface.centre.y(), 0.0);
    c.obstacle = objectIndex_.at(plan_.surfaces[s->second].object);
    c.loaded = loaded;
    return c;
  }

  Eigen::VectorXd configuration(const Eigen::VectorXd& q, const std::string& field) const {
    const kinematics::Model& model = robot_.model;
    if (q.size() != model.nq)
      fail(field, "expected " + std::to_string(model.nq) + " numbers for robot " + robot_.name + ", got " +
                      std::to_string(q.size()));
    if (!q.allFinite()) fail(field, "expected finite numbers");
    Eigen::VectorXd out = q;
    if (model.hasFreeFlyer()) {
      const double norm = q.segment<4>(3).norm();
      if (!(norm > 0.5)) fail(field, "expected a unit quaternion at q[3..6]");
      out.segment<4>(3) /= norm;
    }
    return out;
  }

  Eigen::VectorXd torques(const formats::JointTorques& named, const std::string& field) const {
    const kinematics::Model& model = robot_.model;
    Eigen::VectorXd tau = Eigen::VectorXd::Zero(model.nv);
    for (const auto& [joint, value] : named) {
      const Index body = model.jointIndex(joint);
      if (body == kinematics::kNoIndex) fail(field + ".torques." + joint, "robot " + robot_.name + " has no such joint");
      tau[model.vIndex[body]] = value;
    }
    return tau;
  }

 private:
  const formats::PlanFile& plan_;
  const planner::Robot& robot_;
  PlanReference& out_;
  std::map<std::string, int> objectIndex_, surfaceIndex_, contactId_;
};

}  // namespace

PlanReference planReference(const formats::PlanFile& plan, const planner::Robot& robot) {
  PlanReference out;
  Resolver r(plan, robot, out);
  if (!plan.hasMotion || plan.motion.empty())
    r.fail("motion", "missing: the plan has no motion to simulate (plan it again without --no-motion)");
  r.obstacles();

  for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
    const std::string field = "nodes[" + std::to_string(i) + "]";
    const formats::PlanFileNode& node = plan.nodes[i];
    ReferenceSample sample;
    sample.q = r.configuration(node.q, field + ".q");
    sample.torques = r.torques(node.torques, field);
    for (std::size_t c = 0; c < node.contacts.size(); ++c)
      sample.contacts.push_back(r.contact(node.contacts[c].robotSurface, node.contacts[c].environmentSurface, true,
                                          field + ".contacts[" + std::to_string(c) + "]"));
    out.nodes.push_back(std::move(sample));
  }

  // The motion's samples up to the first transition not made.
  int firstFailed = static_cast<int>(plan.transitionOk.size());
  for (std::size_t t = 0; t < plan.transitionOk.size(); ++t)
    if (!plan.transitionOk[t]) {
      firstFailed = static_cast<int>(t);
      break;
    }
  out.motionComplete = firstFailed == static_cast<int>(plan.transitionOk.size()) && plan.motionComplete;
  out.nodesReached = firstFailed + 1;
  for (std::size_t k = 0; k < plan.motion.size(); ++k) {
    const formats::PlanMotionSample& m = plan.motion[k];
    if (m.transition >= firstFailed) break;
    const std::string field = "motion sample " + std::to_string(k) + " (transition " + std::to_string(m.transition) + ")";
    ReferenceSample sample;
    sample.time = m.time;
    sample.q = r.configuration(m.q, field + ".q");
    sample.torques = r.torques(m.torques, field);
    for (std::size_t c = 0; c < m.contacts.size(); ++c)
      sample.contacts.push_back(r.contact(m.contacts[c].robotSurface, m.contacts[c].environmentSurface, m.contacts[c].loaded,
                                          field + ".contacts[" + std::to_string(c) + "]"));
    out.motion.push_back(std::move(sample));
  }
  if (out.motion.empty()) out.motion.push_back(out.nodes.front());  // the first transition failed: hold the start
  return out;
}

std::vector<ContactPad> contactPads(const planner::Robot& robot) {
  constexpr double kThickness = 0.004;  // m
  std::vector<ContactPad> pads;
  for (const planner::RobotSurface& surface : robot.surfaces) {
    if (surface.polygon.empty()) continue;
    planner::Vector2 lower = surface.polygon.front(), upper = lower;
    for (const planner::Vector2& v : surface.polygon) {
      lower = lower.cwiseMin(v);
      upper = upper.cwiseMax(v);
    }
    const kinematics::Frame& frame = robot.model.frames[surface.frame];
    ContactPad pad;
    pad.name = surface.name;
    pad.body = frame.body;
    Transform frameFromPad;
    frameFromPad.translation = Vector3(0.5 * (lower.x() + upper.x()), 0.5 * (lower.y() + upper.y()), -0.5 * kThickness);
    pad.bodyFromPad = frame.bodyFromFrame * frameFromPad;
    pad.halfExtents = Vector3(0.5 * (upper.x() - lower.x()), 0.5 * (upper.y() - lower.y()), 0.5 * kThickness);
    pads.push_back(pad);
  }
  return pads;
}

}  // namespace stance::physics
