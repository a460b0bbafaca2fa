// Reads a scenario file (format: scenarios/README.md). Every key is checked against
// the keys its section allows, so a typo is an error rather than a silent default;
// every error names the file, line, column and field, and what was expected.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <limits>
#include <stdexcept>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/kinematics/forward_kinematics.hpp"
#include "stance/planner/detail/polygon.hpp"
#include "stance/planner/detail/start_contact.hpp"
#include "yaml_reader.hpp"

namespace stance::formats {
namespace {

using namespace stance::planner;  // the scenario's types, read here
using detail::YamlReader;

std::string joined(std::initializer_list<const char*> names) {
  std::string out;
  for (const char* name : names) out += (out.empty() ? "" : ", ") + std::string(name);
  return out;
}

template <class Names>
std::string joinedNames(const Names& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "'" : ", '") + name + "'";
  return out.empty() ? "(none)" : out;
}

class ScenarioReader {
 public:
  ScenarioReader(const std::string& path, const RobotLoader& loadRobotFile)
      : path_(path), in_(path), loadRobotFile_(loadRobotFile) {}

  Scenario read() {
    const YAML::Node root = in_.loadFile(path_);
    if (!root.IsMap()) in_.fail(root, "scenario", "a map of sections");
    requireKeys(root, "scenario",
                {"name", "description", "robot", "environment", "start", "start_contacts", "guide", "tasks",
                 "candidates", "potential", "goal", "limits", "posture"});
    Scenario s;
    s.path = path_;
    s.name = in_.text(in_.child(root, "name", "name"), "name");
    if (root["description"]) s.description = in_.text(root["description"], "description");
    s.robot = std::make_unique<Robot>(readRobot(in_.child(root, "robot", "robot")));
    robot_ = s.robot.get();
    s.scene = makeScene(*robot_, readEnvironment(in_.child(root, "environment", "environment")));
    environment_ = &s.scene.environment;

    s.startPosture = readPosture(in_.child(root, "start", "start"), "start");
    s.startContacts = readStartContacts(in_.child(root, "start_contacts", "start_contacts"), s.startPosture);
    s.guide = readGuide(root["guide"], s.startPosture);
    if (root["tasks"]) s.tasks = readTasks(root["tasks"]);
    readCandidates(root["candidates"], s);
    if (root["potential"]) s.potential = readPotential(root["potential"]);
    s.end = readGoal(in_.child(root, "goal", "goal"));
    if (root["limits"]) s.planner = readLimits(root["limits"]);
    if (root["posture"]) s.posture = readPostureSettings(root["posture"]);
    requireEffortLimits(root, s.posture);
    return s;
  }

 private:
  // ---- helpers -------------------------------------------------------------

  void requireKeys(const YAML::Node& node, const std::string& element, std::initializer_list<const char*> allowed) const {
    if (!node.IsMap()) in_.fail(node, element, "a map with keys " + joined(allowed));
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      const bool known = std::any_of(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; });
      if (!known) in_.fail(entry.first, element + "." + key, "no unknown key; allowed keys are " + joined(allowed));
    }
  }

  void requireList(const YAML::Node& node, const std::string& element, const std::string& of) const {
    if (!node.IsSequence()) in_.fail(node, element, "a list of " + of);
  }

  double nonNegative(const YAML::Node& node, const std::string& element) const {
    const double value = in_.number(node, element);
    if (value < 0.0) in_.fail(node, element, "a number >= 0");
    return value;
  }

  double angle(const YAML::Node& node, const std::string& element) const {
    const double value = in_.number(node, element);
    if (!(value > 0.0 && value <= M_PI)) in_.fail(node, element, "an angle in (0, pi] rad");
    return value;
  }

  int integerAtLeast(const YAML::Node& node, const std::string& element, int minimum) const {
    const int value = in_.integer(node, element);
    if (value < minimum) in_.fail(node, element, "an integer >= " + std::to_string(minimum));
    return value;
  }

  static std::string item(const std::string& element, std::size_t i) {
    return element + "[" + std::to_string(i) + "]";
  }

  int robotSurface(const YAML::Node& node, const std::string& element) const {
    const std::string name = in_.text(node, element);
    const int index = robot_->surfaceIndex(name);
    if (index < 0) {
      std::vector<std::string> names;
      for (const RobotSurface& surface : robot_->surfaces) names.push_back(surface.name);
      in_.fail(node, element, "a contact surface of robot '" + robot_->name + "' (" + joinedNames(names) + "), got '" +
                                  name + "'");
    }
    return index;
  }

  int environmentSurface(const YAML::Node& node, const std::string& element) const {
    const std::string name = in_.text(node, element);
    const int index = environment_->surfaceIndex(name);
    if (index < 0) {
      std::vector<std::string> names;
      for (const EnvironmentSurface& surface : environment_->surfaces()) names.push_back(surface.name);
      in_.fail(node, element, "an environment surface (" + joinedNames(names) + "), got '" + name + "'");
    }
    return index;
  }

  Index robotFrame(const YAML::Node& node, const std::string& element) const {
    const std::string name = in_.text(node, element);
    const Index frame = robot_->model.frameIndex(name);
    if (frame == kinematics::kNoIndex) in_.fail(node, element, "a frame of robot '" + robot_->name + "', got '" + name + "'");
    return frame;
  }

  // [[robot_surface, environment_surface], ...]: `each(pair node, its element name,
  // the pair's surfaces)` for every entry, in order.
  template <typename Each>
  void forEachSurfacePair(const YAML::Node& node, const std::string& element, Each&& each) const {
    requireList(node, element, "[robot_surface, environment_surface] pairs");
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node pair = node[i];
      const std::string name = item(element, i);
      if (!pair.IsSequence() || pair.size() != 2) in_.fail(pair, name, "a pair [robot_surface, environment_surface]");
      each(pair, name, CandidateContact{robotSurface(pair[0], name + "[0]"), environmentSurface(pair[1], name + "[1]")});
    }
  }

  // A contact set: a robot surface appears at most once.
  ContactSet readContactPairs(const YAML::Node& node, const std::string& element) const {
    ContactSet contacts;
    forEachSurfacePair(node, element, [&](const YAML::Node& pair, const std::string& name, CandidateContact surfaces) {
      Contact c;
      c.robotSurface = surfaces.robotSurface;
      c.environmentSurface = surfaces.environmentSurface;
      for (const Contact& other : contacts) {
        if (other.robotSurface == c.robotSurface) {
          in_.fail(pair[0], name + "[0]", "each robot surface at most once in a contact set");
        }
      }
      contacts.push_back(c);
    });
    return contacts;
  }

  // ---- sections ------------------------------------------------------------

  Robot readRobot(const YAML::Node& node) const {
    const std::string relative = in_.text(node, "robot");
    const std::filesystem::path sidecar = std::filesystem::path(path_).parent_path() / relative;
    if (!std::filesystem::is_regular_file(sidecar)) {
      in_.fail(node, "robot", "the path of a robot sidecar file relative to the scenario; '" + sidecar.string() +
                                  "' does not exist");
    }
    try {
      return loadRobotFile_(sidecar.lexically_normal().string());
    } catch (const std::exception& e) {
      in_.fail(node, "robot", "a loadable robot sidecar: " + std::string(e.what()));
    }
  }

  Environment readEnvironment(const YAML::Node& node) const {
    requireKeys(node, "environment", {"floor", "boxes"});
    Environment env;
    if (const YAML::Node floor = node["floor"]) {
      requireKeys(floor, "environment.floor", {"name", "height", "half_extent"});
      const std::string name = floor["name"] ? in_.text(floor["name"], "environment.floor.name") : "floor";
      const double height = floor["height"] ? in_.number(floor["height"], "environment.floor.height") : 0.0;
      const double halfExtent =
          floor["half_extent"] ? in_.positive(floor["half_extent"], "environment.floor.half_extent") : 50.0;
      env.addFloor(name, height, halfExtent);
    }
    if (const YAML::Node boxes = node["boxes"]) {
      requireList(boxes, "environment.boxes", "boxes");
      for (std::size_t i = 0; i < boxes.size(); ++i) readBox(boxes[i], item("environment.boxes", i), env);
    }
    return env;
  }

  void readBox(const YAML::Node& box, const std::string& element, Environment& env) const {
    requireKeys(box, element, {"name", "center", "rpy", "size", "surfaces"});
    const YAML::Node nameNode = in_.child(box, "name", element);
    const std::string name = in_.text(nameNode, element + ".name");
    if (env.objectIndex(name) >= 0) in_.fail(nameNode, element + ".name", "a name no other object has, got '" + name + "'");
    Transform worldFromBox;
    worldFromBox.translation = in_.vector3(in_.child(box, "center", element), element + ".center");
    if (const YAML::Node rpy = box["rpy"]) {
      const Vector3 angles = in_.vector3(rpy, element + ".rpy");
      worldFromBox.rotation = kinematics::rotationFromRpy(angles.x(), angles.y(), angles.z());
    }
    const YAML::Node sizeNode = in_.child(box, "size", element);
    if (!sizeNode.IsSequence() || sizeNode.size() != 3) in_.fail(sizeNode, element + ".size", "a list of 3 numbers");
    Vector3 size;
    for (int k = 0; k < 3; ++k) size[k] = in_.positive(sizeNode[k], item(element + ".size", k) + " (full edge length, m)");
    env.addBox(name, worldFromBox, size);
    if (const YAML::Node surfaces = box["surfaces"]) {
      requireList(surfaces, element + ".surfaces", "surfaces");
      for (std::size_t k = 0; k < surfaces.size(); ++k) {
        readBoxSurface(surfaces[k], item(element + ".surfaces", k), name, size, env);
      }
    }
  }

  void readBoxSurface(const YAML::Node& node, const std::string& element, const std::string& box, const Vector3& size,
                      Environment& env) const {
    requireKeys(node, element, {"name", "face", "inset", "friction"});
    const YAML::Node nameNode = in_.child(node, "name", element);
    const std::string name = in_.text(nameNode, element + ".name");
    if (env.surfaceIndex(name) >= 0) in_.fail(nameNode, element + ".name", "a name no other surface has, got '" + name + "'");
    const YAML::Node faceNode = in_.child(node, "face", element);
    const std::string faceName = in_.text(faceNode, element + ".face");
    static const std::pair<const char*, BoxFace> kFaces[] = {{"+x", BoxFace::PlusX}, {"-x", BoxFace::MinusX},
                                                             {"+y", BoxFace::PlusY}, {"-y", BoxFace::MinusY},
                                                             {"+z", BoxFace::PlusZ}, {"-z", BoxFace::MinusZ}};
    const auto face = std::find_if(std::begin(kFaces), std::end(kFaces), [&](const auto& f) { return faceName == f.first; });
    if (face == std::end(kFaces)) in_.fail(faceNode, element + ".face", "one of +x, -x, +y, -y, +z, -z, got '" + faceName + "'");
    const double inset = node["inset"] ? nonNegative(node["inset"], element + ".inset") : 0.0;
    const double friction = node["friction"] ? in_.positive(node["friction"], element + ".friction") : 0.7;
    // The face spans the two box axes other than its normal; the inset must leave some of it.
    const int normalAxis = static_cast<int>(face - std::begin(kFaces)) / 2;
    double smallest = kinematics::kInfinity;
    for (int k = 0; k < 3; ++k) {
      if (k != normalAxis) smallest = std::min(smallest, 0.5 * size[k]);
    }
    if (inset >= smallest) in_.fail(node["inset"], element + ".inset", "an inset smaller than half the face's shorter side");
    env.addBoxFaceSurface(name, box, face->second, friction, inset);
  }

  // A posture: a named posture of the robot, then the root placement and joint overrides.
  Eigen::VectorXd readPosture(const YAML::Node& node, const std::string& element) const {
    requireKeys(node, element, {"posture", "root", "yaw", "rpy", "joints"});
    const YAML::Node nameNode = in_.child(node, "posture", element);
    const std::string name = in_.text(nameNode, element + ".posture");
    const auto named = robot_->postures.find(name);
    if (named == robot_->postures.end()) {
      std::vector<std::string> names;
      for (const auto& entry : robot_->postures) names.push_back(entry.first);
      in_.fail(nameNode, element + ".posture",
               "a named posture of robot '" + robot_->name + "' (" + joinedNames(names) + "), got '" + name + "'");
    }
    Eigen::VectorXd q = named->second;
    const kinematics::Model& model = robot_->model;
    if (node["root"] || node["yaw"] || node["rpy"]) {
      if (!model.hasFreeFlyer()) in_.fail(node, element, "no root placement: the robot has a fixed base");
    }
    if (const YAML::Node root = node["root"]) q.head<3>() = in_.vector3(root, element + ".root");
    if (node["yaw"] && node["rpy"]) in_.fail(node["rpy"], element + ".rpy", "either yaw or rpy, not both");
    Matrix3 rotation = Matrix3::Identity();
    if (const YAML::Node yaw = node["yaw"]) rotation = kinematics::rotationFromRpy(0, 0, in_.number(yaw, element + ".yaw"));
    if (const YAML::Node rpy = node["rpy"]) {
      const Vector3 angles = in_.vector3(rpy, element + ".rpy");
      rotation = kinematics::rotationFromRpy(angles.x(), angles.y(), angles.z());
    }
    if (node["yaw"] || node["rpy"]) q.segment<4>(3) = kinematics::Quaternion(rotation).coeffs();
    if (const YAML::Node joints = node["joints"]) {
      if (!joints.IsMap()) in_.fail(joints, element + ".joints", "a map of joint names to values");
      for (const auto& joint : joints) {
        const std::string jointName = joint.first.as<std::string>();
        const std::string field = element + ".joints." + jointName;
        const Index body = model.jointIndex(jointName);
        if (body == kinematics::kNoIndex) {
          in_.fail(joint.first, field, "a joint of robot '" + robot_->name + "', got '" + jointName + "'");
        }
        const double value = in_.number(joint.second, field);
        const Index qi = model.qIndex[body];
        if (value < model.lowerLimit[qi] - 1e-9 || value > model.upperLimit[qi] + 1e-9) {
          in_.fail(joint.second, field,
                   "a value within the joint's limits [" + std::to_string(model.lowerLimit[qi]) + ", " +
                       std::to_string(model.upperLimit[qi]) + "]");
        }
        q[qi] = value;
      }
    }
    return q;
  }

  // Start contacts are fixed where the start posture puts them; that posture must
  // actually hold them (surfaces touching, normals opposed, polygon inside).
  ContactSet readStartContacts(const YAML::Node& node, const Eigen::VectorXd& start) const {
    ContactSet contacts = readContactPairs(node, "start_contacts");
    if (contacts.empty()) in_.fail(node, "start_contacts", "at least one contact");
    kinematics::Data data(robot_->model);
    kinematics::forwardKinematics(robot_->model, data, start);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const std::string wrong = planner::detail::placeStartContact(*robot_, *environment_, data, contacts[i]);
      if (!wrong.empty()) in_.fail(node[i], item("start_contacts", i), wrong);
    }
    return contacts;
  }

  // Key postures of T; the entry `start` stands for the start posture. Default: the start alone.
  std::vector<Eigen::VectorXd> readGuide(const YAML::Node& node, const Eigen::VectorXd& start) const {
    if (!node) return {start};
    requireList(node, "guide", "key postures");
    if (node.size() == 0) in_.fail(node, "guide", "at least one key posture");
    std::vector<Eigen::VectorXd> guide;
    for (std::size_t i = 0; i < node.size(); ++i) {
      if (node[i].IsScalar() && node[i].as<std::string>() == "start") {
        guide.push_back(start);
      } else {
        guide.push_back(readPosture(node[i], item("guide", i)));
      }
    }
    return guide;
  }

  std::vector<std::shared_ptr<const Task>> readTasks(const YAML::Node& node) const {
    requireList(node, "tasks", "tasks, each {keep_vertical: ...}, {gaze_at: ...} or {look_at_new_contact: ...}");
    std::vector<std::shared_ptr<const Task>> tasks;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string element = item("tasks", i);
      const YAML::Node entry = node[i];
      if (!entry.IsMap() || entry.size() != 1) {
        in_.fail(entry, element, "a map with exactly one of keep_vertical, gaze_at, look_at_new_contact");
      }
      requireKeys(entry, element, {"keep_vertical", "gaze_at", "look_at_new_contact"});
      const std::string kind = entry.begin()->first.as<std::string>();
      const YAML::Node body = entry.begin()->second;
      const std::string field = element + "." + kind;
      if (kind == "keep_vertical") {
        requireKeys(body, field, {"tool", "min_up"});
        const YAML::Node toolNode = in_.child(body, "tool", field);
        const std::string tool = in_.text(toolNode, field + ".tool");
        if (robot_->toolIndex(tool) < 0) {
          std::vector<std::string> names;
          for (const Tool& t : robot_->tools) names.push_back(t.name);
          in_.fail(toolNode, field + ".tool", "a tool of robot '" + robot_->name + "' (" + joinedNames(names) + "), got '" + tool + "'");
        }
        double minUp = 0.5;
        if (body["min_up"]) {
          minUp = in_.number(body["min_up"], field + ".min_up");
          if (!(minUp >= 0.0 && minUp < 1.0)) in_.fail(body["min_up"], field + ".min_up", "a number in [0, 1)");
        }
        tasks.push_back(makeKeepAxisVerticalTask(*robot_, tool, minUp));
      } else if (kind == "gaze_at") {
        requireKeys(body, field, {"frame", "target", "half_angle"});
        const YAML::Node frame = in_.child(body, "frame", field);
        robotFrame(frame, field + ".frame");
        const Vector3 target = in_.vector3(in_.child(body, "target", field), field + ".target");
        const double halfAngle = angle(in_.child(body, "half_angle", field), field + ".half_angle");
        tasks.push_back(makeGazeAtPointTask(*robot_, frame.as<std::string>(), target, halfAngle));
      } else {
        requireKeys(body, field, {"frame", "half_angle"});
        const YAML::Node frame = in_.child(body, "frame", field);
        robotFrame(frame, field + ".frame");
        const double halfAngle = angle(in_.child(body, "half_angle", field), field + ".half_angle");
        tasks.push_back(makeLookAtNewContactTask(*robot_, frame.as<std::string>(), halfAngle));
      }
    }
    return tasks;
  }

  // A list of distinct surface names, at least one, as indices; `absent` says what
  // leaving the key out means.
  template <typename Lookup>
  std::vector<int> surfaceList(const YAML::Node& list, const std::string& element, const char* absent,
                               Lookup&& lookup) const {
    requireList(list, element, "surface names");
    if (list.size() == 0) in_.fail(list, element, std::string("at least one surface (leave the key out for ") + absent + ")");
    std::vector<int> out;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const int index = lookup(list[i], item(element, i));
      if (std::find(out.begin(), out.end(), index) != out.end()) in_.fail(list[i], item(element, i), "each surface once");
      out.push_back(index);
    }
    return out;
  }

  // Either `pairs` ([[robot_surface, environment_surface], ...]) or the two lists,
  // whose product is taken; a list left out means every surface. `not_alone`: robot
  // surfaces that never make up a contact set by themselves.
  void readCandidates(const YAML::Node& node, Scenario& s) const {
    s.candidates.clear();
    s.notAlone.clear();
    if (node) requireKeys(node, "candidates", {"robot_surfaces", "environment_surfaces", "pairs", "not_alone"});
    auto robotSurfaceAt = [&](const YAML::Node& n, const std::string& e) { return robotSurface(n, e); };
    if (node && node["not_alone"])
      s.notAlone = surfaceList(node["not_alone"], "candidates.not_alone", "none", robotSurfaceAt);
    if (node && node["pairs"]) {
      const YAML::Node pairs = node["pairs"];
      if (node["robot_surfaces"] || node["environment_surfaces"])
        in_.fail(pairs, "candidates.pairs", "either pairs or robot_surfaces / environment_surfaces, not both");
      forEachSurfacePair(pairs, "candidates.pairs", [&](const YAML::Node& pair, const std::string& name, CandidateContact c) {
        for (const CandidateContact& other : s.candidates)
          if (other.robotSurface == c.robotSurface && other.environmentSurface == c.environmentSurface)
            in_.fail(pair, name, "each pair once");
        s.candidates.push_back(c);
      });
      if (s.candidates.empty()) in_.fail(pairs, "candidates.pairs", "at least one pair (leave the key out for all)");
      return;
    }
    auto readList = [&](const char* key, int count, auto&& lookup) {
      if (node && node[key]) return surfaceList(node[key], std::string("candidates.") + key, "all", lookup);
      std::vector<int> out;
      for (int i = 0; i < count; ++i) out.push_back(i);
      return out;
    };
    const std::vector<int> robotSurfaces =
        readList("robot_surfaces", static_cast<int>(robot_->surfaces.size()), robotSurfaceAt);
    const std::vector<int> environmentSurfaces =
        readList("environment_surfaces", static_cast<int>(environment_->surfaces().size()),
                 [&](const YAML::Node& n, const std::string& e) { return environmentSurface(n, e); });
    for (int rs : robotSurfaces)
      for (int es : environmentSurfaces) s.candidates.push_back({rs, es});
  }

  PotentialSettings readPotential(const YAML::Node& node) const {
    requireKeys(node, "potential", {"k", "alpha", "body_fields"});
    PotentialSettings p;
    if (node["k"]) p.progressGain = nonNegative(node["k"], "potential.k");
    if (node["alpha"]) p.alpha = nonNegative(node["alpha"], "potential.alpha");
    if (const YAML::Node fields = node["body_fields"]) {
      requireList(fields, "potential.body_fields", "{frame, lambda, k} entries");
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string element = item("potential.body_fields", i);
        requireKeys(fields[i], element, {"frame", "lambda", "k"});
        BodyField field;
        const YAML::Node frame = in_.child(fields[i], "frame", element);
        field.frameIndex = robotFrame(frame, element + ".frame");
        field.frame = frame.as<std::string>();
        if (fields[i]["lambda"]) field.lambda = nonNegative(fields[i]["lambda"], element + ".lambda");
        if (fields[i]["k"]) field.progressGain = nonNegative(fields[i]["k"], element + ".k");
        p.bodyFields.push_back(field);
      }
    }
    return p;
  }

  EndCondition readGoal(const YAML::Node& node) const {
    requireKeys(node, "goal", {"contacts", "frame", "region"});
    EndCondition end;
    if (!node["contacts"] && !node["frame"]) in_.fail(node, "goal", "goal contacts, or a frame and a region, or both");
    if (const YAML::Node contacts = node["contacts"]) {
      end.goalContacts = readContactPairs(contacts, "goal.contacts");
      if (end.goalContacts.empty()) in_.fail(contacts, "goal.contacts", "at least one contact");
    }
    if (node["frame"] || node["region"]) {
      const YAML::Node frame = in_.child(node, "frame", "goal");
      end.frameIndex = robotFrame(frame, "goal.frame");
      end.frame = frame.as<std::string>();
      const YAML::Node region = in_.child(node, "region", "goal");
      requireKeys(region, "goal.region", {"min", "max"});
      end.regionMin = in_.vector3(in_.child(region, "min", "goal.region"), "goal.region.min");
      end.regionMax = in_.vector3(in_.child(region, "max", "goal.region"), "goal.region.max");
      if (!(end.regionMin.array() <= end.regionMax.array()).all()) {
        in_.fail(region["max"], "goal.region.max", "max >= min on every axis");
      }
    }
    return end;
  }

  PlannerSettings readLimits(const YAML::Node& node) const {
    requireKeys(node, "limits", {"max_nodes", "max_seconds", "seed", "start_jitter", "threads", "min_node_distance",
                                 "record_exploration", "check_transitions"});
    PlannerSettings p;
    if (node["max_nodes"]) p.maxNodes = integerAtLeast(node["max_nodes"], "limits.max_nodes", 1);
    if (node["max_seconds"]) p.maxSeconds = in_.positive(node["max_seconds"], "limits.max_seconds");
    if (node["seed"]) p.seed = static_cast<unsigned>(integerAtLeast(node["seed"], "limits.seed", 0));
    if (node["start_jitter"]) p.startJitter = nonNegative(node["start_jitter"], "limits.start_jitter");
    if (node["threads"]) p.threads = integerAtLeast(node["threads"], "limits.threads", 0);
    if (node["min_node_distance"]) p.minNodeDistance = nonNegative(node["min_node_distance"], "limits.min_node_distance");
    if (node["record_exploration"]) p.recordExploration = in_.boolean(node["record_exploration"], "limits.record_exploration");
    if (const YAML::Node check = node["check_transitions"]) {
      const std::string value = in_.text(check, "limits.check_transitions");
      bool known = false;
      for (const TransitionCheck c : {TransitionCheck::None, TransitionCheck::KeyPostures, TransitionCheck::Motion}) {
        if (value == toString(c)) {
          p.transitions = c;
          known = true;
        }
      }
      if (!known) in_.fail(check, "limits.check_transitions", "one of none, key_postures, motion, got '" + value + "'");
    }
    return p;
  }

  // Torques bounded by the URDF's effort limits need one on every actuated joint.
  void requireEffortLimits(const YAML::Node& root, const PostureSettings& posture) const {
    if (!posture.modelsTorques()) return;
    const kinematics::Model& model = robot_->model;
    for (Index b = 1; b < model.bodyCount(); ++b) {
      const double effort = model.effortLimit[model.vIndex[b]];
      if (std::isfinite(effort) && effort > 0.0) continue;
      in_.fail(root["posture"] ? root["posture"] : root, "posture.torque_limits",
               "an effort limit on every actuated joint of " + robot_->urdfPath + " (joint '" + model.jointNames[b] +
                   "' has none: <limit effort> missing or 0), or posture.torque_limits: false");
    }
  }

  PostureSettings readPostureSettings(const YAML::Node& node) const {
    requireKeys(node, "posture",
                {"environment_margin", "self_margin", "activation_distance", "contact_inset", "reference_weight",
                 "force_regularization", "stability", "friction_pyramid_sides", "root_rotation_bound",
                 "check_tolerance", "iteration_budget", "solver", "balance_margin", "friction_margin",
                 "torque_limits", "torque_limit_scale", "model"});
    PostureSettings p = PostureSettings::forPlanning();
    auto set = [&](const char* key, double& out, bool strictlyPositive) {
      if (const YAML::Node value = node[key]) {
        const std::string element = std::string("posture.") + key;
        out = strictlyPositive ? in_.positive(value, element) : nonNegative(value, element);
      }
    };
    set("environment_margin", p.environmentMargin, false);
    set("self_margin", p.selfMargin, false);
    set("activation_distance", p.activationDistance, true);
    set("contact_inset", p.contactInset, false);
    set("reference_weight", p.referenceWeight, false);
    set("force_regularization", p.forceRegularization, false);
    set("root_rotation_bound", p.rootRotationBound, true);
    set("check_tolerance", p.checkTolerance, true);
    // The paper's model first, so that the keys below refine it.
    if (const YAML::Node model = node["model"]) {
      const std::string value = in_.text(model, "posture.model");
      if (value == "paper") p.withPaperModel();
      else if (value != "robust") in_.fail(model, "posture.model", "one of robust, paper, got '" + value + "'");
    }
    set("balance_margin", p.balanceMargin, false);
    set("friction_margin", p.frictionMargin, false);
    if (p.frictionMargin >= 1.0) in_.fail(node["friction_margin"], "posture.friction_margin", "a number in [0, 1)");
    if (node["torque_limit_scale"]) p.torqueLimitScale = in_.positive(node["torque_limit_scale"], "posture.torque_limit_scale");
    if (node["torque_limits"] && !in_.boolean(node["torque_limits"], "posture.torque_limits")) {
      p.torqueLimitScale = std::numeric_limits<double>::infinity();
    }
    if (p.activationDistance <= std::max(p.environmentMargin, p.selfMargin)) {
      in_.fail(node, "posture.activation_distance", "an activation distance larger than both margins");
    }
    if (const YAML::Node stability = node["stability"]) {
      const std::string value = in_.text(stability, "posture.stability");
      if (value == "automatic") p.stability = StabilityModel::Automatic;
      else if (value == "support_polygon") p.stability = StabilityModel::SupportPolygon;
      else if (value == "friction_cones") p.stability = StabilityModel::FrictionCones;
      else in_.fail(stability, "posture.stability", "one of automatic, support_polygon, friction_cones, got '" + value + "'");
    }
    if (node["iteration_budget"]) {
      p.iterationBudget = integerAtLeast(node["iteration_budget"], "posture.iteration_budget", 1);
    }
    if (node["friction_pyramid_sides"]) {
      p.frictionPyramidSides = integerAtLeast(node["friction_pyramid_sides"], "posture.friction_pyramid_sides", 3);
    }
    if (const YAML::Node solver = node["solver"]) {
      requireKeys(solver, "posture.solver",
                  {"max_iterations", "optimality_tolerance", "feasibility_tolerance", "acceptable_iterations"});
      if (solver["max_iterations"]) {
        p.solver.maxIterations = integerAtLeast(solver["max_iterations"], "posture.solver.max_iterations", 1);
      }
      if (solver["optimality_tolerance"]) {
        p.solver.optimalityTolerance = in_.positive(solver["optimality_tolerance"], "posture.solver.optimality_tolerance");
      }
      if (solver["feasibility_tolerance"]) {
        p.solver.feasibilityTolerance =
            in_.positive(solver["feasibility_tolerance"], "posture.solver.feasibility_tolerance");
      }
      if (solver["acceptable_iterations"]) {
        p.solver.acceptableIterations =
            integerAtLeast(solver["acceptable_iterations"], "posture.solver.acceptable_iterations", 0);
      }
    }
    return p;
  }

  std::string path_;
  YamlReader in_;
  const RobotLoader& loadRobotFile_;
  const Robot* robot_ = nullptr;
  const Environment* environment_ = nullptr;
};

}  // namespace

planner::Scenario loadScenario(const std::string& path, const RobotLoader& loadRobotFile) {
  return ScenarioReader(path, loadRobotFile).read();
}

planner::Scenario loadScenario(const std::string& path) {
  return loadScenario(path, [](const std::string& sidecar) { return loadRobot(sidecar); });
}

}  // namespace stance::formats
