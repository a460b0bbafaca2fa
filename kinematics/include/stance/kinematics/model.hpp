#pragma once
/// @file
/// The robot model (immutable after construction) and its workspace (Data).
///
/// Configuration layout (q, size nq), for a model with a free-flyer root:
///   q[0..2]  root position in the world (m)
///   q[3..6]  root orientation, unit quaternion stored (x, y, z, w)
///   q[7..]   one coordinate per joint (rad or m), in body order
/// Tangent layout (v or dq, size nv):
///   v[0..2]  root linear velocity, world axes (m/s)
///   v[3..5]  root angular velocity, world axes (rad/s)
///   v[6..]   joint velocities, in body order
/// The free-flyer tangent is world-aligned and decoupled: integrate() moves the root
/// position by v[0..2] and rotates it by exp(v[3..5]) applied on the world side.
/// A fixed-base model has nq == nv == number of joints.
///
/// Bodies are numbered in depth-first order from the root (body 0), so a body's
/// parent always has a smaller index. Each non-root body is attached to its parent
/// by exactly one 1-DoF joint; fixed joints are merged into their parent body, and
/// the merged links stay reachable as frames.
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "stance/kinematics/spatial.hpp"

namespace stance::kinematics {

enum class RootJoint { FreeFlyer, Fixed };
enum class JointType { Revolute, Continuous, Prismatic };
/// Joint axis class, chosen at build time so forward kinematics can take the cheap
/// path for axes that are coordinate axes of the joint frame.
enum class AxisKind : std::uint8_t { X, Y, Z, General };

using Index = int;
inline constexpr Index kNoIndex = -1;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct Inertia {
  double mass = 0.0;
  Vector3 centerOfMass = Vector3::Zero();   ///< in the body frame
  Matrix3 rotational = Matrix3::Zero();     ///< about the centre of mass, body axes
};

/// A named frame rigidly attached to a body: link frames, contact surfaces, tools.
struct Frame {
  std::string name;
  Index body = 0;
  Transform bodyFromFrame;
};

struct JointLimits {
  double lower = -kInfinity;
  double upper = kInfinity;
  double velocity = kInfinity;
  double effort = kInfinity;
};

struct Model {
  RootJoint root = RootJoint::FreeFlyer;
  int nq = 0;  ///< configuration size
  int nv = 0;  ///< tangent size
  int rootNv = 0;  ///< 6 for a free-flyer, 0 for a fixed base

  /// Per body (index 0 is the root body; its joint entries are unused).
  std::vector<std::string> bodyNames;
  std::vector<std::string> jointNames;
  std::vector<Index> parent;
  std::vector<JointType> jointType;
  std::vector<AxisKind> axisKind;
  std::vector<Vector3> jointAxis;              ///< unit, in the body frame
  std::vector<Transform> parentFromJointFrame; ///< body frame at q = 0, in the parent frame
  std::vector<std::uint8_t> placementRotationIsIdentity;
  std::vector<Index> qIndex;                   ///< index of the joint coordinate in q
  std::vector<Index> vIndex;                   ///< index of the joint velocity in v
  std::vector<Inertia> inertia;                ///< merged fixed children included
  std::vector<double> subtreeMass;
  double totalMass = 0.0;

  /// Bodies on the path root -> body, excluding the root, in increasing order:
  /// supportBodies[supportOffset[b] .. supportOffset[b+1]).
  std::vector<Index> supportOffset;
  std::vector<Index> supportBodies;

  std::vector<Frame> frames;

  /// Limits per configuration coordinate (nq); the free-flyer's are +-inf for the
  /// position and [-1, 1] for the quaternion unless set by the user.
  Eigen::VectorXd lowerLimit;
  Eigen::VectorXd upperLimit;
  Eigen::VectorXd velocityLimit;  ///< per tangent coordinate (nv)
  Eigen::VectorXd effortLimit;    ///< per tangent coordinate (nv)

  int bodyCount() const { return static_cast<int>(parent.size()); }
  int jointCount() const { return bodyCount() - 1; }
  bool hasFreeFlyer() const { return root == RootJoint::FreeFlyer; }

  /// Index lookups; kNoIndex when absent.
  Index bodyIndex(std::string_view name) const;
  Index frameIndex(std::string_view name) const;
  Index jointIndex(std::string_view name) const;  ///< body index whose joint has this name
  /// Same lookups, throwing std::out_of_range naming the missing entry.
  Index bodyIndexOrThrow(std::string_view name) const;
  Index frameIndexOrThrow(std::string_view name) const;
  Index jointIndexOrThrow(std::string_view name) const;

  /// True when body `ancestor` lies on the path from the root to `body` (inclusive).
  bool isAncestor(Index ancestor, Index body) const;
};

/// Builds a Model body by body; the URDF loader and tests both use it.
class ModelBuilder {
 public:
  explicit ModelBuilder(RootJoint root, std::string rootBodyName, const Inertia& rootInertia = {});

  /// Adds a body attached to `parentBody` by a 1-DoF joint; returns its index.
  /// `axis` is given in the new body's frame; it is normalised (must not be zero).
  Index addBody(Index parentBody, std::string bodyName, std::string jointName, JointType type,
                const Vector3& axis, const Transform& parentFromJointFrame,
                const JointLimits& limits, const Inertia& inertia);
  /// Adds rigidly attached inertia (a merged fixed child link) to a body.
  void addInertia(Index body, const Transform& bodyFromLink, const Inertia& linkInertia);
  /// Adds a named frame on a body.
  void addFrame(std::string name, Index body, const Transform& bodyFromFrame);

  Model build() const;

 private:
  Model model_;
  std::vector<JointLimits> limits_;
};

/// The mutable workspace of the algorithms. Create it once per thread; no algorithm
/// allocates once it exists.
struct Data {
  explicit Data(const Model& model);

  std::vector<Transform> worldFromBody;  ///< after forwardKinematics
  /// Joint Jacobians (after computeJointJacobians): 6 x nv, column k is the spatial
  /// velocity [linear; angular] produced by unit velocity v[k], expressed in world
  /// axes and taken at the world origin (add angular x p to get a point's velocity).
  Eigen::Matrix<double, 6, Eigen::Dynamic> jointJacobians;

  /// Centre of mass (after centerOfMass): world position and, per body, the
  /// mass-weighted sum of world CoM positions over its subtree.
  Vector3 centerOfMass = Vector3::Zero();
  std::vector<Vector3> subtreeMassMoment;

  /// Scratch: sine and cosine of each joint coordinate (per body).
  Eigen::VectorXd jointSin;
  Eigen::VectorXd jointCos;
};

}  // namespace stance::kinematics
