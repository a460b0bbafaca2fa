#include "stance/planner/posture_check.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>

#include "stance/planner/detail/polygon.hpp"
#include "stance/collision/distance.hpp"
#include "stance/kinematics/kinematics.hpp"

namespace stance::planner {
namespace {

constexpr double kGravity = 9.81;

// Records a violation (NaN counts as the worst) and names the worst one seen; the
// name is built only then (`what` returns it), so a posture that holds costs no string.
template <class Name>
void raise(PostureViolations& v, double& field, double value, const Name& what) {
  if (std::isnan(value)) value = std::numeric_limits<double>::infinity();
  if (value > 0.0 && value > v.maximum()) {
    if constexpr (std::is_invocable_v<Name>) {
      v.worst = what();
    } else {
      v.worst = what;
    }
  }
  field = std::max(field, value);
}

}  // namespace

double PostureViolations::maximum() const {
  return std::max({contact, collision, equilibrium, friction, limits, tasks, torques});
}

Eigen::VectorXd staticTorques(const Scene& scene, const ContactSet& contacts,
                              const std::vector<std::vector<Vector3>>& vertexForces, const Eigen::VectorXd& q) {
  const Robot& robot = *scene.robot;
  const kinematics::Model& model = robot.model;
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, q);
  kinematics::centerOfMass(model, data);
  kinematics::Matrix3X jacobian(3, model.nv);
  kinematics::centerOfMassJacobian(model, data, jacobian);
  // g(q) = dV/dq, V = M g z_com.
  Eigen::VectorXd tau = (model.totalMass * kGravity) * jacobian.row(2).transpose();
  for (std::size_t i = 0; i < contacts.size() && i < vertexForces.size(); ++i) {
    const RobotSurface& rs = robot.surfaces[contacts[i].robotSurface];
    const Transform placed = kinematics::frameTransform(model, data, rs.frame);
    const Index body = model.frames[rs.frame].body;
    for (std::size_t k = 0; k < rs.polygon.size() && k < vertexForces[i].size(); ++k) {
      kinematics::pointJacobian(model, data, body, placed.act(Vector3(rs.polygon[k].x(), rs.polygon[k].y(), 0.0)),
                                jacobian);
      tau.noalias() -= jacobian.transpose() * vertexForces[i][k];
    }
  }
  return tau;
}

PostureViolations checkPosture(const PostureCheckInput& in) {
  PostureViolations v;
  const Scene& scene = *in.scene;
  const Robot& robot = *scene.robot;
  const kinematics::Model& model = robot.model;
  const Environment& environment = scene.environment;
  if (in.q.size() != model.nq || !in.q.allFinite()) {
    raise(v, v.limits, std::numeric_limits<double>::infinity(), "configuration size or non-finite value");
    return v;
  }
  kinematics::Data data(model);
  kinematics::forwardKinematics(model, data, in.q);
  const Vector3 com = kinematics::centerOfMass(model, data);

  // Joint limits and a unit root quaternion.
  for (Index b = 1; b < model.bodyCount(); ++b) {
    const Index qi = model.qIndex[b];
    const double excess = std::max(model.lowerLimit[qi] - in.q[qi], in.q[qi] - model.upperLimit[qi]);
    raise(v, v.limits, excess, [&] { return "limit of joint " + model.jointNames[b]; });
  }
  if (model.hasFreeFlyer()) {
    raise(v, v.limits, std::abs(in.q.segment<4>(3).norm() - 1.0), "root quaternion norm");
  }

  // Contacts: the surface frame as placed by forward kinematics.
  std::vector<int> touchingObject(model.bodyCount(), -1);
  std::vector<std::pair<Index, int>> touching;  // (body, environment object) in contact
  for (std::size_t i = 0; i < in.contacts.size(); ++i) {
    const Contact& c = in.contacts[i];
    const RobotSurface& rs = robot.surfaces[c.robotSurface];
    const EnvironmentSurface& es = environment.surfaces()[c.environmentSurface];
    const Transform placed = kinematics::frameTransform(model, data, rs.frame);
    const auto name = [&] { return "contact " + rs.name + " on " + es.name; };
    if (c.onlyAbove()) {
      for (const Vector2& vertex : rs.polygon) {
        const Vector3 local = es.worldFromSurface.actInverse(placed.act(Vector3(vertex.x(), vertex.y(), 0.0)));
        raise(v, v.contact, c.clearance - local.z(), [&] { return name() + ": vertex below its clearance"; });
      }
      touching.emplace_back(model.frames[rs.frame].body, es.object);
      continue;
    }
    raise(v, v.contact, (placed.rotation.col(2) + es.normal()).norm(),
          [&] { return name() + ": normals not opposed"; });
    for (const Vector2& vertex : rs.polygon) {
      const Vector3 world = placed.act(Vector3(vertex.x(), vertex.y(), 0.0));
      const Vector3 local = es.worldFromSurface.actInverse(world);
      raise(v, v.contact, std::abs(local.z() - c.clearance),
            [&] { return name() + (c.clearance > 0.0 ? ": vertex not at its clearance" : ": vertex off the plane"); });
      raise(v, v.contact, detail::signedDistanceToConvexPolygon(es.polygon, local.head<2>()),
            [&] { return name() + ": vertex outside the surface"; });
    }
    if (c.fixed) {
      raise(v, v.contact, (placed.translation - c.heldPlacement().translation).norm(),
            [&] { return name() + ": moved"; });
      raise(v, v.contact, kinematics::rotationLog(placed.rotation * c.worldFromRobotSurface.rotation.transpose()).norm(),
            [&] { return name() + ": turned"; });
    }
    touching.emplace_back(model.frames[rs.frame].body, es.object);
  }

  // Collisions: every pair of the model, no broadphase.
  const collision::CollisionModel& cm = scene.collision;
  const auto& shapes = cm.robotShapes();
  std::vector<Transform> world(shapes.size());
  for (std::size_t s = 0; s < shapes.size(); ++s) world[s] = data.worldFromBody[shapes[s].body] * shapes[s].bodyFromShape;
  for (const collision::CollisionPair& pair : cm.pairs()) {
    const collision::RobotShape& a = shapes[pair.shapeA];
    collision::DistanceResult result;
    double margin = in.settings->selfMargin;
    const std::string* nameB = nullptr;
    if (pair.environment) {
      const collision::EnvironmentShape& b = cm.environmentShapes()[pair.shapeB];
      bool resting = false;
      for (const auto& [body, object] : touching) {
        resting = resting || (body == a.body && scene.objectShape[object] == pair.shapeB);
      }
      if (resting) continue;
      collision::computeDistance(a.shape, world[pair.shapeA], b.shape, b.worldFromShape, result);
      margin = in.settings->environmentMargin;
      nameB = &b.name;
    } else {
      const collision::RobotShape& b = shapes[pair.shapeB];
      collision::computeDistance(a.shape, world[pair.shapeA], b.shape, world[pair.shapeB], result);
      nameB = &b.link;
    }
    raise(v, v.collision, margin - result.distance,
          [&] { return (pair.environment ? "collision " : "self-collision ") + a.link + " / " + *nameB; });
  }

  // Static equilibrium of gravity and the reported forces, forces inside their cones.
  const double weight = model.totalMass * kGravity;
  Vector3 force(0.0, 0.0, -weight), torque = Vector3::Zero();
  for (std::size_t i = 0; i < in.contacts.size() && i < in.vertexForces.size(); ++i) {
    const Contact& c = in.contacts[i];
    const RobotSurface& rs = robot.surfaces[c.robotSurface];
    const EnvironmentSurface& es = environment.surfaces()[c.environmentSurface];
    const Transform placed = kinematics::frameTransform(model, data, rs.frame);
    for (std::size_t k = 0; k < rs.polygon.size() && k < in.vertexForces[i].size(); ++k) {
      const Vector3& f = in.vertexForces[i][k];
      if (!c.loaded) {
        raise(v, v.friction, f.norm() / weight,
              [&] { return "contact " + rs.name + ": a force on an unloaded contact"; });
        continue;
      }
      const Vector3 point = placed.act(Vector3(rs.polygon[k].x(), rs.polygon[k].y(), 0.0));
      force += f;
      torque += (point - com).cross(f);
      const double normal = f.dot(es.normal());
      const double tangential = (f - normal * es.normal()).norm();
      const double friction = (1.0 - in.settings->frictionMargin) * es.friction;
      raise(v, v.friction, std::max(-normal, tangential - friction * normal) / weight,
            [&] { return "contact " + rs.name + ": force outside the friction cone (less the friction margin)"; });
    }
  }
  if (in.vertexForces.size() != in.contacts.size()) {
    raise(v, v.equilibrium, std::numeric_limits<double>::infinity(), "forces missing for some contacts");
  }
  raise(v, v.equilibrium, force.norm() / weight, "equilibrium: net force");
  raise(v, v.equilibrium, torque.norm() / weight, "equilibrium: net torque about the CoM");

  // Static joint torques within their bounds.
  if (in.settings->modelsTorques() && in.vertexForces.size() == in.contacts.size()) {
    const Eigen::VectorXd tau = staticTorques(scene, in.contacts, in.vertexForces, in.q);
    for (Index b = 1; b < model.bodyCount(); ++b) {
      const double bound = in.settings->torqueLimitScale * model.effortLimit[model.vIndex[b]];
      raise(v, v.torques, std::abs(tau[model.vIndex[b]]) / bound - 1.0,
            [&] { return "torque of joint " + model.jointNames[b]; });
    }
  }

  // Tasks, through their own definitions.
  std::vector<Vector3> points;
  for (const Contact& c : in.contacts) {
    const RobotSurface& rs = robot.surfaces[c.robotSurface];
    points.push_back(kinematics::frameTransform(model, data, rs.frame).act(Vector3(rs.centre.x(), rs.centre.y(), 0)));
  }
  kinematics::Matrix3X a(3, model.nv), b(3, model.nv), cc(3, model.nv);
  TaskContext context{&robot, &in.contacts, &points, &a, &b, &cc};
  for (const auto& task : in.tasks) {
    Eigen::VectorXd g(task->equalityCount()), h(task->inequalityCount());
    RowMatrix gr(task->equalityCount(), model.nv), hr(task->inequalityCount(), model.nv);
    task->evaluate(model, data, context, g, gr, h, hr);
    const auto name = [&] { return "task " + task->name(); };
    if (g.size()) raise(v, v.tasks, g.cwiseAbs().maxCoeff(), name);
    if (h.size()) raise(v, v.tasks, h.maxCoeff(), name);
  }
  return v;
}

}  // namespace stance::planner
