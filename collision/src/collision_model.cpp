#include "stance/collision/collision_model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "stance/collision/distance_jacobian.hpp"

namespace stance::collision {
namespace {

std::pair<Index, Index> ordered(Index a, Index b) { return {std::min(a, b), std::max(a, b)}; }

bool contains(const std::vector<std::pair<Index, Index>>& list, std::pair<Index, Index> p) {
  return std::find(list.begin(), list.end(), p) != list.end();
}

}  // namespace

Index CollisionModel::bodyOfLink(const kinematics::Model& model, const std::string& link,
                                 Transform* bodyFromLink) const {
  const Index frame = model.frameIndex(link);
  if (frame == kinematics::kNoIndex)
    throw std::invalid_argument("collision: the robot model has no link (frame) named '" + link + "'");
  if (bodyFromLink != nullptr) *bodyFromLink = model.frames[frame].bodyFromFrame;
  return model.frames[frame].body;
}

int CollisionModel::addRobotShape(const kinematics::Model& model, const std::string& link,
                                  const Transform& linkFromShape, const Shape& shape) {
  if (shape.core == CoreType::HalfSpace)
    throw std::invalid_argument("collision: a half-space cannot be a robot shape (link '" + link + "')");
  Transform bodyFromLink;
  RobotShape s;
  s.link = link;
  s.body = bodyOfLink(model, link, &bodyFromLink);
  s.bodyFromShape = bodyFromLink * linkFromShape;
  s.shape = shape;
  s.boundingRadius = shape.boundingRadius();
  parentOfBody_ = model.parent;
  robot_.push_back(s);
  pairsValid_ = false;
  return static_cast<int>(robot_.size()) - 1;
}

int CollisionModel::addRobotConvexHull(const kinematics::Model& model, const std::string& link,
                                       const Transform& linkFromShape, std::vector<Vector3> points,
                                       double rounding) {
  if (points.empty()) throw std::invalid_argument("collision: empty convex hull on link '" + link + "'");
  hulls_.push_back(std::make_unique<ConvexHull>(std::move(points)));
  return addRobotShape(model, link, linkFromShape, Shape::convex(*hulls_.back(), rounding));
}

int CollisionModel::addEnvironment(const std::string& name, const Transform& pose, const Shape& shape) {
  if (environmentIndex(name) >= 0)
    throw std::invalid_argument("collision: environment object '" + name + "' already exists");
  environment_.push_back({name, pose, shape, shape.boundingRadius()});
  pairsValid_ = false;
  return static_cast<int>(environment_.size()) - 1;
}

int CollisionModel::addBox(const std::string& name, const Transform& worldFromBox, const Vector3& size,
                           double rounding) {
  if (!(size.minCoeff() >= 0.0)) throw std::invalid_argument("collision: box '" + name + "' has a negative size");
  return addEnvironment(name, worldFromBox, Shape::box(size, rounding));
}

int CollisionModel::addSphere(const std::string& name, const Vector3& centre, double radius) {
  return addEnvironment(name, Transform(Matrix3::Identity(), centre), Shape::sphere(radius));
}

int CollisionModel::addCapsule(const std::string& name, const Vector3& endA, const Vector3& endB,
                               double radius) {
  double length = 0.0;
  const Transform pose = capsulePlacement(endA, endB, &length);
  return addEnvironment(name, pose, Shape::capsule(radius, length));
}

int CollisionModel::addPlane(const std::string& name, const Transform& worldFromPlane) {
  return addEnvironment(name, worldFromPlane, Shape::halfSpace());
}

int CollisionModel::addConvexHull(const std::string& name, const Transform& worldFromHull,
                                  std::vector<Vector3> points, double rounding) {
  if (points.empty()) throw std::invalid_argument("collision: empty convex hull '" + name + "'");
  hulls_.push_back(std::make_unique<ConvexHull>(std::move(points)));
  return addEnvironment(name, worldFromHull, Shape::convex(*hulls_.back(), rounding));
}

void CollisionModel::setExcludeAdjacent(bool exclude) {
  excludeAdjacent_ = exclude;
  pairsValid_ = false;
}

void CollisionModel::excludeSelfPair(const kinematics::Model& model, const std::string& linkA,
                                     const std::string& linkB) {
  const auto p = ordered(bodyOfLink(model, linkA, nullptr), bodyOfLink(model, linkB, nullptr));
  std::erase(included_, p);
  if (!contains(excluded_, p)) excluded_.push_back(p);
  pairsValid_ = false;
}

void CollisionModel::includeSelfPair(const kinematics::Model& model, const std::string& linkA,
                                     const std::string& linkB) {
  const auto p = ordered(bodyOfLink(model, linkA, nullptr), bodyOfLink(model, linkB, nullptr));
  std::erase(excluded_, p);
  if (!contains(included_, p)) included_.push_back(p);
  pairsValid_ = false;
}

bool CollisionModel::selfPairAllowed(Index bodyA, Index bodyB) const {
  if (bodyA == bodyB) return false;
  const auto p = ordered(bodyA, bodyB);
  if (contains(included_, p)) return true;
  if (contains(excluded_, p)) return false;
  const bool adjacent = parentOfBody_[p.second] == p.first;  // parents have smaller indices
  return !(excludeAdjacent_ && adjacent);
}

const std::vector<CollisionPair>& CollisionModel::pairs() const {
  if (pairsValid_) return pairs_;
  pairs_.clear();
  const int n = static_cast<int>(robot_.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (selfPairAllowed(robot_[i].body, robot_[j].body)) pairs_.push_back({i, j, false});
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < static_cast<int>(environment_.size()); ++k) pairs_.push_back({i, k, true});
  pairsValid_ = true;
  return pairs_;
}

int CollisionModel::environmentIndex(const std::string& name) const {
  for (int k = 0; k < static_cast<int>(environment_.size()); ++k)
    if (environment_[k].name == name) return k;
  return -1;
}

CollisionData::CollisionData(const CollisionModel& collision, const kinematics::Model& model)
    : worldFromRobotShape(collision.robotShapes().size()),
      robotBoundCentre(collision.robotShapes().size(), Vector3::Zero()),
      caches(collision.pairs().size()),
      jointMotions(JointMotions::Zero(6, model.nv)),
      activePair(collision.pairs().size(), 0),
      activeResult(collision.pairs().size()),
      jacobian(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(collision.pairs().size()), model.nv)) {}

namespace {

// Whether robot shape A (inside the ball of radius `radiusA` about `centreA`) may
// be within `activation` of environment shape B: the ball against B's core for
// planes and boxes (a table top's bounding sphere would let every link through),
// the two bounding balls otherwise. Squared distances: no square root per pair.
inline bool withinReach(double distance2, double reach) { return reach >= 0.0 && distance2 <= reach * reach; }

bool environmentMayBeNear(const Vector3& centreA, double radiusA, const EnvironmentShape& e, double activation) {
  const Transform& pose = e.worldFromShape;
  switch (e.shape.core) {
    case CoreType::HalfSpace: return pose.rotation.col(2).dot(centreA - pose.translation) - radiusA <= activation;
    case CoreType::Box: {
      const Vector3 local = pose.actInverse(centreA);
      const Vector3 outside = (local.cwiseAbs() - e.shape.halfExtents).cwiseMax(0.0);
      return withinReach(outside.squaredNorm(), activation + radiusA + e.shape.radius);
    }
    default:
      return withinReach((pose.act(e.shape.centre()) - centreA).squaredNorm(),
                         activation + radiusA + e.boundingRadius);
  }
}

}  // namespace

int evaluateCollisions(const CollisionModel& collision, const kinematics::Model& model,
                       const kinematics::Data& data, CollisionData& out, const CollisionOptions& options) {
  const std::vector<RobotShape>& robot = collision.robotShapes();
  const std::vector<EnvironmentShape>& env = collision.environmentShapes();
  const std::vector<CollisionPair>& pairs = collision.pairs();
  out.activeCount = 0;
  out.broadphaseCount = 0;
  if (out.caches.size() != pairs.size() || out.worldFromRobotShape.size() != robot.size() ||
      out.jacobian.cols() != model.nv || out.jointMotions.cols() != model.nv)
    return -1;  // workspace built for another model: rebuild CollisionData
  for (std::size_t i = 0; i < robot.size(); ++i) {
    out.worldFromRobotShape[i] = data.worldFromBody[robot[i].body] * robot[i].bodyFromShape;
    out.robotBoundCentre[i] = out.worldFromRobotShape[i].act(robot[i].shape.centre());
  }
  const double activation = options.activationDistance;
  bool motionsReady = false;  // joint motions are computed once, at the first active pair
  for (std::size_t p = 0; p < pairs.size(); ++p) {
    const CollisionPair& pair = pairs[p];
    const RobotShape& a = robot[pair.shapeA];
    const Vector3& centreA = out.robotBoundCentre[pair.shapeA];
    const Shape* shapeB;
    const Transform* poseB;
    Index bodyB = kinematics::kNoIndex;
    // Broadphase: the bounds never overestimate the distance, so a pair closer than
    // `activation` always passes.
    bool mayBeNear;
    if (pair.environment) {
      const EnvironmentShape& e = env[pair.shapeB];
      shapeB = &e.shape;
      poseB = &e.worldFromShape;
      mayBeNear = environmentMayBeNear(centreA, a.boundingRadius, e, activation);
    } else {
      const RobotShape& b = robot[pair.shapeB];
      shapeB = &b.shape;
      poseB = &out.worldFromRobotShape[pair.shapeB];
      bodyB = b.body;
      mayBeNear = withinReach((out.robotBoundCentre[pair.shapeB] - centreA).squaredNorm(),
                              activation + a.boundingRadius + b.boundingRadius);
    }
    if (!mayBeNear) continue;
    ++out.broadphaseCount;
    const int k = out.activeCount;
    DistanceResult& r = out.activeResult[k];
    computeDistance(a.shape, out.worldFromRobotShape[pair.shapeA], *shapeB, *poseB, r,
                    options.warmStart ? &out.caches[p] : nullptr, options.distance);
    if (!(r.distance <= activation)) continue;
    out.activePair[k] = static_cast<int>(p);
    if (options.computeJacobians) {
      if (!motionsReady) {
        computeJointMotions(model, data, out.jointMotions);
        motionsReady = true;
      }
      setDistanceJacobian(model, out.jointMotions, a.body, bodyB, r, out.jacobian.row(k));
    }
    ++out.activeCount;
  }
  return out.activeCount;
}

}  // namespace stance::collision
