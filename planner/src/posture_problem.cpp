#include "posture_problem.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "stance/planner/detail/polygon.hpp"
#include "stereographic.hpp"

namespace stance::planner {
namespace {

constexpr double kGravity = 9.81;
// n_r . n_e <= kAwayFromPole keeps the alignment rows away from their pole n_r = +n_e.
constexpr double kAwayFromPole = 0.5;
// A self pair of two bodies held by fixed contacts this close to its margin at the
// start gets no row (see configure()): its distance cannot change.
constexpr double kFixedPairSlack = 1e-4;
// Softness of the box-corner soft minimum (m): at most tau log 8 = 4 mm conservative.
constexpr double kCornerSoftness = 0.002;

bool isHorizontalUp(const EnvironmentSurface& s) { return s.normal().z() > 1.0 - 1e-9; }

// Friction-pyramid generators inscribed in the cone of half-angle atan(scale mu).
std::vector<Vector3> pyramidGenerators(const EnvironmentSurface& s, int sides, bool verticalOnly, double scale) {
  const Matrix3& r = s.worldFromSurface.rotation;
  if (verticalOnly) return {r.col(2)};
  std::vector<Vector3> generators;
  const double inscribed = scale * s.friction * std::cos(std::numbers::pi / sides);
  for (int k = 0; k < sides; ++k) {
    const double angle = 2.0 * std::numbers::pi * k / sides;
    const Vector3 tangent = std::cos(angle) * r.col(0) + std::sin(angle) * r.col(1);
    generators.push_back((r.col(2) + inscribed * tangent).normalized());
  }
  return generators;
}

inline Vector3 onSurface(const Vector2& p) { return {p.x(), p.y(), 0.0}; }

}  // namespace

PostureProblem::PostureProblem(const Scene& scene, const PostureSettings& settings)
    : scene_(&scene),
      model_(&scene.robot->model),
      settings_(settings),
      nv_(scene.robot->model.nv),
      data_(scene.robot->model),
      reachData_(scene.robot->model),
      collisionData_(scene.collision, scene.robot->model),
      q_(scene.robot->model.nq),
      comJacobian_(3, nv_),
      scratchA_(3, nv_),
      scratchB_(3, nv_),
      scratchC_(3, nv_),
      criterionGradient_(nv_),
      torques_(scene.robot->model),
      tau_(nv_) {
  reachDistance_ = settings.reachDistance;
  // Inactive collision rows sit at margin - activation distance, which must be < 0.
  settings_.activationDistance =
      std::max(settings.activationDistance, 2.0 * std::max(settings.environmentMargin, settings.selfMargin));
  collisionOptions_.activationDistance = settings_.activationDistance;
  const auto& pairs = scene.collision.pairs();
  pairMargin_.resize(pairs.size());
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    pairMargin_[p] = pairs[p].environment ? settings.environmentMargin : settings.selfMargin;
  }
}

bool PostureProblem::configure(const PostureRequest& request, std::string& message) {
  const kinematics::Model& model = *model_;
  const Robot& robot = *scene_->robot;
  const Environment& environment = scene_->environment;
  if (request.start.size() != model.nq || !request.start.allFinite()) {
    message = "start posture must hold " + std::to_string(model.nq) + " finite numbers";
    return false;
  }
  if (request.reference.size() != 0 && (request.reference.size() != model.nq || !request.reference.allFinite())) {
    message = "reference posture must be empty or hold " + std::to_string(model.nq) + " finite numbers";
    return false;
  }
  // A solve depends on its request alone: no GJK warm start from an earlier request
  // (the planner reuses one generator per thread and needs the same plan on any
  // number of threads).
  for (collision::DistanceCache& cache : collisionData_.caches) cache.reset();
  firstValidTag_ = lastTag_ + 1;  // the row layout changes: forget what was written
  q0_ = request.start;
  kinematics::clampToLimits(model, q0_);
  referenceChart_.resize(nv_);
  kinematics::difference(model, q0_, request.reference.size() ? request.reference : q0_, referenceChart_);
  tasks_ = request.tasks;
  criterion_ = request.criterion;
  contactSet_ = request.contacts;

  // Stability model: the support polygon is exact when all supports are horizontal.
  bool allHorizontal = true;
  for (const Contact& c : request.contacts) {
    if (c.robotSurface < 0 || c.robotSurface >= static_cast<int>(robot.surfaces.size()) ||
        c.environmentSurface < 0 || c.environmentSurface >= static_cast<int>(environment.surfaces().size())) {
      message = "contact refers to a surface that does not exist";
      return false;
    }
    // Unloaded contacts carry no force: they do not decide the stability model.
    if (c.loaded) allHorizontal = allHorizontal && isHorizontalUp(environment.surfaces()[c.environmentSurface]);
    if (!(c.clearance >= 0.0) || !std::isfinite(c.clearance) || (c.clearance > 0.0 && c.loaded)) {
      message = "a contact's clearance must be finite, >= 0, and 0 unless the contact is unloaded";
      return false;
    }
  }
  for (std::size_t i = 0; i < request.contacts.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (request.contacts[i].robotSurface == request.contacts[j].robotSurface) {
        message = "robot surface '" + robot.surfaces[request.contacts[i].robotSurface].name + "' used twice";
        return false;
      }
    }
  }
  if (std::none_of(request.contacts.begin(), request.contacts.end(), [](const Contact& c) { return c.loaded; })) {
    message = "a posture needs at least one loaded contact to be statically stable";
    return false;
  }
  supportPolygon_ = settings_.stability == StabilityModel::SupportPolygon ||
                    (settings_.stability == StabilityModel::Automatic && allHorizontal);
  if (settings_.stability == StabilityModel::SupportPolygon && !allHorizontal) {
    message = "the support-polygon stability model needs horizontal contact surfaces";
    return false;
  }

  int equalities = 0, inequalities = 0;
  kinematics::forwardKinematics(model, data_, q0_);  // for what is within reach of the start
  const bool reachPosture = reachPosture_.size() == model.nq;
  if (reachPosture) kinematics::forwardKinematics(model, reachData_, reachPosture_);
  forceCount_ = 0;
  contacts_.resize(request.contacts.size());
  contactPoints_.resize(request.contacts.size());
  for (std::size_t i = 0; i < request.contacts.size(); ++i) {
    const Contact& c = request.contacts[i];
    ContactLayout& layout = contacts_[i];
    layout.robot = &robot.surfaces[c.robotSurface];
    layout.environment = &environment.surfaces()[c.environmentSurface];
    layout.surfaceFrame = layout.robot->frame;
    layout.body = model.frames[layout.robot->frame].body;
    layout.fixed = c.fixed;
    layout.onlyAbove = c.onlyAbove();
    layout.clearance = c.clearance;
    layout.target = c.heldPlacement();
    layout.generators.clear();
    if (c.loaded) {
      layout.generators = pyramidGenerators(*layout.environment, settings_.frictionPyramidSides, supportPolygon_,
                                            1.0 - settings_.frictionMargin);
    }
    const auto& vertices = layout.robot->polygon;
    layout.forcePoints = vertices;
    layout.vertexWeights.assign(vertices.size(), std::vector<double>(vertices.size(), 0.0));
    for (std::size_t k = 0; k < vertices.size(); ++k) layout.vertexWeights[k][k] = 1.0;
    if (supportPolygon_ && settings_.balanceMargin > 0.0) {
      // A polygon too small for the margin carries no force.
      layout.forcePoints = detail::insetConvexPolygon(vertices, settings_.balanceMargin);
      layout.vertexWeights.clear();
      for (const Vector2& p : layout.forcePoints) layout.vertexWeights.push_back(detail::convexWeights(vertices, p));
    }
    if (layout.generators.empty()) {
      layout.forcePoints.clear();
      layout.vertexWeights.clear();
    }
    layout.firstForce = nv_ + forceCount_;
    forceCount_ += static_cast<int>(layout.forcePoints.size() * layout.generators.size());
    // Edges of the environment polygon; one farther inside than the reach distance
    // from the robot surface at the start (the floor's) gets no rows.
    const auto& polygon = layout.environment->polygon;
    // How far inside the edge the robot surface's centre is, at the start (and at the
    // reach posture): the smaller.
    auto depthInside = [&](const Vector3& normal, const Vector3& point) {
      double depth = -normal.dot(kinematics::frameTransform(model, data_, layout.surfaceFrame)
                                     .act(onSurface(layout.robot->centre)) - point);
      if (reachPosture)
        depth = std::min(depth, -normal.dot(kinematics::frameTransform(model, reachData_, layout.surfaceFrame)
                                                .act(onSurface(layout.robot->centre)) - point));
      return depth;
    };
    layout.edgeNormals.clear();
    layout.edgePoints.clear();
    for (std::size_t k = 0; k < polygon.size(); ++k) {
      const Vector2 edge = polygon[(k + 1) % polygon.size()] - polygon[k];
      const Vector2 outward = Vector2(edge.y(), -edge.x()).normalized();
      const Vector3 normal = layout.environment->worldFromSurface.rotation * onSurface(outward);
      const Vector3 point = layout.environment->worldFromSurface.act(onSurface(polygon[k]));
      if (depthInside(normal, point) > reachDistance_) continue;
      layout.edgeNormals.push_back(normal);
      layout.edgePoints.push_back(point);
    }
    layout.equalityRow = equalities;
    layout.inequalityRow = inequalities;
    if (c.fixed) {
      equalities += 6;
    } else if (c.onlyAbove()) {
      inequalities += static_cast<int>(layout.robot->polygon.size());
    } else {
      equalities += 3;
      inequalities += 1 + static_cast<int>(layout.robot->polygon.size() * layout.edgeNormals.size());
    }
  }
  // Force sets: the contacts' forces once, or four times for the margin square.
  forcesPerSet_ = forceCount_;
  setShift_.assign(1, Vector3::Zero());
  if (settings_.balanceMargin > 0.0 && !supportPolygon_) {
    const double d = settings_.balanceMargin;
    setShift_ = {Vector3(d, d, 0.0), Vector3(-d, d, 0.0), Vector3(-d, -d, 0.0), Vector3(d, -d, 0.0)};
  }
  forceSets_ = static_cast<int>(setShift_.size());
  forceCount_ = forceSets_ * forcesPerSet_;
  equilibriumRow_ = equalities;
  equilibriumRows_ = supportPolygon_ ? 3 : 6;
  equalities += forceSets_ * equilibriumRows_;
  taskEqualityRow_.clear();
  taskInequalityRow_.clear();
  for (const auto& task : tasks_) {
    taskEqualityRow_.push_back(equalities);
    taskInequalityRow_.push_back(inequalities);
    equalities += task->equalityCount();
    inequalities += task->inequalityCount();
  }
  torqueBodies_.clear();
  torqueBound_.clear();
  torqueRow_ = inequalities;
  if (settings_.modelsTorques()) {
    for (Index b = 1; b < model.bodyCount(); ++b) {
      const double effort = model.effortLimit[model.vIndex[b]];
      if (!std::isfinite(effort) || !(effort > 0.0)) {
        message = "joint " + model.jointNames[b] + " has no effort limit (URDF <limit effort>), needed to bound its torque";
        return false;
      }
      torqueBodies_.push_back(b);
      torqueBound_.push_back(settings_.torqueLimitScale * effort);
      inequalities += 2;
    }
  }
  // Collision rows. A robot body resting on an environment object touches it by
  // design: those pairs are no constraints while the contact holds. Pairs farther
  // apart at the start than the reach distance get no row (the
  // re-check still measures every pair; see PostureGenerator::generate). Box-on-plane
  // pairs get one row per box corner instead of one.
  const auto& pairs = scene_->collision.pairs();
  const auto& robotShapes = scene_->collision.robotShapes();
  const auto& environmentShapes = scene_->collision.environmentShapes();
  // The distance of a pair at the start, or at the reach posture where that is less;
  // `worldFromB(data)` places the second shape.
  auto reachGap = [&](const collision::RobotShape& a, const collision::Shape& b, const auto& worldFromB) {
    double gap = sqp::kInfinity;
    for (const kinematics::Data* d : {&data_, reachPosture ? &reachData_ : nullptr}) {
      if (!d) continue;
      collision::DistanceResult distance;
      collision::computeDistance(a.shape, d->worldFromBody[a.body] * a.bodyFromShape, b, worldFromB(*d), distance);
      gap = std::min(gap, distance.distance);
    }
    return gap;
  };
  pairRow_.assign(pairs.size(), -1);
  cornerPairs_.clear();
  collisionRow_ = inequalities;
  // Bodies whose pose a fixed contact holds: a self pair of two of them has a distance
  // the equalities fix. Its row is redundant while the pair is clear of the margin, and
  // impossible to satisfy (no step may move it) when it sits at the margin, as two
  // feet set down side by side can: then it gets no row (the re-check still measures
  // it, against the margin).
  auto heldByAFixedContact = [&](Index body) {
    return std::any_of(contacts_.begin(), contacts_.end(),
                       [&](const ContactLayout& c) { return c.fixed && c.body == body; });
  };
  auto atTheMargin = [&](const collision::RobotShape& a, const collision::RobotShape& b, double margin) {
    collision::DistanceResult distance;
    collision::computeDistance(a.shape, data_.worldFromBody[a.body] * a.bodyFromShape, b.shape,
                               data_.worldFromBody[b.body] * b.bodyFromShape, distance);
    return distance.distance < margin + kFixedPairSlack;
  };
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const collision::CollisionPair& pair = pairs[p];
    const collision::RobotShape& a = robotShapes[pair.shapeA];
    if (!pair.environment && heldByAFixedContact(a.body) && heldByAFixedContact(robotShapes[pair.shapeB].body) &&
        atTheMargin(a, robotShapes[pair.shapeB], pairMargin_[p])) {
      continue;
    }
    if (!pair.environment && std::isfinite(reachDistance_)) {
      const collision::RobotShape& b = robotShapes[pair.shapeB];
      const auto placeB = [&](const kinematics::Data& d) { return d.worldFromBody[b.body] * b.bodyFromShape; };
      if (reachGap(a, b.shape, placeB) > reachDistance_) continue;
    }
    if (pair.environment) {
      bool resting = false;
      for (const ContactLayout& layout : contacts_) {
        resting = resting || (pair.shapeB == scene_->objectShape[layout.environment->object] && a.body == layout.body);
      }
      if (resting) continue;
      const collision::EnvironmentShape& b = environmentShapes[pair.shapeB];
      const auto placeB = [&](const kinematics::Data&) { return b.worldFromShape; };
      if (std::isfinite(reachDistance_) && reachGap(a, b.shape, placeB) > reachDistance_) continue;
      if (a.shape.core == collision::CoreType::Box && b.shape.core == collision::CoreType::HalfSpace) {
        cornerPairs_.push_back({static_cast<int>(p), 0});
        continue;
      }
    }
    pairRow_[p] = inequalities++;
  }
  collisionRows_ = inequalities - collisionRow_;
  for (WrittenRows& w : writtenRows_) w.rows.reserve(static_cast<std::size_t>(collisionRows_));
  cornerRow_ = inequalities;
  for (CornerPair& corner : cornerPairs_) {
    corner.firstRow = inequalities;
    inequalities += 1;
  }
  dimensions_ = {nv_ + forceCount_, equalities, inequalities};
  return true;
}

bool PostureProblem::forcesCanHoldTheWeight() const {
  if (supportPolygon_) return true;  // vertical forces on horizontal surfaces
  std::vector<Vector3> all;
  for (const ContactLayout& c : contacts_) all.insert(all.end(), c.generators.begin(), c.generators.end());
  // Caratheodory: +z is in the cone iff it is in the cone of at most three generators.
  const Vector3 up = Vector3::UnitZ();
  constexpr double kTolerance = 1e-9;
  const std::size_t m = all.size();
  for (std::size_t i = 0; i < m; ++i) {
    if (all[i].cross(up).norm() <= kTolerance && all[i].dot(up) > 0.0) return true;
    for (std::size_t j = i + 1; j < m; ++j) {
      const Vector3 normal = all[i].cross(all[j]);
      if (std::abs(normal.dot(up)) <= kTolerance && normal.norm() > kTolerance) {
        // +z in the plane of g_i and g_j: inside their angle?
        const Vector3 ni = normal.cross(all[i]), nj = all[j].cross(normal);  // inward normals of the angle's sides
        if (ni.dot(up) >= -kTolerance && nj.dot(up) >= -kTolerance) return true;
      }
      for (std::size_t k = j + 1; k < m; ++k) {
        Matrix3 g;
        g << all[i], all[j], all[k];
        const double det = g.determinant();
        if (std::abs(det) <= kTolerance) continue;
        const Vector3 weights = g.inverse() * up;
        if (weights.minCoeff() >= -kTolerance) return true;
      }
    }
  }
  return false;
}

void PostureProblem::bounds(Eigen::Ref<sqp::Vector> lower, Eigen::Ref<sqp::Vector> upper) const {
  const kinematics::Model& model = *model_;
  lower.setConstant(-sqp::kInfinity);
  upper.setConstant(sqp::kInfinity);
  if (model.hasFreeFlyer()) {
    lower.segment<3>(3).setConstant(-settings_.rootRotationBound);
    upper.segment<3>(3).setConstant(settings_.rootRotationBound);
  }
  for (Index b = 1; b < model.bodyCount(); ++b) {
    const Index qi = model.qIndex[b], vi = model.vIndex[b];
    lower[vi] = model.lowerLimit[qi] - q0_[qi];
    upper[vi] = model.upperLimit[qi] - q0_[qi];
  }
  lower.tail(forceCount_).setZero();
}

void PostureProblem::initialPoint(Eigen::Ref<Eigen::VectorXd> x) const {
  x.head(nv_).setZero();
  x.tail(forceCount_).setConstant(1.0 / std::max(forcesPerSet_, 1));  // each set carries the weight
}

void PostureProblem::configuration(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> q) const {
  kinematics::integrate(*model_, q0_, x.head(nv_), q);
}

void PostureProblem::vertexForces(const Eigen::Ref<const Eigen::VectorXd>& x,
                                  std::vector<std::vector<Vector3>>& out) const {
  const double weight = model_->totalMass * kGravity;
  out.resize(contacts_.size());
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const ContactLayout& c = contacts_[i];
    out[i].assign(c.robot->polygon.size(), Vector3::Zero());
    for (std::size_t k = 0; k < c.forcePoints.size(); ++k) {
      const Vector3 force = weight * meanPointForce(x, c, static_cast<int>(k));
      for (std::size_t v = 0; v < out[i].size(); ++v) out[i][v] += c.vertexWeights[k][v] * force;
    }
  }
}

Vector3 PostureProblem::meanPointForce(const Eigen::Ref<const sqp::Vector>& x, const ContactLayout& c,
                                       int vertex) const {
  Vector3 force = Vector3::Zero();
  const int first = c.firstForce + vertex * static_cast<int>(c.generators.size());
  for (int set = 0; set < forceSets_; ++set) {
    int var = first + set * forcesPerSet_;
    for (const Vector3& u : c.generators) force += x[var++] * u;
  }
  return force / forceSets_;
}

bool PostureProblem::evaluate(const Eigen::Ref<const sqp::Vector>& x, bool derivatives, sqp::Evaluation& out) {
  const kinematics::Model& model = *model_;
  configuration(x, q_);
  kinematics::forwardKinematics(model, data_, q_);
  kinematics::centerOfMass(model, data_);
  if (derivatives) {
    kinematics::centerOfMassJacobian(model, data_, comJacobian_);
    // Collision and corner rows clear their own block (most of the matrix).
    out.equalityJacobian.setZero();
    out.inequalityJacobian.topRows(collisionRow_).setZero();
  }
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const ContactLayout& c = contacts_[i];
    contactPoints_[i] = kinematics::frameTransform(model, data_, c.surfaceFrame).act(onSurface(c.robot->centre));
    addContactRows(c, derivatives, out);
  }
  for (int set = 0; set < forceSets_; ++set) addEquilibriumRows(x, set, derivatives, out);
  addTorqueRows(x, derivatives, out);
  TaskContext context{scene_->robot, &contactSet_, &contactPoints_, &scratchA_, &scratchB_, &scratchC_};
  for (std::size_t t = 0; t < tasks_.size(); ++t) {
    const Task& task = *tasks_[t];
    const int e = taskEqualityRow_[t], i = taskInequalityRow_[t];
    task.evaluate(model, data_, context, out.equalities.segment(e, task.equalityCount()),
                  out.equalityJacobian.block(e, 0, task.equalityCount(), nv_),
                  out.inequalities.segment(i, task.inequalityCount()),
                  out.inequalityJacobian.block(i, 0, task.inequalityCount(), nv_));
  }
  addCollisionRows(derivatives, out);
  addObjective(x, derivatives, out);
  return true;
}

void PostureProblem::addContactRows(const ContactLayout& c, bool derivatives, sqp::Evaluation& out) {
  const kinematics::Model& model = *model_;
  const Transform surface = kinematics::frameTransform(model, data_, c.surfaceFrame);
  const Vector3 normal = surface.rotation.col(2);
  auto eqRow = [&](int r) { return out.equalityJacobian.row(r).head(nv_); };
  auto inRow = [&](int r) { return out.inequalityJacobian.row(r).head(nv_); };
  const int e = c.equalityRow;
  if (c.fixed) {
    // Position and orientation of the surface frame held at the stored placement.
    const Vector3 position = surface.translation - c.target.translation;
    const Vector3 rotation = kinematics::rotationLog(surface.rotation * c.target.rotation.transpose());
    out.equalities.segment<3>(e) = position;
    out.equalities.segment<3>(e + 3) = rotation;
    if (derivatives) {
      const Matrix3 inverse = kinematics::rotationLeftJacobianInverse(rotation);
      for (int i = 0; i < 3; ++i) {
        kinematics::addPointJacobianProjection(model, data_, c.body, surface.translation, Vector3::Unit(i), 1.0,
                                               eqRow(e + i));
        kinematics::addAngularJacobianProjection(model, data_, c.body, inverse.row(i).transpose(), 1.0,
                                                 eqRow(e + 3 + i));
      }
    }
    return;
  }
  const Transform& env = c.environment->worldFromSurface;
  const Vector3 envNormal = env.rotation.col(2);
  if (c.onlyAbove) {
    // clearance - n_e . (p_k - o_e) <= 0 for every robot vertex p_k.
    int r = c.inequalityRow;
    for (const Vector2& vertex : c.robot->polygon) {
      const Vector3 point = surface.act(onSurface(vertex));
      out.inequalities[r] = c.clearance - envNormal.dot(point - env.translation);
      if (derivatives) kinematics::addPointJacobianProjection(model, data_, c.body, point, envNormal, -1.0, inRow(r));
      ++r;
    }
    return;
  }
  // Free contact: normals opposed (stereographic.hpp: from the pole +n_e), the
  // reference point on the plane, every robot vertex inside the surface polygon.
  const Vector3 centre = surface.act(onSurface(c.robot->centre));
  const double along = normal.dot(envNormal);
  for (int k = 0; k < 2; ++k) {
    const detail::StereographicRow row = detail::stereographicRow(normal, envNormal, env.rotation.col(k));
    out.equalities[e + k] = row.value;
    if (derivatives) kinematics::addAngularJacobianProjection(model, data_, c.body, row.angular, 1.0, eqRow(e + k));
  }
  out.equalities[e + 2] = envNormal.dot(centre - env.translation);
  if (derivatives) kinematics::addPointJacobianProjection(model, data_, c.body, centre, envNormal, 1.0, eqRow(e + 2));

  int r = c.inequalityRow;
  out.inequalities[r] = along - kAwayFromPole;
  if (derivatives) kinematics::addAngularJacobianProjection(model, data_, c.body, normal.cross(envNormal), 1.0, inRow(r));
  ++r;
  for (const Vector2& vertex : c.robot->polygon) {
    const Vector3 point = surface.act(onSurface(vertex));
    for (std::size_t j = 0; j < c.edgeNormals.size(); ++j, ++r) {
      out.inequalities[r] = c.edgeNormals[j].dot(point - c.edgePoints[j]) + settings_.contactInset;
      if (derivatives) {
        kinematics::addPointJacobianProjection(model, data_, c.body, point, c.edgeNormals[j], 1.0, inRow(r));
      }
    }
  }
}

void PostureProblem::addEquilibriumRows(const Eigen::Ref<const sqp::Vector>& x, int set, bool derivatives,
                                        sqp::Evaluation& out) {
  // Static equilibrium in units of the weight W: sum f = e_z and
  // sum (p - c) x f = 0 about the centre of mass c (gravity has no moment there),
  // with c moved by the set's shift.
  const kinematics::Model& model = *model_;
  const Vector3 com = data_.centerOfMass + setShift_[set];
  Vector3 force = Vector3::Zero(), torque = Vector3::Zero();
  const int e = equilibriumRow_ + set * equilibriumRows_;
  // Rows used: all six, or (F_z, tau_x, tau_y) for vertical forces.
  auto forceRow = [&](int axis) { return supportPolygon_ ? (axis == 2 ? e : -1) : e + axis; };
  auto torqueRow = [&](int axis) { return supportPolygon_ ? (axis < 2 ? e + 1 + axis : -1) : e + 3 + axis; };
  for (const ContactLayout& c : contacts_) {
    const Transform surface = kinematics::frameTransform(model, data_, c.surfaceFrame);
    int var = c.firstForce + set * forcesPerSet_;
    for (const Vector2& vertex : c.forcePoints) {
      const Vector3 point = surface.act(onSurface(vertex));
      const Vector3 arm = point - com;
      Vector3 vertexForce = Vector3::Zero();
      for (const Vector3& u : c.generators) {
        const double lambda = x[var];
        vertexForce += lambda * u;
        if (derivatives) {
          const Vector3 moment = arm.cross(u);
          for (int a = 0; a < 3; ++a) {
            if (const int row = forceRow(a); row >= 0) out.equalityJacobian(row, var) = u[a];
            if (const int row = torqueRow(a); row >= 0) out.equalityJacobian(row, var) = moment[a];
          }
        }
        ++var;
      }
      force += vertexForce;
      torque += arm.cross(vertexForce);
      if (derivatives) {
        // d((p - c) x f) = -f x dp + f x dc: the dp part here, the dc part below.
        for (int a = 0; a < 2 + !supportPolygon_; ++a) {
          const int row = torqueRow(a);
          kinematics::addPointJacobianProjection(model, data_, c.body, point, vertexForce.cross(Vector3::Unit(a)),
                                                 1.0, out.equalityJacobian.row(row).head(nv_));
        }
      }
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (const int row = forceRow(a); row >= 0) out.equalities[row] = force[a] - (a == 2 ? 1.0 : 0.0);
    if (const int row = torqueRow(a); row >= 0) {
      out.equalities[row] = torque[a];
      if (derivatives) {
        // (F x dc)_a = (e_a x F)' J_c dq
        out.equalityJacobian.row(row).head(nv_).noalias() += Vector3::Unit(a).cross(force).transpose() * comJacobian_;
      }
    }
  }
}

void PostureProblem::addTorqueRows(const Eigen::Ref<const sqp::Vector>& x, bool derivatives, sqp::Evaluation& out) {
  // tau = g(q) - sum J' f with the sets' mean forces (newtons: W times the variables'
  // units), bounded on both sides; the rows are scaled by the bound.
  if (torqueBodies_.empty()) return;
  const kinematics::Model& model = *model_;
  const double weight = model.totalMass * kGravity;
  kinematics::computeJointJacobians(model, data_);
  torques_.reset(model, data_, Vector3(0.0, 0.0, -kGravity));
  for (const ContactLayout& c : contacts_) {
    const Transform surface = kinematics::frameTransform(model, data_, c.surfaceFrame);
    for (std::size_t k = 0; k < c.forcePoints.size(); ++k) {
      torques_.addForce(c.body, surface.act(onSurface(c.forcePoints[k])),
                        weight * meanPointForce(x, c, static_cast<int>(k)));
    }
  }
  torques_.torques(model, data_, tau_);
  for (std::size_t j = 0; j < torqueBodies_.size(); ++j) {
    const int row = torqueRow_ + 2 * static_cast<int>(j);
    const double tau = tau_[model.vIndex[torqueBodies_[j]]] / torqueBound_[j];
    out.inequalities[row] = tau - 1.0;
    out.inequalities[row + 1] = -tau - 1.0;
    if (!derivatives) continue;
    const double scale = 1.0 / torqueBound_[j];
    torques_.addJointTorqueGradient(model, data_, torqueBodies_[j], scale, out.inequalityJacobian.row(row).head(nv_));
    out.inequalityJacobian.row(row + 1).head(nv_) = -out.inequalityJacobian.row(row).head(nv_);
  }
  if (!derivatives) return;
  // Force columns: a vertex's force acts on the joints from its body to the root.
  const double perSet = weight / forceSets_;
  for (const ContactLayout& c : contacts_) {
    const Transform surface = kinematics::frameTransform(model, data_, c.surfaceFrame);
    for (std::size_t k = 0; k < c.forcePoints.size(); ++k) {
      const Vector3 point = surface.act(onSurface(c.forcePoints[k]));
      const int first = c.firstForce + static_cast<int>(k * c.generators.size());
      for (Index a = model.supportOffset[c.body]; a < model.supportOffset[c.body + 1]; ++a) {
        const Index body = model.supportBodies[a];
        const auto it = std::lower_bound(torqueBodies_.begin(), torqueBodies_.end(), body);
        if (it == torqueBodies_.end() || *it != body) continue;
        const auto j = static_cast<int>(it - torqueBodies_.begin());
        const int row = torqueRow_ + 2 * j;
        const Vector3 gradient = (perSet / torqueBound_[j]) * torques_.forceGradient(model, data_, body, c.body, point);
        for (std::size_t g = 0; g < c.generators.size(); ++g) {
          const double value = gradient.dot(c.generators[g]);
          for (int set = 0; set < forceSets_; ++set) {
            const int var = first + static_cast<int>(g) + set * forcesPerSet_;
            out.inequalityJacobian(row, var) = value;
            out.inequalityJacobian(row + 1, var) = -value;
          }
        }
      }
    }
  }
}

void PostureProblem::addCollisionRows(bool derivatives, sqp::Evaluation& out) {
  const kinematics::Model& model = *model_;
  const double far = settings_.activationDistance;
  // Inactive pairs sit at margin - activation distance: the value is continuous when
  // a pair enters the activation distance, and far from binding. Only these rows'
  // Jacobian block is cleared, not the whole inequality Jacobian.
  const auto& pairs = scene_->collision.pairs();
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    if (pairRow_[p] >= 0) out.inequalities[pairRow_[p]] = pairMargin_[p] - far;
  }
  WrittenRows* written = nullptr;
  if (derivatives) {
    const WrittenRows& before = writtenRows_[out.problemTag % writtenRows_.size()];
    if (out.problemTag >= firstValidTag_ && before.tag == out.problemTag) {
      for (const int row : before.rows) out.inequalityJacobian.row(row).head(nv_).setZero();
    } else {
      out.inequalityJacobian.middleRows(collisionRow_, collisionRows_).setZero();
    }
    out.problemTag = ++lastTag_;
    written = &writtenRows_[out.problemTag % writtenRows_.size()];
    written->tag = out.problemTag;
    written->rows.clear();
  }
  if (!collisionsEnabled_) {
    out.inequalities.segment(cornerRow_, static_cast<int>(cornerPairs_.size())).setConstant(-1.0);
    if (derivatives) out.inequalityJacobian.middleRows(cornerRow_, cornerPairs_.size()).setZero();
    return;
  }
  collisionOptions_.computeJacobians = derivatives;
  collision::evaluateCollisions(scene_->collision, model, data_, collisionData_, collisionOptions_);
  for (int k = 0; k < collisionData_.activeCount; ++k) {
    const int p = collisionData_.activePair[k];
    const int row = pairRow_[p];
    if (row < 0) continue;
    const double distance = collisionData_.activeResult[k].distance;
    if (distance >= far) continue;
    out.inequalities[row] = pairMargin_[p] - distance;
    if (derivatives) {
      out.inequalityJacobian.row(row).head(nv_) = -collisionData_.jacobian.row(k);
      written->rows.push_back(row);
    }
  }
  addCornerRows(derivatives, out);
}

void PostureProblem::addCornerRows(bool derivatives, sqp::Evaluation& out) {
  // One row per box over a plane: the margin minus a soft minimum of the corners'
  // heights, d = h_min - tau log sum exp(-(h_c - h_min) / tau) <= min_c h_c, so the
  // row is conservative by at most tau log 8. The exact minimum's gradient jumps where
  // a face is parallel to the plane, and one row per corner makes the four corners
  // of a face lying at the margin linearly dependent (degenerate QPs, stalls).
  const kinematics::Model& model = *model_;
  const auto& pairs = scene_->collision.pairs();
  const auto& robotShapes = scene_->collision.robotShapes();
  const auto& environmentShapes = scene_->collision.environmentShapes();
  const double far = settings_.activationDistance;
  const double tau = kCornerSoftness;
  for (const CornerPair& corner : cornerPairs_) {
    const collision::RobotShape& box = robotShapes[pairs[corner.pair].shapeA];
    const collision::EnvironmentShape& plane = environmentShapes[pairs[corner.pair].shapeB];
    const Transform world = data_.worldFromBody[box.body] * box.bodyFromShape;
    const Vector3 normal = plane.worldFromShape.rotation.col(2);
    const Vector3& half = box.shape.halfExtents;
    const double offset = box.shape.radius + plane.shape.radius;
    Vector3 points[8];
    double heights[8];
    double lowest = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 8; ++c) {
      const Vector3 local((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(), (c & 4) ? half.z() : -half.z());
      points[c] = world.act(local);
      heights[c] = normal.dot(points[c] - plane.worldFromShape.translation) - offset;
      lowest = std::min(lowest, heights[c]);
    }
    double sum = 0.0;
    Vector3 weightedPoint = Vector3::Zero();
    for (int c = 0; c < 8; ++c) {
      const double w = std::exp(-(heights[c] - lowest) / tau);
      sum += w;
      weightedPoint += w * points[c];
    }
    const double height = lowest - tau * std::log(sum);
    const int row = corner.firstRow;
    out.inequalities[row] = pairMargin_[corner.pair] - std::min(height, far);
    if (derivatives) {
      out.inequalityJacobian.row(row).setZero();
      // d height = sum_c (w_c / sum) n.dp_c = n.J(sum_c w_c p_c / sum): the point
      // Jacobian of one body is affine in the point.
      if (height < far) {
        kinematics::addPointJacobianProjection(model, data_, box.body, weightedPoint / sum, normal, -1.0,
                                               out.inequalityJacobian.row(row).head(nv_));
      }
    }
  }
}

void PostureProblem::addObjective(const Eigen::Ref<const sqp::Vector>& x, bool derivatives, sqp::Evaluation& out) {
  const kinematics::Model& model = *model_;
  double value = 0.0;
  if (derivatives) out.objectiveGradient.setZero();
  if (criterion_) {
    criterionGradient_.setZero();
    value += criterion_->evaluate(model, data_, q_, criterionGradient_);
    if (derivatives) out.objectiveGradient.head(nv_) = criterionGradient_.transpose();
  }
  // Tangent-layout rows become chart rows: root-rotation columns times J_left.
  if (derivatives && model.hasFreeFlyer()) {
    const Matrix3 left = kinematics::rotationLeftJacobian(x.segment<3>(3));
    out.objectiveGradient.segment<3>(3) = (out.objectiveGradient.segment<3>(3).transpose() * left).transpose();
    // Row by row through a fixed-size temporary: no heap allocation per evaluation.
    for (sqp::RowMatrix* jacobian : {&out.equalityJacobian, &out.inequalityJacobian}) {
      for (Eigen::Index i = 0; i < jacobian->rows(); ++i) {
        const Eigen::RowVector3d row = jacobian->row(i).segment<3>(3) * left;
        jacobian->row(i).segment<3>(3) = row;
      }
    }
  }
  const auto chart = x.head(nv_);
  const double w = settings_.referenceWeight;
  value += 0.5 * w * (chart - referenceChart_).squaredNorm();
  const auto forces = x.tail(forceCount_);
  const double regularization = forceRegularization();
  value += 0.5 * regularization * forces.squaredNorm();
  if (derivatives) {
    out.objectiveGradient.head(nv_) += w * (chart - referenceChart_);
    out.objectiveGradient.tail(forceCount_) += regularization * forces;
  }
  out.objective = value;
}

bool PostureProblem::knownCurvature(Eigen::Ref<sqp::Vector> diagonal) const {
  if (forceCount_ == 0 || !(settings_.forceRegularization > 0.0)) return false;
  diagonal.setZero();
  diagonal.tail(forceCount_).setConstant(forceRegularization());
  return true;
}

double PostureProblem::criterion(const Eigen::Ref<const Eigen::VectorXd>& x) {
  sqp::Evaluation scratch;
  scratch.resize(dimensions_);
  evaluate(x, false, scratch);
  return scratch.objective - 0.5 * forceRegularization() * x.tail(forceCount_).squaredNorm();
}

}  // namespace stance::planner
