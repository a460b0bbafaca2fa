// Reads collision shapes and self-collision filters from a robot sidecar file
// (robots/README.md). Every error names the file, the line and column (from
// yaml-cpp's marks), the element and what was expected.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "stance/collision/collision_model.hpp"

namespace stance::collision {
namespace {

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& element, const std::string& expected) const {
    std::ostringstream msg;
    msg << source_;
    if (node.IsDefined() && node.Mark().line >= 0)
      msg << ':' << node.Mark().line + 1 << ':' << node.Mark().column + 1;
    msg << ": " << element << ": expected " << expected;
    throw std::runtime_error(msg.str());
  }

  // Child `key` of map `parent`, which must exist.
  YAML::Node child(const YAML::Node& parent, const std::string& key, const std::string& element) const {
    const YAML::Node node = parent[key];
    if (!node) fail(parent, element, "a key '" + key + "'");
    return node;
  }

  double number(const YAML::Node& node, const std::string& element) const {
    if (!node.IsScalar()) fail(node, element, "a number");
    try {
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, element, "a number");
    }
  }

  double positive(const YAML::Node& node, const std::string& element) const {
    const double x = number(node, element);
    if (!(x > 0.0)) fail(node, element, "a positive number");
    return x;
  }

  Vector3 vector3(const YAML::Node& node, const std::string& element) const {
    if (!node.IsSequence() || node.size() != 3) fail(node, element, "a list of 3 numbers");
    return {number(node[0], element + "[0]"), number(node[1], element + "[1]"), number(node[2], element + "[2]")};
  }

  std::string name(const YAML::Node& node, const std::string& element) const {
    if (!node.IsScalar()) fail(node, element, "a name");
    return node.as<std::string>();
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

Transform poseFromCentreRpy(const Reader& in, const YAML::Node& spec, const std::string& element) {
  Transform t;
  t.translation = in.vector3(in.child(spec, "center", element), element + ".center");
  if (spec["rpy"]) {
    const Vector3 rpy = in.vector3(spec["rpy"], element + ".rpy");
    t.rotation = kinematics::rotationFromRpy(rpy.x(), rpy.y(), rpy.z());
  }
  return t;
}

void readShape(const Reader& in, const kinematics::Model& model, const YAML::Node& entry,
               const std::string& element, CollisionModel& out) {
  if (!entry.IsMap()) in.fail(entry, element, "a map with 'link' and one shape");
  const std::string link = in.name(in.child(entry, "link", element), element + ".link");
  if (model.frameIndex(link) == kinematics::kNoIndex)
    in.fail(entry["link"], element + ".link", "a link of the URDF, not '" + link + "'");
  int shapes = 0;
  for (const char* key : {"capsule", "box", "sphere", "convex"}) shapes += entry[key] ? 1 : 0;
  if (shapes != 1) in.fail(entry, element, "exactly one of capsule, box, sphere, convex");
  if (const YAML::Node spec = entry["capsule"]) {
    const std::string e = element + ".capsule";
    const Vector3 a = in.vector3(in.child(spec, "a", e), e + ".a");
    const Vector3 b = in.vector3(in.child(spec, "b", e), e + ".b");
    const double radius = in.positive(in.child(spec, "radius", e), e + ".radius");
    double length = 0.0;
    const Transform pose = capsulePlacement(a, b, &length);
    out.addRobotShape(model, link, pose, Shape::capsule(radius, length));
  } else if (const YAML::Node boxSpec = entry["box"]) {
    const std::string e = element + ".box";
    const Vector3 size = in.vector3(in.child(boxSpec, "size", e), e + ".size");
    if (!(size.minCoeff() > 0.0)) in.fail(boxSpec["size"], e + ".size", "positive edge lengths");
    const double rounding = boxSpec["rounding"] ? in.number(boxSpec["rounding"], e + ".rounding") : 0.0;
    if (!(rounding >= 0.0) || 2.0 * rounding > size.minCoeff())
      in.fail(boxSpec["rounding"], e + ".rounding", "a radius between 0 and half the smallest edge");
    out.addRobotShape(model, link, poseFromCentreRpy(in, boxSpec, e), Shape::box(size, rounding));
  } else if (const YAML::Node sphereSpec = entry["sphere"]) {
    const std::string e = element + ".sphere";
    Transform pose;
    pose.translation = in.vector3(in.child(sphereSpec, "center", e), e + ".center");
    out.addRobotShape(model, link, pose, Shape::sphere(in.positive(in.child(sphereSpec, "radius", e), e + ".radius")));
  } else {
    const YAML::Node convexSpec = entry["convex"];
    const std::string e = element + ".convex";
    const YAML::Node points = in.child(convexSpec, "points", e);
    if (!points.IsSequence() || points.size() == 0) in.fail(points, e + ".points", "a list of [x, y, z] points");
    std::vector<Vector3> vertices;
    for (std::size_t i = 0; i < points.size(); ++i)
      vertices.push_back(in.vector3(points[i], e + ".points[" + std::to_string(i) + "]"));
    const double rounding = convexSpec["rounding"] ? in.number(convexSpec["rounding"], e + ".rounding") : 0.0;
    if (!(rounding >= 0.0)) in.fail(convexSpec["rounding"], e + ".rounding", "a non-negative radius");
    out.addRobotConvexHull(model, link, Transform(), std::move(vertices), rounding);
  }
}

void readLinkPairs(const Reader& in, const kinematics::Model& model, const YAML::Node& list,
                   const std::string& element, CollisionModel& out, bool include) {
  if (!list.IsSequence()) in.fail(list, element, "a list of [link, link] pairs");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string e = element + "[" + std::to_string(i) + "]";
    const YAML::Node pair = list[i];
    if (!pair.IsSequence() || pair.size() != 2) in.fail(pair, e, "a pair [link, link]");
    const std::string a = in.name(pair[0], e + "[0]"), b = in.name(pair[1], e + "[1]");
    for (int k = 0; k < 2; ++k)
      if (model.frameIndex(k == 0 ? a : b) == kinematics::kNoIndex)
        in.fail(pair[k], e + "[" + std::to_string(k) + "]", "a link of the URDF, not '" + (k == 0 ? a : b) + "'");
    if (include) out.includeSelfPair(model, a, b);
    else out.excludeSelfPair(model, a, b);
  }
}

CollisionModel read(const kinematics::Model& model, const YAML::Node& root, const Reader& in) {
  if (!root.IsMap()) in.fail(root, "document", "a map with a 'collision' list");
  CollisionModel out;
  const YAML::Node shapes = in.child(root, "collision", "document");
  if (!shapes.IsSequence()) in.fail(shapes, "collision", "a list of shapes");
  for (std::size_t i = 0; i < shapes.size(); ++i)
    readShape(in, model, shapes[i], "collision[" + std::to_string(i) + "]", out);
  if (const YAML::Node self = root["self_collision"]) {
    if (!self.IsMap()) in.fail(self, "self_collision", "a map");
    if (const YAML::Node adjacent = self["exclude_adjacent"]) {
      try {
        out.setExcludeAdjacent(adjacent.as<bool>());
      } catch (const YAML::Exception&) {
        in.fail(adjacent, "self_collision.exclude_adjacent", "true or false");
      }
    }
    if (self["exclude"]) readLinkPairs(in, model, self["exclude"], "self_collision.exclude", out, false);
    if (self["include"]) readLinkPairs(in, model, self["include"], "self_collision.include", out, true);
  }
  return out;
}

YAML::Node parse(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(source + ":" + std::to_string(e.mark.line + 1) + ":" +
                             std::to_string(e.mark.column + 1) + ": expected valid YAML: " + e.msg);
  }
}

}  // namespace

CollisionModel loadCollisionModelFromString(const kinematics::Model& model, const std::string& yaml,
                                            const std::string& sourceName) {
  const Reader in(sourceName);
  return read(model, parse(yaml, sourceName), in);
}

CollisionModel loadCollisionModel(const kinematics::Model& model, const std::string& sidecarPath) {
  std::ifstream file(sidecarPath);
  if (!file) throw std::runtime_error(sidecarPath + ": expected a readable sidecar file");
  std::stringstream text;
  text << file.rdbuf();
  return loadCollisionModelFromString(model, text.str(), sidecarPath);
}

}  // namespace stance::collision
