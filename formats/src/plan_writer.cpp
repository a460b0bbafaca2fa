// Writes a plan as JSON (schema: docs/plan-schema.md) with nlohmann::json, the
// library that reads it back (plan_reader.cpp). The whole document is built
// in memory first, so a bad value (NaN, a wrong size) throws before any file is
// touched; it then goes to a temporary file in the target directory, is flushed to
// disk and renamed over the target, so readers see the old file or the new one.
#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stance/formats/atomic_file.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/kinematics/forward_kinematics.hpp"

namespace stance::formats {

namespace {

using namespace stance::planner;  // the plan's and the scenario's types, written here
using Json = nlohmann::ordered_json;  // keys in the order written

// The plan's values, checked on the way into the JSON document: a NaN or infinity in
// a plan is a bug upstream, and the plan is refused naming the entry.
class Checked {
 public:
  explicit Checked(std::string path) : path_(std::move(path)) {}

  double number(double value, const std::string& what) const {
    if (!std::isfinite(value)) refuse(what + " is " + std::to_string(value));
    return value;
  }
  template <class Vector>
  Json numbers(const Vector& v, const std::string& what) const {
    Json out = Json::array();
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      if (!std::isfinite(v[i])) refuse(what + "[" + std::to_string(i) + "] is " + std::to_string(v[i]));
      out.push_back(v[i]);
    }
    return out;
  }
  Json quaternion(const Matrix3& rotation, const std::string& what) const {
    return numbers(kinematics::Quaternion(rotation).normalized().coeffs(), what);  // x, y, z, w
  }
  [[noreturn]] void refuse(const std::string& why) const {
    throw std::runtime_error(path_ + ": refusing to write the plan: " + why);
  }

 private:
  std::string path_;
};

// The document's text: nlohmann's encoding (escapes, shortest round-trip numbers)
// laid out for people and diffs as one entry per line down to `depth` levels below
// the value given (a node, its contacts, then each contact on a line of its own; a
// transition, its samples, then each sample on one line), except for values that hold
// no list or object (a posture, a position, the torques by joint), always on one line
// unless they are a record of many fields at the top (the statistics).
void layOut(const Json& j, int indent, std::string& out, int depth = 2) {
  const bool flat =
      !j.is_structured() || std::none_of(j.begin(), j.end(), [](const Json& e) { return e.is_structured(); });
  const bool record = j.is_object() && j.size() > 4 && depth == 2;
  if ((flat && !record) || depth <= 0) {
    out += j.dump();
    return;
  }
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  out += j.is_object() ? '{' : '[';
  bool first = true;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out += first ? "\n" : ",\n";
    first = false;
    out += inner;
    if (j.is_object()) {
      out += Json(it.key()).dump();
      out += ": ";
    }
    layOut(*it, indent + 2, out, depth - 1);
  }
  out += '\n';
  out.append(static_cast<std::size_t>(indent), ' ');
  out += j.is_object() ? '}' : ']';
}

// A list laid out as layOut would, its entries made one at a time (a plan's motion
// as one document would hold every sample at once).
void layOutList(std::size_t count, const std::function<Json(std::size_t)>& entry, int indent, std::string& out) {
  if (count == 0) {
    out += "[]";
    return;
  }
  const std::string inner(static_cast<std::size_t>(indent + 2), ' ');
  out += '[';
  for (std::size_t i = 0; i < count; ++i) {
    out += i == 0 ? "\n" : ",\n";
    out += inner;
    layOut(entry(i), indent + 2, out);
  }
  out += '\n';
  out.append(static_cast<std::size_t>(indent), ' ');
  out += ']';
}

// `"key": ` on a line of its own within an object at `indent`.
void key(const char* name, bool first, int indent, std::string& out) {
  out += first ? "\n" : ",\n";
  out.append(static_cast<std::size_t>(indent + 2), ' ');
  out += Json(name).dump();
  out += ": ";
}

std::string contactName(const std::string& node, std::size_t contact) {
  return node + ".contacts[" + std::to_string(contact) + "]";
}

Json statistics(const PlanStatistics& s, const Checked& check) {
  Json out;
  out["success"] = s.success;
  out["partial"] = s.partial;
  out["stop_reason"] = toString(s.stopReason);
  out["nodes_generated"] = s.nodesGenerated;
  out["posture_generations"] = s.postureGenerations;
  out["posture_successes"] = s.postureSuccesses;
  out["transitions_refused"] = s.transitionsRefused;
  out["motion_steps"] = s.motionSteps;
  out["witnesses_repaired"] = s.witnessesRepaired;
  out["motion_refused"] = s.motionRefused;
  out["discarded_too_close"] = s.discardedTooClose;
  out["duplicates_skipped"] = s.duplicatesSkipped;
  out["speculation_hits"] = s.speculationHits;
  out["speculative_generations"] = s.speculativeGenerations;
  out["worker_seconds"] = check.number(s.workerSeconds, "statistics.worker_seconds");
  out["tree_size"] = s.treeSize;
  out["best_potential"] = check.number(s.bestPotential, "statistics.best_potential");
  out["seconds"] = check.number(s.seconds, "statistics.seconds");
  out["threads"] = s.threads;
  out["seed"] = s.seed;
  out["body_fields"] = s.bodyFields;
  return out;
}

// The static joint torques by joint name into `out["torques"]`; nothing when there
// are none (a plan made without them).
void addTorques(Json& out, const Eigen::VectorXd& torques, const Robot& robot, const std::string& name,
                const Checked& check) {
  const kinematics::Model& model = robot.model;
  if (torques.size() == 0) return;
  if (torques.size() != model.nv) {
    check.refuse(name + ".torques has " + std::to_string(torques.size()) + " entries, robot '" + robot.name +
                 "' has nv = " + std::to_string(model.nv));
  }
  Json named = Json::object();
  for (Index b = 1; b < model.bodyCount(); ++b) {
    named[model.jointNames[b]] = check.number(torques[model.vIndex[b]], name + ".torques." + model.jointNames[b]);
  }
  out["torques"] = std::move(named);
}

// The names of a contact's two surfaces; refused when it names none of the scenario's.
void addSurfaceNames(Json& out, const Contact& contact, const Scenario& scenario, const std::string& what,
                     const Checked& check) {
  const Robot& robot = *scenario.robot;
  const Environment& environment = scenario.scene.environment;
  if (contact.robotSurface < 0 || contact.robotSurface >= static_cast<int>(robot.surfaces.size()) ||
      contact.environmentSurface < 0 || contact.environmentSurface >= static_cast<int>(environment.surfaces().size())) {
    check.refuse(what + " names no surface of the scenario");
  }
  out["robot_surface"] = robot.surfaces[static_cast<std::size_t>(contact.robotSurface)].name;
  out["environment_surface"] = environment.surfaces()[static_cast<std::size_t>(contact.environmentSurface)].name;
}

void checkConfiguration(const Eigen::VectorXd& q, const Robot& robot, const std::string& what, const Checked& check) {
  if (q.size() != robot.model.nq) {
    check.refuse(what + ".q has " + std::to_string(q.size()) + " entries, robot '" + robot.name +
                 "' has nq = " + std::to_string(robot.model.nq));
  }
}

Json node(const PlanNode& node, std::size_t index, const Scenario& scenario, kinematics::Data& data,
          const Checked& check) {
  const Robot& robot = *scenario.robot;
  const kinematics::Model& model = robot.model;
  const std::string name = "nodes[" + std::to_string(index) + "]";
  checkConfiguration(node.q, robot, name, check);
  if (!node.vertexForces.empty() && node.vertexForces.size() != node.contacts.size()) {
    check.refuse(name + " has forces for " + std::to_string(node.vertexForces.size()) + " contacts but " +
                 std::to_string(node.contacts.size()) + " contacts");
  }
  Json out;
  out["id"] = node.id;
  out["parent"] = node.parent;
  out["potential"] = check.number(node.potential, name + ".potential");
  Json contacts = Json::array();
  for (std::size_t c = 0; c < node.contacts.size(); ++c) {
    const Contact& contact = node.contacts[c];
    const std::string what = contactName(name, c);
    Json entry;
    addSurfaceNames(entry, contact, scenario, what, check);
    entry["fixed"] = contact.fixed;
    entry["placement"] = {
        {"position", check.numbers(contact.worldFromRobotSurface.translation, what + ".placement.position")},
        {"quaternion", check.quaternion(contact.worldFromRobotSurface.rotation, what + ".placement.quaternion")}};
    contacts.push_back(std::move(entry));
  }
  out["contacts"] = std::move(contacts);
  out["q"] = check.numbers(node.q, name + ".q");
  out["com"] = check.numbers(node.centerOfMass, name + ".com");
  kinematics::forwardKinematics(model, data, node.q);
  Json surfaces = Json::object();
  for (const RobotSurface& surface : robot.surfaces) {
    const Transform world = kinematics::frameTransform(model, data, surface.frame);
    const std::string what = name + ".surfaces." + surface.name;
    surfaces[surface.name] = {
        {"position", check.numbers(world.act(Vector3(surface.centre.x(), surface.centre.y(), 0.0)), what + ".position")},
        {"normal", check.numbers(world.rotation.col(2), what + ".normal")}};
  }
  out["surfaces"] = std::move(surfaces);
  Json forces = Json::array();
  for (std::size_t c = 0; c < node.vertexForces.size(); ++c) {
    Json perVertex = Json::array();
    for (std::size_t v = 0; v < node.vertexForces[c].size(); ++v) {
      perVertex.push_back(
          check.numbers(node.vertexForces[c][v], contactName(name, c) + ".forces[" + std::to_string(v) + "]"));
    }
    forces.push_back(std::move(perVertex));
  }
  out["forces"] = std::move(forces);
  addTorques(out, node.torques, robot, name, check);
  return out;
}

// One transition of the motion between the nodes: its samples (time, q, CoM, the
// contacts held there).
Json transition(const Transition& t, std::size_t i, const Scenario& scenario, const Checked& check) {
  const Robot& robot = *scenario.robot;
  const std::string name = "motion.transitions[" + std::to_string(i) + "]";
  Json out;
  out["from"] = t.fromNode;
  out["to"] = t.toNode;
  out["ok"] = t.ok;
  if (!t.ok) out["failure"] = t.failure;
  if (t.ok) {
    out["proven_clearance"] = check.number(t.provenClearance, name + ".proven_clearance");
    out["contact_drift"] = check.number(t.contactDrift, name + ".contact_drift");
  }
  Json samples = Json::array();
  for (std::size_t k = 0; k < t.samples.size(); ++k) {
    const MotionSample& s = t.samples[k];
    const std::string what = name + ".samples[" + std::to_string(k) + "]";
    checkConfiguration(s.q, robot, what, check);
    Json sample;
    sample["t"] = check.number(s.time, what + ".t");
    sample["q"] = check.numbers(s.q, what + ".q");
    sample["com"] = check.numbers(s.centerOfMass, what + ".com");
    Json held = Json::array();
    for (const Contact& contact : s.contacts) {
      Json entry;
      addSurfaceNames(entry, contact, scenario, what + " holds a contact that", check);
      entry["loaded"] = contact.loaded;
      entry["clearance"] = check.number(contact.clearance, what + ".contacts.clearance");
      entry["fixed"] = contact.fixed;
      held.push_back(std::move(entry));
    }
    sample["contacts"] = std::move(held);
    addTorques(sample, s.torques, robot, what, check);
    samples.push_back(std::move(sample));
  }
  out["samples"] = std::move(samples);
  return out;
}

Json environment(const Environment& environment, const Checked& check) {
  Json objects = Json::array();
  for (std::size_t i = 0; i < environment.objects().size(); ++i) {
    const EnvironmentObject& object = environment.objects()[i];
    const std::string what = "environment.objects[" + std::to_string(i) + "]";
    objects.push_back({{"name", object.name},
                       {"kind", object.kind == ObjectKind::Floor ? "floor" : "box"},
                       {"position", check.numbers(object.worldFromObject.translation, what + ".position")},
                       {"quaternion", check.quaternion(object.worldFromObject.rotation, what + ".quaternion")},
                       {"size", check.numbers(object.size, what + ".size")}});
  }
  Json surfaces = Json::array();
  for (std::size_t i = 0; i < environment.surfaces().size(); ++i) {
    const EnvironmentSurface& surface = environment.surfaces()[i];
    const std::string what = "environment.surfaces[" + std::to_string(i) + "]";
    Json polygon = Json::array();
    for (std::size_t v = 0; v < surface.polygon.size(); ++v) {
      polygon.push_back(check.numbers(surface.polygon[v], what + ".polygon[" + std::to_string(v) + "]"));
    }
    surfaces.push_back(
        {{"name", surface.name},
         {"object", surface.object >= 0 ? environment.objects()[static_cast<std::size_t>(surface.object)].name : ""},
         {"position", check.numbers(surface.worldFromSurface.translation, what + ".position")},
         {"quaternion", check.quaternion(surface.worldFromSurface.rotation, what + ".quaternion")},
         {"normal", check.numbers(surface.normal(), what + ".normal")},
         {"friction", check.number(surface.friction, what + ".friction")},
         {"polygon", std::move(polygon)}});
  }
  return {{"objects", std::move(objects)}, {"surfaces", std::move(surfaces)}};
}

std::string planText(const Plan& plan, const Scenario& scenario, const std::string& path) {
  const Checked check(path);
  if (!scenario.robot) check.refuse("the scenario has no robot");
  const Robot& robot = *scenario.robot;
  const kinematics::Model& model = robot.model;
  Json header;  // the short members, in order
  header["format"] = "stance-plan";
  header["version"] = 1;
  header["scenario"] = plan.scenario;
  header["robot"] = robot.name;
  header["root"] = model.hasFreeFlyer() ? "free_flyer" : "fixed";
  // One name per entry of q: the free-flyer's seven, then the joints in q order.
  std::vector<std::string> qNames(static_cast<std::size_t>(model.nq));
  if (model.hasFreeFlyer()) {
    const char* names[] = {"root_x", "root_y", "root_z", "root_qx", "root_qy", "root_qz", "root_qw"};
    for (std::size_t i = 0; i < 7; ++i) qNames[i] = names[i];
  }
  for (Index body = 1; body < model.bodyCount(); ++body) {
    qNames[static_cast<std::size_t>(model.qIndex[body])] = model.jointNames[body];
  }
  header["q_names"] = qNames;
  Json tools = Json::array();
  for (const auto& task : scenario.tasks) {
    if (const Tool* tool = task->heldTool()) tools.push_back(tool->name);
  }
  header["held_tools"] = std::move(tools);
  header["statistics"] = statistics(plan.statistics, check);
  std::string text = "{";
  bool first = true;
  for (auto it = header.begin(); it != header.end(); ++it, first = false) {
    key(it.key().c_str(), first, 0, text);
    layOut(*it, 2, text);
  }
  kinematics::Data data(model);
  key("nodes", false, 0, text);
  layOutList(plan.nodes.size(), [&](std::size_t i) { return node(plan.nodes[i], i, scenario, data, check); }, 2, text);
  if (!plan.exploration.empty()) {
    key("exploration", false, 0, text);
    layOutList(
        plan.exploration.size(),
        [&](std::size_t i) -> Json {
          return {{"waist", check.numbers(plan.exploration[i].waist, "exploration[" + std::to_string(i) + "].waist")},
                  {"kept", plan.exploration[i].kept}};
        },
        2, text);
  }
  if (!plan.motion.transitions.empty()) {
    const Motion& m = plan.motion;
    key("motion", false, 0, text);
    text += '{';
    key("complete", true, 2, text);
    text += Json(m.complete).dump();
    key("duration", false, 2, text);
    text += Json(check.number(m.duration, "motion.duration")).dump();
    key("seconds", false, 2, text);
    text += Json(check.number(m.seconds, "motion.seconds")).dump();
    key("transitions", false, 2, text);
    layOutList(m.transitions.size(), [&](std::size_t i) { return transition(m.transitions[i], i, scenario, check); },
               4, text);
    text += "\n  }";
  }
  key("environment", false, 0, text);
  layOut(environment(scenario.scene.environment, check), 2, text);
  text += "\n}\n";
  return text;
}

}  // namespace

void writePlanJson(const planner::Plan& plan, const planner::Scenario& scenario, const std::string& path) {
  writeFileAtomically(path, planText(plan, scenario, path));
}

}  // namespace stance::formats
