// The scene as the page reads it (viewer/web/src/scene.js documents the fields).
// Values are rounded to 0.01 mm and 1e-5 so that a 200-node plan stays well under a
// megabyte; nlohmann prints the shortest text that reads back to the rounded value.
#include <cmath>

#include <nlohmann/json.hpp>

#include "stance/formats/plan_file.hpp"
#include "stance/viewer/view_scene.hpp"

namespace stance::viewer {
namespace {

using Json = nlohmann::json;
using collision::CoreType;

double rounded(double value) { return std::round(value * 1e5) / 1e5; }

template <class Vector>
Json numbers(const Vector& v) {
  Json out = Json::array();
  for (Eigen::Index i = 0; i < v.size(); ++i) out.push_back(rounded(v[i]));
  return out;
}

// [x, y, z, qx, qy, qz, qw]
Json pose(const Transform& transform) {
  const Eigen::Quaterniond q = Eigen::Quaterniond(transform.rotation).normalized();
  Json out = numbers(transform.translation);
  for (const double c : q.coeffs()) out.push_back(rounded(c));
  return out;
}

Json shapeJson(const collision::RobotShape& robotShape) {
  const collision::Shape& shape = robotShape.shape;
  Json out{{"link", robotShape.link}, {"radius", rounded(shape.radius)}};
  switch (shape.core) {
    case CoreType::Point: out["core"] = "point"; break;
    case CoreType::Segment:
      out["core"] = "segment";
      out["half_length"] = rounded(shape.halfLength);
      break;
    case CoreType::Box:
      out["core"] = "box";
      out["half_extents"] = numbers(shape.halfExtents);
      break;
    case CoreType::Hull: {
      out["core"] = "hull";
      Json points = Json::array();
      for (const Vector3& v : shape.hull->vertices) points.push_back(numbers(v));
      out["points"] = std::move(points);
      break;
    }
    case CoreType::HalfSpace: out["core"] = "half_space"; break;
  }
  return out;
}

Json environmentJson(const formats::PlanFile& plan) {
  Json objects = Json::array();
  for (const formats::PlanFileObject& object : plan.objects) {
    objects.push_back({{"name", object.name}, {"kind", object.floor ? "floor" : "box"},
                       {"pose", pose(object.worldFromObject)}, {"size", numbers(object.size)}});
  }
  Json surfaces = Json::array();
  for (const formats::PlanFileSurface& surface : plan.surfaces) {
    Json polygon = Json::array();
    for (const Eigen::Vector2d& v : surface.polygon) polygon.push_back(numbers(v));
    surfaces.push_back({{"name", surface.name}, {"object", surface.object}, {"pose", pose(surface.worldFromSurface)},
                        {"polygon", polygon}});
  }
  return {{"objects", objects}, {"surfaces", surfaces}};
}

Json nodeJson(const ViewNode& node) {
  Json poses = Json::array();
  for (const Transform& t : node.worldFromShape) poses.push_back(pose(t));
  Json contacts = Json::array();
  for (const ViewContact& contact : node.contacts) {
    Json polygon = Json::array();
    for (const Vector3& v : contact.polygon) polygon.push_back(numbers(v));
    contacts.push_back({{"robot_surface", contact.robotSurface}, {"environment_surface", contact.environmentSurface},
                        {"created", contact.created}, {"polygon", polygon}, {"shapes", contact.shapes}});
  }
  Json support = Json::array();
  for (const Eigen::Vector2d& v : node.supportPolygon) support.push_back(numbers(v));
  Json tools = Json::array();
  for (const ToolAxis& tool : node.tools) {
    tools.push_back({{"name", tool.name}, {"origin", numbers(tool.origin)}, {"axis", numbers(tool.axis)}});
  }
  return {{"id", node.id},         {"potential", rounded(node.potential)}, {"poses", poses},
          {"com", numbers(node.centerOfMass)}, {"contacts", contacts},      {"support", support},
          {"support_height", rounded(node.supportHeight)}, {"tools", tools}};
}

}  // namespace

std::string viewSceneJson(const ViewScene& scene) {
  const formats::PlanFile& plan = *scene.plan;
  Json shapes = Json::array();
  for (const collision::RobotShape& shape : scene.collision->robotShapes()) shapes.push_back(shapeJson(shape));
  Json nodes = Json::array();
  for (const ViewNode& node : scene.nodes) nodes.push_back(nodeJson(node));
  Json motion = Json::array();
  for (const ViewFrame& frame : scene.motion) {
    Json poses = Json::array();
    for (const Transform& t : frame.worldFromShape) poses.push_back(pose(t));
    motion.push_back({{"t", rounded(frame.time)}, {"transition", frame.transition}, {"poses", poses},
                      {"com", numbers(frame.centerOfMass)}});
  }
  const Json document{{"format", "stance-view"},
                      {"version", 1},
                      {"scenario", plan.scenario},
                      {"robot", plan.robot},
                      {"body_fields", plan.bodyFields},
                      {"nodes_generated", plan.nodesGenerated},
                      {"seconds", rounded(plan.seconds)},
                      {"shapes", shapes},
                      {"environment", environmentJson(plan)},
                      {"nodes", nodes},
                      {"motion", motion}};
  // error_handler::replace: names come from files; invalid UTF-8 must not throw here.
  return document.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace stance::viewer
