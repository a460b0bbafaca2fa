#pragma once
// KDL 1.5 (orocos_kdl) with kdl_parser, loading the same URDF.
//
// KDL has no floating base: the tree gets six virtual joints at its root (TransX,
// TransY, TransZ, then RotZ, RotY, RotX — ZYX Euler angles of the root quaternion,
// converted once per configuration outside the timing). kdl_parser drops the root
// link's inertia (KDL's tree root cannot carry one), so it goes on the last virtual
// segment, whose tip is the root link's frame. Fixed joints stay segments of their own
// (KDL does not merge them): the hrp2c tree has 6 + 43 segments, stance 31 bodies.
//
// KDL has whole-tree solvers for positions of one segment (TreeFkSolverPos_recursive,
// one root-to-segment walk per call) and for one segment's Jacobian
// (TreeJntToJacSolver); all-segment FK, all-joint Jacobians, the CoM and its Jacobian
// are written here with KDL's own primitives (Segment::pose, Joint::JointAxis/
// JointOrigin, Frame, Twist, RigidBodyInertia), in one flat pass each.
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <kdl/treejnttojacsolver.hpp>

#include <memory>
#include <string>
#include <vector>

#include "bench_setup.hpp"

namespace stance::bench {

class KdlPeer {
 public:
  explicit KdlPeer(const BenchSetup& setup);

  int jointCount() const { return static_cast<int>(tree_.getNrOfJoints()); }
  const KDL::JntArray& configuration(int k) const { return configurations_[k]; }
  // KDL joint index (column) of a stance joint, by name; -1 when absent.
  int jointIndexOf(const std::string& jointName) const;
  int segmentIndexOf(const std::string& segmentName) const;

  // World pose of every segment's tip (its link frame), one pass in DFS order.
  void forwardKinematics(const KDL::JntArray& q);
  const KDL::Frame& worldFromSegment(int segment) const { return worldFromSegment_[segment]; }
  // All joint Jacobian columns (6 x joints, twists at the world origin), after FK.
  void jointJacobians();
  const KDL::Jacobian& allJointJacobians() const { return jointJacobians_; }
  // KDL's own solver: Jacobian of a segment's tip (reference point at the tip, world
  // axes). It walks the path from the root itself, FK included.
  void segmentJacobian(const KDL::JntArray& q, const std::string& segment, KDL::Jacobian& out);
  // Whole-robot CoM, after FK; also keeps the subtree mass moments for the Jacobian.
  const KDL::Vector& centerOfMass();
  // 3 x joints CoM Jacobian (world axes), after centerOfMass(); O(n).
  void centerOfMassJacobian(Eigen::Ref<Eigen::Matrix3Xd> jacobian) const;

 private:
  struct FlatSegment {
    const KDL::Segment* segment;
    int parent;   // index in segments_, -1 for the first virtual segment (world)
    int joint;    // KDL q index, -1 for a fixed segment
  };
  struct JointInWorld {
    KDL::Vector axis;    // unit, world axes
    KDL::Vector origin;  // a point of the axis, world
    bool prismatic;
  };
  // The joint of segment i (which must have one) placed in the world, after FK.
  JointInWorld jointInWorld(int i) const;

  KDL::Tree tree_;
  std::unique_ptr<KDL::TreeJntToJacSolver> jacobianSolver_;
  std::vector<FlatSegment> segments_;
  std::vector<std::string> segmentNames_;
  std::vector<double> subtreeMass_;
  double totalMass_ = 0.0;
  std::vector<KDL::Frame> worldFromSegment_;
  std::vector<KDL::Vector> subtreeMassMoment_;
  KDL::Jacobian jointJacobians_;
  KDL::Vector centerOfMass_;
  std::vector<KDL::JntArray> configurations_;
};

}  // namespace stance::bench
