// Writes a plan as JSON (schema: docs/plan-schema.md). The whole document is built
// in memory first, so a bad value (NaN, a wrong size) throws before any file is
// touched; it then goes to a temporary file in the target directory, is flushed to
// disk and renamed over the target, so readers see the old file or the new one.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "stance/kinematics/forward_kinematics.hpp"
#include "stance/planner/atomic_file.hpp"
#include "stance/planner/plan.hpp"

namespace stance::planner {

const char* toString(StopReason reason) {
  switch (reason) {
    case StopReason::NotRun: return "not run";
    case StopReason::GoalReached: return "goal reached";
    case StopReason::NodeLimit: return "node limit";
    case StopReason::TimeLimit: return "time limit";
    case StopReason::TreeExhausted: return "tree exhausted";
    case StopReason::Cancelled: return "cancelled";
  }
  return "?";
}
namespace {

// A JSON text built by appending; numbers in shortest round-trip form (%.17g).
class Json {
 public:
  explicit Json(std::string path) : path_(std::move(path)) {}

  Json& raw(const char* text) {
    out_ += text;
    return *this;
  }
  Json& key(const char* name) {
    string(name);
    out_ += ": ";
    return *this;
  }

  Json& string(const std::string& text) {
    out_ += '"';
    for (const char ch : text) {
      const auto c = static_cast<unsigned char>(ch);
      switch (c) {
        case '"': out_ += "\\\""; break;
        case '\\': out_ += "\\\\"; break;
        case '\b': out_ += "\\b"; break;
        case '\f': out_ += "\\f"; break;
        case '\n': out_ += "\\n"; break;
        case '\r': out_ += "\\r"; break;
        case '\t': out_ += "\\t"; break;
        default:
          if (c < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", c);
            out_ += escaped;
          } else {
            out_ += ch;  // UTF-8 bytes pass through unchanged
          }
      }
    }
    out_ += '"';
    return *this;
  }

  // A NaN or infinity in a plan is a bug upstream: refuse to write the plan.
  Json& number(double value, const std::string& what) {
    if (!std::isfinite(value)) {
      throw std::runtime_error(path_ + ": refusing to write the plan: " + what + " is " + std::to_string(value));
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", value);
    out_ += text;
    return *this;
  }
  Json& integer(long long value) {
    out_ += std::to_string(value);
    return *this;
  }
  Json& boolean(bool value) {
    out_ += value ? "true" : "false";
    return *this;
  }

  template <class Vector>
  Json& numbers(const Vector& v, const std::string& what) {
    out_ += '[';
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (i > 0) out_ += ", ";
      number(v[i], what + "[" + std::to_string(i) + "]");
    }
    out_ += ']';
    return *this;
  }
  Json& quaternion(const Matrix3& rotation, const std::string& what) {
    return numbers(kinematics::Quaternion(rotation).normalized().coeffs(), what);  // x, y, z, w
  }

  const std::string& text() const { return out_; }

 private:
  std::string path_;
  std::string out_;
};

std::string contactName(const std::string& node, std::size_t contact) {
  return node + ".contacts[" + std::to_string(contact) + "]";
}

void writeStatistics(Json& json, const PlanStatistics& s) {
  json.raw("{\n    ").key("success").boolean(s.success);
  json.raw(",\n    ").key("stop_reason").string(toString(s.stopReason));
  json.raw(",\n    ").key("nodes_generated").integer(s.nodesGenerated);
  json.raw(",\n    ").key("posture_generations").integer(s.postureGenerations);
  json.raw(",\n    ").key("posture_successes").integer(s.postureSuccesses);
  json.raw(",\n    ").key("transitions_refused").integer(s.transitionsRefused);
  json.raw(",\n    ").key("motion_steps").integer(s.motionSteps);
  json.raw(",\n    ").key("witnesses_repaired").integer(s.witnessesRepaired);
  json.raw(",\n    ").key("motion_refused").integer(s.motionRefused);
  json.raw(",\n    ").key("discarded_too_close").integer(s.discardedTooClose);
  json.raw(",\n    ").key("duplicates_skipped").integer(s.duplicatesSkipped);
  json.raw(",\n    ").key("speculation_hits").integer(s.speculationHits);
  json.raw(",\n    ").key("speculative_generations").integer(s.speculativeGenerations);
  json.raw(",\n    ").key("worker_seconds").number(s.workerSeconds, "statistics.worker_seconds");
  json.raw(",\n    ").key("tree_size").integer(s.treeSize);
  json.raw(",\n    ").key("best_potential").number(s.bestPotential, "statistics.best_potential");
  json.raw(",\n    ").key("seconds").number(s.seconds, "statistics.seconds");
  json.raw(",\n    ").key("threads").integer(s.threads);
  json.raw(",\n    ").key("seed").integer(s.seed);
  json.raw(",\n    ").key("body_fields").boolean(s.bodyFields);
  json.raw("\n  }");
}

// The static joint torques by joint name, as `"torques": {...}` after `separator`;
// nothing when there are none (a plan made without them).
void writeTorques(Json& json, const Eigen::VectorXd& torques, const Robot& robot, const std::string& name,
                  const std::string& path, const char* separator) {
  const kinematics::Model& model = robot.model;
  if (torques.size() == 0) return;
  if (torques.size() != model.nv) {
    throw std::runtime_error(path + ": refusing to write the plan: " + name + ".torques has " +
                             std::to_string(torques.size()) + " entries, robot '" + robot.name +
                             "' has nv = " + std::to_string(model.nv));
  }
  json.raw(separator).key("torques").raw("{");
  for (Index b = 1; b < model.bodyCount(); ++b) {
    json.raw(b == 1 ? "" : ", ").key(model.jointNames[b].c_str());
    json.number(torques[model.vIndex[b]], name + ".torques." + model.jointNames[b]);
  }
  json.raw("}");
}

void writeNode(Json& json, const PlanNode& node, std::size_t index, const Scenario& scenario, kinematics::Data& data,
               const std::string& path) {
  const Robot& robot = *scenario.robot;
  const kinematics::Model& model = robot.model;
  const Environment& environment = scenario.scene.environment;
  const std::string name = "nodes[" + std::to_string(index) + "]";
  if (node.q.size() != model.nq) {
    throw std::runtime_error(path + ": refusing to write the plan: " + name + ".q has " + std::to_string(node.q.size()) +
                             " entries, robot '" + robot.name + "' has nq = " + std::to_string(model.nq));
  }
  if (!node.vertexForces.empty() && node.vertexForces.size() != node.contacts.size()) {
    throw std::runtime_error(path + ": refusing to write the plan: " + name + " has forces for " +
                             std::to_string(node.vertexForces.size()) + " contacts but " +
                             std::to_string(node.contacts.size()) + " contacts");
  }
  json.raw("    {").key("id").integer(node.id);
  json.raw(", ").key("parent").integer(node.parent);
  json.raw(", ").key("potential").number(node.potential, name + ".potential");
  json.raw(",\n     ").key("contacts").raw("[");
  for (std::size_t c = 0; c < node.contacts.size(); ++c) {
    const Contact& contact = node.contacts[c];
    const std::string what = contactName(name, c);
    if (contact.robotSurface < 0 || contact.robotSurface >= static_cast<int>(robot.surfaces.size()) ||
        contact.environmentSurface < 0 ||
        contact.environmentSurface >= static_cast<int>(environment.surfaces().size())) {
      throw std::runtime_error(path + ": refusing to write the plan: " + what + " names no surface of the scenario");
    }
    json.raw(c == 0 ? "\n       {" : ",\n       {");
    json.key("robot_surface").string(robot.surfaces[contact.robotSurface].name);
    json.raw(", ").key("environment_surface").string(environment.surfaces()[contact.environmentSurface].name);
    json.raw(", ").key("fixed").boolean(contact.fixed);
    json.raw(", ").key("placement").raw("{");
    json.key("position").numbers(contact.worldFromRobotSurface.translation, what + ".placement.position");
    json.raw(", ").key("quaternion").quaternion(contact.worldFromRobotSurface.rotation, what + ".placement.quaternion");
    json.raw("}}");
  }
  json.raw("],\n     ").key("q").numbers(node.q, name + ".q");
  json.raw(",\n     ").key("com").numbers(node.centerOfMass, name + ".com");

  kinematics::forwardKinematics(model, data, node.q);
  json.raw(",\n     ").key("surfaces").raw("{");
  for (std::size_t s = 0; s < robot.surfaces.size(); ++s) {
    const RobotSurface& surface = robot.surfaces[s];
    const Transform world = kinematics::frameTransform(model, data, surface.frame);
    const std::string what = name + ".surfaces." + surface.name;
    json.raw(s == 0 ? "\n       " : ",\n       ").key(surface.name.c_str()).raw("{");
    json.key("position").numbers(world.act(Vector3(surface.centre.x(), surface.centre.y(), 0.0)), what + ".position");
    json.raw(", ").key("normal").numbers(world.rotation.col(2), what + ".normal");
    json.raw("}");
  }
  json.raw("},\n     ").key("forces").raw("[");
  for (std::size_t c = 0; c < node.vertexForces.size(); ++c) {
    json.raw(c == 0 ? "[" : ", [");
    for (std::size_t v = 0; v < node.vertexForces[c].size(); ++v) {
      if (v > 0) json.raw(", ");
      json.numbers(node.vertexForces[c][v], contactName(name, c) + ".forces[" + std::to_string(v) + "]");
    }
    json.raw("]");
  }
  json.raw("]");
  writeTorques(json, node.torques, robot, name, path, ",\n     ");
  json.raw("}");
}

// The motion between the nodes: per transition its samples (time, q, CoM, the contacts
// held there).
void writeMotion(Json& json, const Motion& motion, const Scenario& scenario, const std::string& path) {
  const Robot& robot = *scenario.robot;
  const Environment& environment = scenario.scene.environment;
  json.raw("{\n    ").key("complete").boolean(motion.complete);
  json.raw(", ").key("duration").number(motion.duration, "motion.duration");
  json.raw(", ").key("seconds").number(motion.seconds, "motion.seconds");
  json.raw(",\n    ").key("transitions").raw("[");
  for (std::size_t i = 0; i < motion.transitions.size(); ++i) {
    const Transition& t = motion.transitions[i];
    const std::string name = "motion.transitions[" + std::to_string(i) + "]";
    json.raw(i == 0 ? "\n     {" : ",\n     {");
    json.key("from").integer(t.fromNode);
    json.raw(", ").key("to").integer(t.toNode);
    json.raw(", ").key("ok").boolean(t.ok);
    if (!t.ok) json.raw(", ").key("failure").string(t.failure);
    if (t.ok) {
      json.raw(", ").key("proven_clearance").number(t.provenClearance, name + ".proven_clearance");
      json.raw(", ").key("contact_drift").number(t.contactDrift, name + ".contact_drift");
    }
    json.raw(",\n      ").key("samples").raw("[");
    for (std::size_t k = 0; k < t.samples.size(); ++k) {
      const MotionSample& s = t.samples[k];
      const std::string what = name + ".samples[" + std::to_string(k) + "]";
      if (s.q.size() != robot.model.nq) {
        throw std::runtime_error(path + ": refusing to write the plan: " + what + ".q has " + std::to_string(s.q.size()) +
                                 " entries, robot '" + robot.name + "' has nq = " + std::to_string(robot.model.nq));
      }
      json.raw(k == 0 ? "\n       {" : ",\n       {");
      json.key("t").number(s.time, what + ".t");
      json.raw(", ").key("q").numbers(s.q, what + ".q");
      json.raw(", ").key("com").numbers(s.centerOfMass, what + ".com");
      json.raw(", ").key("contacts").raw("[");
      for (std::size_t c = 0; c < s.contacts.size(); ++c) {
        const Contact& contact = s.contacts[c];
        if (contact.robotSurface < 0 || contact.robotSurface >= static_cast<int>(robot.surfaces.size()) ||
            contact.environmentSurface < 0 ||
            contact.environmentSurface >= static_cast<int>(environment.surfaces().size())) {
          throw std::runtime_error(path + ": refusing to write the plan: " + what + " holds a contact on no surface");
        }
        json.raw(c == 0 ? "{" : ", {");
        json.key("robot_surface").string(robot.surfaces[contact.robotSurface].name);
        json.raw(", ").key("environment_surface").string(environment.surfaces()[contact.environmentSurface].name);
        json.raw(", ").key("loaded").boolean(contact.loaded);
        json.raw(", ").key("clearance").number(contact.clearance, what + ".contacts.clearance");
        json.raw(", ").key("fixed").boolean(contact.fixed);
        json.raw("}");
      }
      json.raw("]");
      writeTorques(json, s.torques, robot, what, path, ", ");
      json.raw("}");
    }
    json.raw("]}");
  }
  json.raw("]\n  }");
}

void writeEnvironment(Json& json, const Environment& environment) {
  json.raw("{\n    ").key("objects").raw("[");
  for (std::size_t i = 0; i < environment.objects().size(); ++i) {
    const EnvironmentObject& object = environment.objects()[i];
    const std::string what = "environment.objects[" + std::to_string(i) + "]";
    json.raw(i == 0 ? "\n      {" : ",\n      {");
    json.key("name").string(object.name);
    json.raw(", ").key("kind").string(object.kind == ObjectKind::Floor ? "floor" : "box");
    json.raw(", ").key("position").numbers(object.worldFromObject.translation, what + ".position");
    json.raw(", ").key("quaternion").quaternion(object.worldFromObject.rotation, what + ".quaternion");
    json.raw(", ").key("size").numbers(object.size, what + ".size");
    json.raw("}");
  }
  json.raw("],\n    ").key("surfaces").raw("[");
  for (std::size_t i = 0; i < environment.surfaces().size(); ++i) {
    const EnvironmentSurface& surface = environment.surfaces()[i];
    const std::string what = "environment.surfaces[" + std::to_string(i) + "]";
    json.raw(i == 0 ? "\n      {" : ",\n      {");
    json.key("name").string(surface.name);
    json.raw(", ").key("object").string(surface.object >= 0 ? environment.objects()[surface.object].name : "");
    json.raw(", ").key("position").numbers(surface.worldFromSurface.translation, what + ".position");
    json.raw(", ").key("quaternion").quaternion(surface.worldFromSurface.rotation, what + ".quaternion");
    json.raw(", ").key("normal").numbers(surface.normal(), what + ".normal");
    json.raw(", ").key("friction").number(surface.friction, what + ".friction");
    json.raw(", ").key("polygon").raw("[");
    for (std::size_t v = 0; v < surface.polygon.size(); ++v) {
      if (v > 0) json.raw(", ");
      json.numbers(surface.polygon[v], what + ".polygon[" + std::to_string(v) + "]");
    }
    json.raw("]}");
  }
  json.raw("]\n  }");
}

std::string planText(const Plan& plan, const Scenario& scenario, const std::string& path) {
  if (!scenario.robot) throw std::runtime_error(path + ": refusing to write the plan: the scenario has no robot");
  const Robot& robot = *scenario.robot;
  const kinematics::Model& model = robot.model;
  Json json(path);
  json.raw("{\n  ").key("format").string("stance-plan");
  json.raw(",\n  ").key("version").integer(1);
  json.raw(",\n  ").key("scenario").string(plan.scenario);
  json.raw(",\n  ").key("robot").string(robot.name);
  json.raw(",\n  ").key("root").string(model.hasFreeFlyer() ? "free_flyer" : "fixed");
  // One name per entry of q: the free-flyer's seven, then the joints in q order.
  std::vector<std::string> qNames(model.nq);
  if (model.hasFreeFlyer()) {
    const char* root[] = {"root_x", "root_y", "root_z", "root_qx", "root_qy", "root_qz", "root_qw"};
    for (int i = 0; i < 7; ++i) qNames[i] = root[i];
  }
  for (Index body = 1; body < model.bodyCount(); ++body) qNames[model.qIndex[body]] = model.jointNames[body];
  json.raw(",\n  ").key("q_names").raw("[");
  for (std::size_t i = 0; i < qNames.size(); ++i) {
    if (i > 0) json.raw(", ");
    json.string(qNames[i]);
  }
  json.raw("],\n  ").key("held_tools").raw("[");
  bool firstTool = true;
  for (const auto& task : scenario.tasks) {
    if (const Tool* tool = task->heldTool()) {
      if (!firstTool) json.raw(", ");
      json.string(tool->name);
      firstTool = false;
    }
  }
  json.raw("],\n  ").key("statistics");
  writeStatistics(json, plan.statistics);
  json.raw(",\n  ").key("nodes").raw("[");
  kinematics::Data data(model);
  for (std::size_t i = 0; i < plan.nodes.size(); ++i) {
    json.raw(i == 0 ? "\n" : ",\n");
    writeNode(json, plan.nodes[i], i, scenario, data, path);
  }
  json.raw("]");
  if (!plan.exploration.empty()) {
    json.raw(",\n  ").key("exploration").raw("[");
    for (std::size_t i = 0; i < plan.exploration.size(); ++i) {
      json.raw(i == 0 ? "\n    {" : ",\n    {");
      json.key("waist").numbers(plan.exploration[i].waist, "exploration[" + std::to_string(i) + "].waist");
      json.raw(", ").key("kept").boolean(plan.exploration[i].kept);
      json.raw("}");
    }
    json.raw("]");
  }
  if (!plan.motion.transitions.empty()) {
    json.raw(",\n  ").key("motion");
    writeMotion(json, plan.motion, scenario, path);
  }
  json.raw(",\n  ").key("environment");
  writeEnvironment(json, scenario.scene.environment);
  json.raw("\n}\n");
  return json.text();
}

}  // namespace

void writePlanJson(const Plan& plan, const Scenario& scenario, const std::string& path) {
  writeFileAtomically(path, planText(plan, scenario, path));
}

}  // namespace stance::planner
