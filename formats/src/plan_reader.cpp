// Reads PLAN.json with nlohmann::json, as plan_writer.cpp writes it. Every access goes through Reader, so an
// error always names the file and the field's path (nodes[3].q[7]).
#include "stance/formats/plan_file.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace stance::formats {
namespace {

using Json = nlohmann::json;

constexpr double kLargestMagnitude = 1e9;

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& what) const {
    throw std::runtime_error(path_ + ": " + field + ": " + what);
  }

  const Json& member(const Json& object, const std::string& field, const char* key) const {
    if (!object.is_object()) fail(field, "expected an object");
    const auto it = object.find(key);
    if (it == object.end()) fail(join(field, key), "missing");
    return *it;
  }
  const Json* optional(const Json& object, const char* key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  std::string text(const Json& value, const std::string& field) const {
    if (!value.is_string()) fail(field, "expected a string");
    return value.get<std::string>();
  }
  // No quantity of a plan comes near 1e9 (m, rad, N, s); a larger one is a damaged
  // file, and would reach the page as infinities and NaN through the arithmetic.
  double number(const Json& value, const std::string& field) const {
    if (!value.is_number()) fail(field, "expected a number");
    const double x = value.get<double>();
    if (!(std::abs(x) <= kLargestMagnitude)) fail(field, "expected a finite number of magnitude at most 1e9");
    return x;
  }
  int integer(const Json& value, const std::string& field) const {
    if (!value.is_number_integer()) fail(field, "expected an integer");
    return value.get<int>();
  }
  bool boolean(const Json& value, const std::string& field) const {
    if (!value.is_boolean()) fail(field, "expected true or false");
    return value.get<bool>();
  }
  // The string member `key` of an object.
  std::string textOf(const Json& object, const std::string& field, const char* key) const {
    return text(member(object, field, key), join(field, key));
  }
  const Json& array(const Json& value, const std::string& field) const {
    if (!value.is_array()) fail(field, "expected an array");
    return value;
  }
  Eigen::VectorXd numbers(const Json& value, const std::string& field, int size = -1) const {
    array(value, field);
    if (size >= 0 && static_cast<int>(value.size()) != size) {
      fail(field, "expected " + std::to_string(size) + " numbers, got " + std::to_string(value.size()));
    }
    Eigen::VectorXd out(static_cast<Eigen::Index>(value.size()));
    for (std::size_t i = 0; i < value.size(); ++i) out[static_cast<Eigen::Index>(i)] = number(value[i], at(field, i));
    return out;
  }
  Vector3 vector3(const Json& value, const std::string& field) const { return numbers(value, field, 3); }
  Transform pose(const Json& object, const std::string& field) const {
    const Eigen::VectorXd xyzw = numbers(member(object, field, "quaternion"), join(field, "quaternion"), 4);
    const Eigen::Quaterniond quaternion(xyzw[3], xyzw[0], xyzw[1], xyzw[2]);
    if (std::abs(quaternion.norm() - 1.0) > 1e-6) fail(join(field, "quaternion"), "expected a unit quaternion");
    return {quaternion.normalized().toRotationMatrix(), vector3(member(object, field, "position"), join(field, "position"))};
  }

  static std::string join(const std::string& field, const char* key) {
    return field.empty() ? key : field + "." + key;
  }
  static std::string at(const std::string& field, std::size_t index) {
    return field + "[" + std::to_string(index) + "]";
  }

 private:
  std::string path_;
};

// "torques": {joint: value}, when present.
JointTorques readTorques(const Reader& r, const Json& value, const std::string& field) {
  JointTorques torques;
  const Json* object = r.optional(value, "torques");
  if (!object) return torques;
  const std::string tf = Reader::join(field, "torques");
  if (!object->is_object()) r.fail(tf, "expected an object of joint torques");
  for (auto it = object->begin(); it != object->end(); ++it) {
    const double tau = r.number(it.value(), tf + "." + it.key());
    if (!std::isfinite(tau)) r.fail(tf + "." + it.key(), "expected a finite number");
    torques.emplace_back(it.key(), tau);
  }
  return torques;
}

PlanFileNode readNode(const Reader& r, const Json& value, const std::string& field) {
  PlanFileNode node;
  node.id = r.integer(r.member(value, field, "id"), Reader::join(field, "id"));
  if (const Json* parent = r.optional(value, "parent")) node.parent = r.integer(*parent, Reader::join(field, "parent"));
  node.potential = r.number(r.member(value, field, "potential"), Reader::join(field, "potential"));
  node.q = r.numbers(r.member(value, field, "q"), Reader::join(field, "q"));
  const std::string contactsField = Reader::join(field, "contacts");
  const Json& contacts = r.array(r.member(value, field, "contacts"), contactsField);
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const std::string cf = Reader::at(contactsField, c);
    PlanContact contact;
    contact.robotSurface = r.textOf(contacts[c], cf, "robot_surface");
    contact.environmentSurface = r.textOf(contacts[c], cf, "environment_surface");
    contact.fixed = r.boolean(r.member(contacts[c], cf, "fixed"), Reader::join(cf, "fixed"));
    node.contacts.push_back(std::move(contact));
  }
  node.torques = readTorques(r, value, field);
  return node;
}

void readEnvironment(const Reader& r, const Json& environment, PlanFile& plan) {
  const Json& objects = r.array(r.member(environment, "environment", "objects"), "environment.objects");
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string field = Reader::at("environment.objects", i);
    PlanFileObject object;
    object.name = r.text(r.member(objects[i], field, "name"), Reader::join(field, "name"));
    const std::string kind = r.text(r.member(objects[i], field, "kind"), Reader::join(field, "kind"));
    if (kind != "floor" && kind != "box") r.fail(Reader::join(field, "kind"), "expected \"floor\" or \"box\", got \"" + kind + "\"");
    object.floor = kind == "floor";
    object.worldFromObject = r.pose(objects[i], field);
    object.size = r.vector3(r.member(objects[i], field, "size"), Reader::join(field, "size"));
    plan.objects.push_back(std::move(object));
  }
  const Json& surfaces = r.array(r.member(environment, "environment", "surfaces"), "environment.surfaces");
  for (std::size_t i = 0; i < surfaces.size(); ++i) {
    const std::string field = Reader::at("environment.surfaces", i);
    PlanFileSurface surface;
    surface.name = r.text(r.member(surfaces[i], field, "name"), Reader::join(field, "name"));
    surface.object = r.text(r.member(surfaces[i], field, "object"), Reader::join(field, "object"));
    surface.worldFromSurface = r.pose(surfaces[i], field);
    const std::string pf = Reader::join(field, "polygon");
    const Json& polygon = r.array(r.member(surfaces[i], field, "polygon"), pf);
    for (std::size_t v = 0; v < polygon.size(); ++v) surface.polygon.push_back(r.numbers(polygon[v], Reader::at(pf, v), 2));
    surface.friction = r.number(r.member(surfaces[i], field, "friction"), Reader::join(field, "friction"));
    if (!std::isfinite(surface.friction) || surface.friction < 0.0)
      r.fail(Reader::join(field, "friction"), "expected a coefficient >= 0");
    plan.surfaces.push_back(std::move(surface));
  }
}

// A plan is a path of the search tree from its root: ids unique, the first node the
// root (parent -1, where parents are written), each next one a son of the one before.
void checkPath(const Reader& r, const Json& nodes, const std::vector<PlanFileNode>& read) {
  for (std::size_t i = 0; i < read.size(); ++i) {
    const std::string field = Reader::at("nodes", i);
    for (std::size_t j = 0; j < i; ++j) {
      if (read[j].id == read[i].id)
        r.fail(Reader::join(field, "id"), "expected an id of its own, got " + std::to_string(read[i].id) +
                                              ", the id of nodes[" + std::to_string(j) + "]");
    }
    if (!r.optional(nodes[i], "parent")) continue;
    const int expected = i == 0 ? -1 : read[i - 1].id;
    if (read[i].parent != expected)
      r.fail(Reader::join(field, "parent"),
             i == 0 ? "expected -1 (the first node is the search's root), got " + std::to_string(read[i].parent)
                    : "expected " + std::to_string(expected) + ", the id of the node before, got " +
                          std::to_string(read[i].parent));
  }
}

// Every contact names a surface of the plan's environment.
void checkEnvironmentSurfaces(const Reader& r, const PlanFile& plan) {
  auto known = [&](const std::string& name) {
    for (const PlanFileSurface& s : plan.surfaces)
      if (s.name == name) return true;
    return false;
  };
  auto check = [&](const std::string& name, const std::string& field) {
    if (!known(name)) r.fail(field, "expected a surface of environment.surfaces, got '" + name + "'");
  };
  for (std::size_t n = 0; n < plan.nodes.size(); ++n)
    for (std::size_t c = 0; c < plan.nodes[n].contacts.size(); ++c)
      check(plan.nodes[n].contacts[c].environmentSurface,
            Reader::join(Reader::at(Reader::join(Reader::at("nodes", n), "contacts"), c), "environment_surface"));
  for (std::size_t k = 0; k < plan.motion.size(); ++k)
    for (const PlanHeldContact& c : plan.motion[k].contacts)
      check(c.environmentSurface, "motion (transition " + std::to_string(plan.motion[k].transition) +
                                      ").contacts.environment_surface");
}

}  // namespace

PlanFile parsePlanText(const std::string& text, const std::string& path) {
  const Reader r(path);
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {  // a syntax error, or a number beyond a double
    throw std::runtime_error(path + ": not valid JSON: " + e.what());
  }
  if (!root.is_object()) r.fail("(document)", "expected a JSON object");
  const std::string format = r.text(r.member(root, "", "format"), "format");
  if (format != "stance-plan") r.fail("format", "expected \"stance-plan\", got \"" + format + "\"");
  const int version = r.integer(r.member(root, "", "version"), "version");
  if (version != 1) r.fail("version", "expected 1, got " + std::to_string(version));

  PlanFile plan;
  plan.path = path;
  plan.scenario = r.text(r.member(root, "", "scenario"), "scenario");
  plan.robot = r.text(r.member(root, "", "robot"), "robot");
  const Json& names = r.array(r.member(root, "", "q_names"), "q_names");
  for (std::size_t i = 0; i < names.size(); ++i) plan.qNames.push_back(r.text(names[i], Reader::at("q_names", i)));
  if (const Json* tools = r.optional(root, "held_tools")) {  // absent in plans written before it existed
    r.array(*tools, "held_tools");
    for (std::size_t i = 0; i < tools->size(); ++i) plan.heldTools.push_back(r.text((*tools)[i], Reader::at("held_tools", i)));
  }
  const Json& statistics = r.member(root, "", "statistics");
  plan.bodyFields = r.boolean(r.member(statistics, "statistics", "body_fields"), "statistics.body_fields");
  if (const Json* partial = r.optional(statistics, "partial")) {  // absent in plans written before it existed
    plan.partial = r.boolean(*partial, "statistics.partial");
  }
  plan.nodesGenerated = r.integer(r.member(statistics, "statistics", "nodes_generated"), "statistics.nodes_generated");
  plan.seconds = r.number(r.member(statistics, "statistics", "seconds"), "statistics.seconds");

  const Json& nodes = r.array(r.member(root, "", "nodes"), "nodes");
  if (nodes.empty()) r.fail("nodes", "expected at least one node");
  for (std::size_t i = 0; i < nodes.size(); ++i) plan.nodes.push_back(readNode(r, nodes[i], Reader::at("nodes", i)));
  checkPath(r, nodes, plan.nodes);

  if (const Json* exploration = r.optional(root, "exploration")) {
    r.array(*exploration, "exploration");
    for (std::size_t i = 0; i < exploration->size(); ++i) {
      const std::string field = Reader::at("exploration", i);
      const Json& entry = (*exploration)[i];
      plan.exploration.push_back({r.vector3(r.member(entry, field, "waist"), Reader::join(field, "waist")),
                                  r.boolean(r.member(entry, field, "kept"), Reader::join(field, "kept"))});
    }
  }
  if (const Json* motion = r.optional(root, "motion")) {
    plan.hasMotion = true;
    plan.motionComplete = r.boolean(r.member(*motion, "motion", "complete"), "motion.complete");
    const Json& transitions = r.array(r.member(*motion, "motion", "transitions"), "motion.transitions");
    double last = 0.0;
    for (std::size_t i = 0; i < transitions.size(); ++i) {
      const std::string field = Reader::at("motion.transitions", i);
      plan.transitionOk.push_back(r.boolean(r.member(transitions[i], field, "ok"), Reader::join(field, "ok")));
      const Json& samples = r.array(r.member(transitions[i], field, "samples"), Reader::join(field, "samples"));
      for (std::size_t k = i == 0 ? 0 : 1; k < samples.size(); ++k) {
        const std::string at = Reader::at(Reader::join(field, "samples"), k);
        PlanMotionSample sample;
        sample.transition = static_cast<int>(i);
        sample.time = r.number(r.member(samples[k], at, "t"), Reader::join(at, "t"));
        if (!std::isfinite(sample.time) || sample.time < last) r.fail(Reader::join(at, "t"), "expected a time not before the last");
        last = sample.time;
        // As long as the nodes' q (whether that fits the robot is the reader's caller's to say).
        sample.q = r.numbers(r.member(samples[k], at, "q"), Reader::join(at, "q"),
                             static_cast<int>(plan.nodes.front().q.size()));
        const std::string cf = Reader::join(at, "contacts");
        const Json& contacts = r.array(r.member(samples[k], at, "contacts"), cf);
        for (std::size_t c = 0; c < contacts.size(); ++c) {
          const std::string f = Reader::at(cf, c);
          PlanHeldContact held;
          held.robotSurface = r.textOf(contacts[c], f, "robot_surface");
          held.environmentSurface = r.textOf(contacts[c], f, "environment_surface");
          held.loaded = r.boolean(r.member(contacts[c], f, "loaded"), Reader::join(f, "loaded"));
          held.clearance = r.number(r.member(contacts[c], f, "clearance"), Reader::join(f, "clearance"));
          if (!std::isfinite(held.clearance) || held.clearance < 0.0)
            r.fail(Reader::join(f, "clearance"), "expected a distance >= 0");
          held.fixed = r.boolean(r.member(contacts[c], f, "fixed"), Reader::join(f, "fixed"));
          if (held.loaded && !held.fixed) r.fail(Reader::join(f, "fixed"), "expected true for a loaded contact");
          sample.contacts.push_back(std::move(held));
        }
        sample.torques = readTorques(r, samples[k], at);
        plan.motion.push_back(std::move(sample));
      }
    }
  }
  readEnvironment(r, r.member(root, "", "environment"), plan);
  checkEnvironmentSurfaces(r, plan);
  return plan;
}

PlanFile readPlanFile(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw std::runtime_error(path + ": cannot open the plan file");
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw std::runtime_error(path + ": cannot read the plan file");
  return parsePlanText(text.str(), path);
}

}  // namespace stance::formats
