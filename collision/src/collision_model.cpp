#include "stance/collision/collision_model.hpp"
#include "stance/kinematics/detail/argument_check.hpp"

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
  hulls_.push_back(std::make_shared<const ConvexHull>(std::move(points)));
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
  hulls_.push_back(std::make_shared<const ConvexHull>(std::move(points)));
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
      candidates(collision.pairs().size(), 0),
      activePair(collision.pairs().size(), 0),
      activeResult(collision.pairs().size()),
      jacobian(Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(collision.pairs().size()), model.nv)) {
  const auto& robot = collision.robotShapes();
  const auto& env = collision.environmentShapes();
  for (const EnvironmentShape& e : env) environmentBoundCentre.push_back(e.worldFromShape.act(e.shape.centre()));
  // Planes and boxes are bounded by themselves (a table top's bounding ball would
  // let every link through), everything else by its bounding ball.
  for (const CollisionPair& pair : collision.pairs()) {
    BroadphasePair b;
    b.shapeA = pair.shapeA;
    b.shapeB = pair.shapeB;
    b.radii = robot[pair.shapeA].boundingRadius;
    if (!pair.environment) {
      b.kind = BroadphasePair::SelfBalls;
      b.radii += robot[pair.shapeB].boundingRadius;
    } else if (env[pair.shapeB].shape.core == CoreType::HalfSpace) {
      b.kind = BroadphasePair::EnvironmentPlane;
    } else if (env[pair.shapeB].shape.core == CoreType::Box) {
      b.kind = BroadphasePair::EnvironmentBox;
      b.radii += env[pair.shapeB].shape.radius;
    } else {
      b.kind = BroadphasePair::EnvironmentBalls;
      b.radii += env[pair.shapeB].boundingRadius;
    }
    broadphasePairs.push_back(b);
  }
}

namespace {

// Squared distances against (activation + radii)^2: no square root per pair.
inline bool withinReach(double distance2, double reach) { return reach >= 0.0 && distance2 <= reach * reach; }

// Whether the pair may be closer than `activation`: lower bounds of the distance
// (ball against ball, ball against plane, ball against box), so a pair closer
// than `activation` always passes.
inline bool mayBeNear(const BroadphasePair& pair, const CollisionData& out,
                      const std::vector<EnvironmentShape>& env, double activation) {
  const Vector3& centreA = out.robotBoundCentre[pair.shapeA];
  const double reach = activation + pair.radii;
  switch (pair.kind) {
    case BroadphasePair::SelfBalls:
      return withinReach((out.robotBoundCentre[pair.shapeB] - centreA).squaredNorm(), reach);
    case BroadphasePair::EnvironmentBalls:
      return withinReach((out.environmentBoundCentre[pair.shapeB] - centreA).squaredNorm(), reach);
    case BroadphasePair::EnvironmentPlane: {
      const Transform& plane = env[pair.shapeB].worldFromShape;
      return plane.rotation.col(2).dot(centreA - plane.translation) <= reach;
    }
    case BroadphasePair::EnvironmentBox: {
      const EnvironmentShape& box = env[pair.shapeB];
      const Vector3 local = box.worldFromShape.actInverse(centreA);
      return withinReach((local.cwiseAbs() - box.shape.halfExtents).cwiseMax(0.0).squaredNorm(), reach);
    }
  }
  return true;
}

}  // namespace

int evaluateCollisions(const CollisionModel& collision, const kinematics::Model& model,
                       const kinematics::Data& data, CollisionData& out, const CollisionOptions& options) {
  const std::vector<RobotShape>& robot = collision.robotShapes();
  const std::vector<EnvironmentShape>& env = collision.environmentShapes();
  const std::vector<CollisionPair>& pairs = collision.pairs();
  kinematics::detail::checkData("evaluateCollisions", model, data);
  // `out` was made for this collision model and this robot (CollisionData's constructor).
  kinematics::detail::checkSize("evaluateCollisions", "out (pairs of its collision model)",
                                static_cast<long long>(out.broadphasePairs.size()), static_cast<long long>(pairs.size()));
  kinematics::detail::checkSize("evaluateCollisions", "out (robot shapes of its collision model)",
                                static_cast<long long>(out.worldFromRobotShape.size()),
                                static_cast<long long>(robot.size()));
  kinematics::detail::checkSize("evaluateCollisions", "out (velocity coordinates of its robot)", out.jacobian.cols(),
                                model.nv);
  kinematics::detail::checkSize("evaluateCollisions", "out (environment shapes of its collision model)",
                                static_cast<long long>(out.environmentBoundCentre.size()),
                                static_cast<long long>(env.size()));
  out.activeCount = 0;
  out.broadphaseCount = 0;
  if (out.broadphasePairs.size() != pairs.size() || out.worldFromRobotShape.size() != robot.size() ||
      out.environmentBoundCentre.size() != env.size() || out.jacobian.cols() != model.nv ||
      out.jointMotions.cols() != model.nv)
    return -1;  // workspace built for another model: rebuild CollisionData
  for (std::size_t i = 0; i < robot.size(); ++i) {
    out.worldFromRobotShape[i] = data.worldFromBody[robot[i].body] * robot[i].bodyFromShape;
    out.robotBoundCentre[i] = out.worldFromRobotShape[i].act(robot[i].shape.centre());
  }
  const double activation = options.activationDistance;
  int candidateCount = 0;
  for (int p = 0, n = static_cast<int>(pairs.size()); p < n; ++p)
    if (mayBeNear(out.broadphasePairs[p], out, env, activation)) out.candidates[candidateCount++] = p;
  out.broadphaseCount = candidateCount;

  bool motionsReady = false;  // joint motions are computed once, at the first active pair
  for (int c = 0; c < candidateCount; ++c) {
    const int p = out.candidates[c];
    const CollisionPair& pair = pairs[p];
    const RobotShape& a = robot[pair.shapeA];
    const Shape* shapeB;
    const Transform* poseB;
    Index bodyB = kinematics::kNoIndex;
    if (pair.environment) {
      shapeB = &env[pair.shapeB].shape;
      poseB = &env[pair.shapeB].worldFromShape;
    } else {
      const RobotShape& b = robot[pair.shapeB];
      shapeB = &b.shape;
      poseB = &out.worldFromRobotShape[pair.shapeB];
      bodyB = b.body;
    }
    const int k = out.activeCount;
    DistanceResult& r = out.activeResult[k];
    computeDistance(a.shape, out.worldFromRobotShape[pair.shapeA], *shapeB, *poseB, r,
                    options.warmStart ? &out.caches[p] : nullptr, options.distance);
    if (!(r.distance <= activation)) continue;
    out.activePair[k] = p;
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
