#pragma once
/// @file
/// The robot's collision model: shapes on bodies, environment objects, the pair list
/// and a broadphase, evaluated in one call into preallocated storage.
///
///   CollisionModel collision = formats::loadCollisionModel(model, "robots/hrp2c/hrp2c.stance.yaml");
///   collision.addBox("table", worldFromTable, {0.8, 1.2, 0.05});
///   collision.addPlane("floor", Transform());          // z <= 0 is solid
///   CollisionData cdata(collision, model);
///   forwardKinematics(model, data, q);
///   evaluateCollisions(collision, model, data, cdata);  // cdata.active*, cdata.jacobian
///
/// Pairs: every robot shape against every environment object, and robot shapes on
/// different bodies unless the bodies are parent and child (excludeAdjacent) or the
/// pair is excluded (sidecar `self_collision.exclude`, or excludeSelfPair()).
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "stance/collision/distance.hpp"
#include "stance/collision/distance_jacobian.hpp"
#include "stance/kinematics/model.hpp"

namespace stance::collision {

using kinematics::Index;

struct RobotShape {
  std::string link;        ///< URDF link (a kinematics frame) the shape was given in
  Index body = 0;          ///< kinematics body carrying it
  Transform bodyFromShape;
  Shape shape;
  double boundingRadius = 0.0;  ///< about bodyFromShape.act(shape.centre())
};

struct EnvironmentShape {
  std::string name;
  Transform worldFromShape;
  Shape shape;
  double boundingRadius = 0.0;
};

struct CollisionPair {
  int shapeA = 0;            ///< robot shape
  int shapeB = 0;            ///< robot shape, or environment shape when `environment`
  bool environment = false;
};

class CollisionModel {
 public:
  CollisionModel() = default;

  /// Robot shapes, placed in the frame of URDF link `link` (a frame of `model`);
  /// throw std::invalid_argument naming the link when the model has no such frame.
  int addRobotShape(const kinematics::Model& model, const std::string& link,
                    const Transform& linkFromShape, const Shape& shape);
  int addRobotConvexHull(const kinematics::Model& model, const std::string& link,
                         const Transform& linkFromShape, std::vector<Vector3> points,
                         double rounding = 0.0);

  /// Environment objects, fixed in the world. `size` is full edge lengths.
  int addBox(const std::string& name, const Transform& worldFromBox, const Vector3& size,
             double rounding = 0.0);
  int addSphere(const std::string& name, const Vector3& centre, double radius);
  int addCapsule(const std::string& name, const Vector3& endA, const Vector3& endB, double radius);
  /// Solid half-space below the plane z = 0 of worldFromPlane (normal = its z axis).
  int addPlane(const std::string& name, const Transform& worldFromPlane);
  int addConvexHull(const std::string& name, const Transform& worldFromHull,
                    std::vector<Vector3> points, double rounding = 0.0);

  /// Self-collision filters (by body; links merged into one body share it).
  void setExcludeAdjacent(bool exclude);
  void excludeSelfPair(const kinematics::Model& model, const std::string& linkA, const std::string& linkB);
  void includeSelfPair(const kinematics::Model& model, const std::string& linkA, const std::string& linkB);

  const std::vector<RobotShape>& robotShapes() const { return robot_; }
  const std::vector<EnvironmentShape>& environmentShapes() const { return environment_; }
  /// The candidate pairs, self pairs first; rebuilt when shapes or filters change.
  const std::vector<CollisionPair>& pairs() const;
  int environmentIndex(const std::string& name) const;  ///< -1 when absent

 private:
  bool selfPairAllowed(Index bodyA, Index bodyB) const;
  Index bodyOfLink(const kinematics::Model& model, const std::string& link, Transform* bodyFromLink) const;
  int addEnvironment(const std::string& name, const Transform& pose, const Shape& shape);

  std::vector<RobotShape> robot_;
  std::vector<EnvironmentShape> environment_;
  /// Immutable and shared, so that a copy of the model (a robot's shapes given to
  /// each scene) keeps its shapes' hull pointers valid.
  std::vector<std::shared_ptr<const ConvexHull>> hulls_;
  std::vector<Index> parentOfBody_;                 ///< copied from the kinematics model
  std::vector<std::pair<Index, Index>> excluded_;   ///< body pairs, ordered (min, max)
  std::vector<std::pair<Index, Index>> included_;   ///< overrides of the filters
  bool excludeAdjacent_ = true;
  mutable std::vector<CollisionPair> pairs_;
  mutable bool pairsValid_ = false;
};

struct CollisionOptions {
  /// Pairs farther apart than this are not reported (m). The broadphase keeps every
  /// pair whose lower bound (bounding balls; a robot shape's ball against a plane or
  /// an environment box itself) is closer than it, so none closer is ever dropped.
  double activationDistance = 0.1;
  bool computeJacobians = true;
  bool warmStart = true;
  DistanceOptions distance;
};

/// One pair as the broadphase sees it (built with CollisionData): how it is
/// bounded and the bounding radii that the distance of the centres must exceed.
struct BroadphasePair {
  enum Kind : unsigned char { SelfBalls, EnvironmentBalls, EnvironmentPlane, EnvironmentBox };
  Kind kind = SelfBalls;
  int shapeA = 0;        ///< robot shape
  int shapeB = 0;        ///< robot or environment shape
  double radii = 0.0;
};

/// Workspace and results of evaluateCollisions; sized once for a model pair.
struct CollisionData {
  CollisionData(const CollisionModel& collision, const kinematics::Model& model);

  std::vector<Transform> worldFromRobotShape;  ///< after evaluateCollisions
  std::vector<Vector3> robotBoundCentre;
  std::vector<DistanceCache> caches;           ///< per pair, for warm starts
  JointMotions jointMotions;                   ///< of the last evaluation with Jacobians
  /// Broadphase layout, per pair of CollisionModel::pairs(); the centres of the
  /// environment's bounding balls; the pairs that passed, in pair order.
  std::vector<BroadphasePair> broadphasePairs;
  std::vector<Vector3> environmentBoundCentre;
  std::vector<int> candidates;

  /// Results: the first activeCount entries are the reported pairs.
  int activeCount = 0;
  int broadphaseCount = 0;                     ///< pairs that reached the narrow phase
  std::vector<int> activePair;                 ///< index into CollisionModel::pairs()
  std::vector<DistanceResult> activeResult;
  /// Row k = d(activeResult[k].distance)/dv (1 x nv), row-major so rows are contiguous.
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jacobian;
};

/// Evaluates every pair closer than options.activationDistance: distances, witness
/// points, normals and (optionally) Jacobian rows. Needs forwardKinematics first.
/// Allocates nothing; returns the number of active pairs. Pairs whose query reports
/// a status other than Ok are still reported, with that status.
int evaluateCollisions(const CollisionModel& collision, const kinematics::Model& model,
                       const kinematics::Data& data, CollisionData& out,
                       const CollisionOptions& options = {});

}  // namespace stance::collision
