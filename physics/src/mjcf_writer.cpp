// MJCF from stance's kinematic model, its collision shapes and the scene (see
// mujoco_model.hpp for the modelling choices).
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <Eigen/Eigenvalues>

#include "stance/physics/mujoco_model.hpp"
#include "stance/formats/markup.hpp"

namespace stance::physics {
namespace {

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string numbers(const Vector3& v) { return number(v.x()) + " " + number(v.y()) + " " + number(v.z()); }

// MJCF quaternions are (w, x, y, z).
std::string quaternion(const kinematics::Matrix3& rotation) {
  const Eigen::Quaterniond q(rotation);
  return number(q.w()) + " " + number(q.x()) + " " + number(q.y()) + " " + number(q.z());
}

std::string placement(const Transform& pose) {
  return "pos=\"" + numbers(pose.translation) + "\" quat=\"" + quaternion(pose.rotation) + "\"";
}

std::string robotGeomName(std::size_t shape) { return "robot_shape_" + std::to_string(shape); }

// Mass and inertia MuJoCo accepts: a moving body needs positive mass and a positive
// definite inertia (bodies that only carry frames get a negligible one).
std::string inertial(const kinematics::Inertia& inertia) {
  const double mass = std::max(inertia.mass, 1e-6);
  Eigen::Matrix3d rotational = 0.5 * (inertia.rotational + inertia.rotational.transpose());
  const double smallest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(rotational).eigenvalues().minCoeff();
  if (!(smallest > 1e-9)) rotational += Eigen::Matrix3d::Identity() * (1e-9 - std::min(smallest, 0.0));
  return "<inertial pos=\"" + numbers(inertia.centerOfMass) + "\" mass=\"" + number(mass) + "\" fullinertia=\"" +
         number(rotational(0, 0)) + " " + number(rotational(1, 1)) + " " + number(rotational(2, 2)) + " " +
         number(rotational(0, 1)) + " " + number(rotational(0, 2)) + " " + number(rotational(1, 2)) + "\"/>";
}

std::string robotGeom(const collision::RobotShape& shape, std::size_t index, std::string& assets) {
  const collision::Shape& s = shape.shape;
  const std::string head = "<geom name=\"" + robotGeomName(index) + "\" " + placement(shape.bodyFromShape) +
                           " contype=\"1\" conaffinity=\"0\" ";
  switch (s.core) {
    case collision::CoreType::Point:
      return head + "type=\"sphere\" size=\"" + number(s.radius) + "\"/>";
    case collision::CoreType::Segment:
      return head + "type=\"capsule\" size=\"" + number(s.radius) + " " + number(s.halfLength) + "\"/>";
    case collision::CoreType::Box:
      return head + "type=\"box\" size=\"" + numbers(s.halfExtents + Vector3::Constant(s.radius)) + "\"/>";
    case collision::CoreType::Hull: {
      const std::string mesh = "robot_hull_" + std::to_string(index);
      assets += "    <mesh name=\"" + mesh + "\" vertex=\"";
      for (const Vector3& v : s.hull->vertices) assets += numbers(v) + " ";
      assets += "\"/>\n";
      return head + "type=\"mesh\" mesh=\"" + mesh + "\"/>";
    }
    case collision::CoreType::HalfSpace: break;
  }
  throw std::runtime_error("MuJoCo model: robot shape on link " + shape.link + " is a half-space, which cannot move");
}

void writeBody(const kinematics::Model& model, const collision::CollisionModel& shapes,
               const std::vector<ContactPad>& pads, const ModelSettings& settings, Index body, int depth,
               std::string& out, std::string& assets, std::string& actuators) {
  const std::string indent(static_cast<std::size_t>(2 * depth + 4), ' ');
  const Transform placementInParent = body == 0 ? Transform{} : model.parentFromJointFrame[body];
  out += indent + "<body name=\"" + formats::escapeMarkup(model.bodyNames[body]) + "\" " + placement(placementInParent) +
         ">\n";
  if (body == 0) {
    if (model.hasFreeFlyer()) out += indent + "  <freejoint name=\"root\"/>\n";
  } else {
    const int v = model.vIndex[body];
    const bool prismatic = model.jointType[body] == kinematics::JointType::Prismatic;
    const double lower = model.lowerLimit[model.qIndex[body]], upper = model.upperLimit[model.qIndex[body]];
    const bool limited = std::isfinite(lower) && std::isfinite(upper);
    const double limit = model.effortLimit[v];
    const double effort = std::isfinite(limit) && limit > 0.0 ? limit : settings.defaultEffort;
    const std::string joint = formats::escapeMarkup(model.jointNames[body]);
    out += indent + "  <joint name=\"" + joint + "\" type=\"" +
           (prismatic ? "slide" : "hinge") + "\" axis=\"" + numbers(model.jointAxis[body]) + "\" armature=\"" +
           number(settings.armaturePerEffort * effort) + "\"" +
           (limited ? " limited=\"true\" range=\"" + number(lower) + " " + number(upper) + "\"" : "") + "/>\n";
    actuators += "    <motor name=\"" + joint + "\" joint=\"" + joint + "\" ctrllimited=\"true\" ctrlrange=\"" +
                 number(-effort) + " " + number(effort) + "\"/>\n";
  }
  out += indent + "  " + inertial(model.inertia[body]) + "\n";
  const auto& robotShapes = shapes.robotShapes();
  for (std::size_t s = 0; s < robotShapes.size(); ++s) {
    if (robotShapes[s].body == body) out += indent + "  " + robotGeom(robotShapes[s], s, assets) + "\n";
  }
  for (std::size_t p = 0; p < pads.size(); ++p) {
    if (pads[p].body != body) continue;
    const Vector3& h = pads[p].halfExtents;
    if (!(h.allFinite() && (h.array() > 0.0).all()))
      throw std::runtime_error("MuJoCo model: contact pad " + pads[p].name + ": expected positive half-extents");
    out += indent + "  <geom name=\"pad_" + std::to_string(p) + "\" " + placement(pads[p].bodyFromPad) +
           " contype=\"1\" conaffinity=\"0\" type=\"box\" size=\"" + numbers(h) + "\"/>\n";
  }
  for (Index child = body + 1; child < model.bodyCount(); ++child) {
    if (model.parent[child] == body) writeBody(model, shapes, pads, settings, child, depth + 1, out, assets, actuators);
  }
  out += indent + "</body>\n";
}

}  // namespace

void ModelSettings::validate() const {
  auto require = [](bool ok, const char* field, const char* expected) {
    if (!ok) throw std::invalid_argument(std::string("physics model settings: ") + field + ": expected " + expected);
  };
  require(std::isfinite(timestep) && timestep > 0.0 && timestep <= 0.01, "timestep", "a step in (0, 0.01] s");
  require(std::isfinite(contactTimeConstant) && contactTimeConstant >= 2.0 * timestep, "contact_time_constant",
          "at least twice the timestep");
  require(std::isfinite(armaturePerEffort) && armaturePerEffort >= 0.0, "armature_per_effort", "a value >= 0");
  require(std::isfinite(defaultEffort) && defaultEffort > 0.0, "default_effort", "a torque > 0");
}

std::string writeMjcf(const kinematics::Model& model, const collision::CollisionModel& robotShapes,
                      const std::vector<Obstacle>& obstacles, const std::vector<ContactPad>& pads,
                      const ModelSettings& settings) {
  settings.validate();
  std::string bodies, assets, actuators;
  writeBody(model, robotShapes, pads, settings, 0, 0, bodies, assets, actuators);

  std::string scene;
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    if (!(std::isfinite(o.friction) && o.friction >= 0.0))
      throw std::runtime_error("MuJoCo model: obstacle " + o.name + ": expected a friction coefficient >= 0");
    const std::string friction = number(o.friction) + " 0.005 0.0001";
    scene += "    <geom name=\"obstacle_" + std::to_string(i) + "\" " + placement(o.worldFromObject) +
             " contype=\"0\" conaffinity=\"1\" friction=\"" + friction + "\" ";
    if (o.floor) {
      scene += "type=\"plane\" size=\"0 0 1\"/>\n";
    } else {
      if (!(o.size.array() > 0.0).all() || !o.size.allFinite())
        throw std::runtime_error("MuJoCo model: obstacle " + o.name + ": expected a box of positive size");
      scene += "type=\"box\" size=\"" + numbers(0.5 * o.size) + "\"/>\n";
    }
  }

  // Self pairs: exactly the ones the collision model checks. Their friction is the
  // robot's own (skin on skin, taken as 0.5).
  std::string pairs;
  for (const collision::CollisionPair& pair : robotShapes.pairs()) {
    if (pair.environment) continue;
    pairs += "    <pair geom1=\"" + robotGeomName(static_cast<std::size_t>(pair.shapeA)) + "\" geom2=\"" +
             robotGeomName(static_cast<std::size_t>(pair.shapeB)) + "\" condim=\"3\" friction=\"0.5 0.5 0.005 0.0001 0.0001\"/>\n";
  }

  std::string xml = "<mujoco model=\"stance\">\n";
  xml += "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>\n";
  xml += "  <option timestep=\"" + number(settings.timestep) + "\" cone=\"elliptic\" integrator=\"Euler\"/>\n";
  xml += "  <size njmax=\"1500\" nconmax=\"300\"/>\n";
  // Robot geoms' friction is 0 so that MuJoCo's rule (the larger of the two geoms')
  // takes the scene's coefficient.
  xml += "  <default>\n    <geom condim=\"3\" friction=\"0 0.005 0.0001\" solref=\"" +
         number(settings.contactTimeConstant) + " 1\" solimp=\"0.95 0.99 0.001\"/>\n  </default>\n";
  if (!assets.empty()) xml += "  <asset>\n" + assets + "  </asset>\n";
  xml += "  <worldbody>\n" + scene + bodies + "  </worldbody>\n";
  if (!pairs.empty()) xml += "  <contact>\n" + pairs + "  </contact>\n";
  if (!actuators.empty()) xml += "  <actuator>\n" + actuators + "  </actuator>\n";
  xml += "</mujoco>\n";
  return xml;
}

}  // namespace stance::physics
