#include "kdl_peer.hpp"

#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace stance::bench {
namespace {

const char* const kVirtualJoints[] = {"ff_x", "ff_y", "ff_z", "ff_rz", "ff_ry", "ff_rx"};

// The root link's inertia, which kdl_parser leaves out, read through urdfdom.
KDL::RigidBodyInertia rootInertia(const std::string& xml, const std::string& path) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(xml);
  if (!model) throw std::runtime_error(path + ": urdfdom cannot parse it");
  const urdf::InertialSharedPtr inertial = model->getRoot()->inertial;
  if (!inertial) return KDL::RigidBodyInertia::Zero();
  const urdf::Pose& origin = inertial->origin;
  double x, y, z, w;
  origin.rotation.getQuaternion(x, y, z, w);
  const KDL::Frame bodyFromInertial(KDL::Rotation::Quaternion(x, y, z, w),
                                    KDL::Vector(origin.position.x, origin.position.y, origin.position.z));
  const KDL::RotationalInertia rotational(inertial->ixx, inertial->iyy, inertial->izz, inertial->ixy,
                                          inertial->ixz, inertial->iyz);
  return bodyFromInertial * KDL::RigidBodyInertia(inertial->mass, KDL::Vector::Zero(), rotational);
}

}  // namespace

KdlPeer::KdlPeer(const BenchSetup& setup) : tree_("world") {
  std::ifstream in(setup.urdfPath);
  std::stringstream text;
  text << in.rdbuf();
  KDL::Tree robot;
  if (!kdl_parser::treeFromString(text.str(), robot))
    throw std::runtime_error(setup.urdfPath + ": kdl_parser cannot build a tree");

  const KDL::Joint::JointType virtualTypes[] = {KDL::Joint::TransX, KDL::Joint::TransY, KDL::Joint::TransZ,
                                                KDL::Joint::RotZ,   KDL::Joint::RotY,   KDL::Joint::RotX};
  std::string hook = "world";
  for (int i = 0; i < 6; ++i) {
    const KDL::RigidBodyInertia inertia =
        i == 5 ? rootInertia(text.str(), setup.urdfPath) : KDL::RigidBodyInertia::Zero();
    tree_.addSegment(KDL::Segment(kVirtualJoints[i], KDL::Joint(kVirtualJoints[i], virtualTypes[i]),
                                  KDL::Frame::Identity(), inertia),
                     hook);
    hook = kVirtualJoints[i];
  }
  if (!tree_.addTree(robot, hook)) throw std::runtime_error(setup.urdfPath + ": KDL addTree failed");
  jacobianSolver_ = std::make_unique<KDL::TreeJntToJacSolver>(tree_);

  // Flatten in depth-first order, parents before children.
  std::vector<std::pair<KDL::SegmentMap::const_iterator, int>> stack;
  for (const auto& child : GetTreeElementChildren(tree_.getRootSegment()->second)) stack.push_back({child, -1});
  while (!stack.empty()) {
    const auto [element, parent] = stack.back();
    stack.pop_back();
    const KDL::TreeElement& e = element->second;
    const KDL::Segment& segment = GetTreeElementSegment(e);
    const bool moving = segment.getJoint().getType() != KDL::Joint::None;
    segments_.push_back({&segment, parent, moving ? static_cast<int>(GetTreeElementQNr(e)) : -1});
    segmentNames_.push_back(element->first);
    const int self = static_cast<int>(segments_.size()) - 1;
    for (const auto& child : GetTreeElementChildren(e)) stack.push_back({child, self});
  }
  const int n = static_cast<int>(segments_.size());
  subtreeMass_.assign(n, 0.0);
  for (int i = n - 1; i >= 0; --i) {
    subtreeMass_[i] += segments_[i].segment->getInertia().getMass();
    if (segments_[i].parent >= 0) subtreeMass_[segments_[i].parent] += subtreeMass_[i];
    else totalMass_ += subtreeMass_[i];
  }
  worldFromSegment_.assign(n, KDL::Frame::Identity());
  subtreeMassMoment_.assign(n, KDL::Vector::Zero());
  jointJacobians_.resize(tree_.getNrOfJoints());

  // Configurations in KDL's layout: [x, y, z, yaw, pitch, roll of the root, joints by name].
  const kinematics::Model& stance = setup.model;
  for (const Eigen::VectorXd& q : setup.configurations) {
    KDL::JntArray jq(tree_.getNrOfJoints());
    const KDL::Rotation root = KDL::Rotation::Quaternion(q[3], q[4], q[5], q[6]);
    double yaw, pitch, roll;
    root.GetEulerZYX(yaw, pitch, roll);
    const double rootValues[6] = {q[0], q[1], q[2], yaw, pitch, roll};
    for (int i = 0; i < 6; ++i) jq(jointIndexOf(kVirtualJoints[i])) = rootValues[i];
    for (kinematics::Index b = 1; b < stance.bodyCount(); ++b) {
      const int joint = jointIndexOf(stance.jointNames[b]);
      if (joint < 0) throw std::runtime_error("KDL tree lacks joint " + stance.jointNames[b]);
      jq(joint) = q[stance.qIndex[b]];
    }
    configurations_.push_back(jq);
  }
}

int KdlPeer::jointIndexOf(const std::string& jointName) const {
  for (const FlatSegment& s : segments_)
    if (s.joint >= 0 && s.segment->getJoint().getName() == jointName) return s.joint;
  return -1;
}

int KdlPeer::segmentIndexOf(const std::string& segmentName) const {
  const auto it = std::find(segmentNames_.begin(), segmentNames_.end(), segmentName);
  return it == segmentNames_.end() ? -1 : static_cast<int>(it - segmentNames_.begin());
}

void KdlPeer::forwardKinematics(const KDL::JntArray& q) {
  const int n = static_cast<int>(segments_.size());
  for (int i = 0; i < n; ++i) {
    const FlatSegment& s = segments_[i];
    const KDL::Frame local = s.segment->pose(s.joint >= 0 ? q(s.joint) : 0.0);
    worldFromSegment_[i] = s.parent >= 0 ? worldFromSegment_[s.parent] * local : local;
  }
}

KdlPeer::JointInWorld KdlPeer::jointInWorld(int i) const {
  const FlatSegment& s = segments_[i];
  // KDL gives a joint's axis and origin in its parent segment's tip frame.
  const KDL::Frame& parent = s.parent >= 0 ? worldFromSegment_[s.parent] : KDL::Frame::Identity();
  const KDL::Joint& joint = s.segment->getJoint();
  const KDL::Joint::JointType type = joint.getType();
  const bool prismatic = type == KDL::Joint::TransAxis || type == KDL::Joint::TransX ||
                         type == KDL::Joint::TransY || type == KDL::Joint::TransZ;
  return {parent.M * joint.JointAxis(), parent * joint.JointOrigin(), prismatic};
}

void KdlPeer::jointJacobians() {
  const int n = static_cast<int>(segments_.size());
  for (int i = 0; i < n; ++i) {
    const FlatSegment& s = segments_[i];
    if (s.joint < 0) continue;
    const JointInWorld j = jointInWorld(i);
    // A rotation about an axis through o has, at the world origin, velocity o x axis.
    jointJacobians_.setColumn(s.joint, j.prismatic ? KDL::Twist(j.axis, KDL::Vector::Zero())
                                                   : KDL::Twist(j.origin * j.axis, j.axis));
  }
}

void KdlPeer::segmentJacobian(const KDL::JntArray& q, const std::string& segment, KDL::Jacobian& out) {
  jacobianSolver_->JntToJac(q, out, segment);
}

const KDL::Vector& KdlPeer::centerOfMass() {
  const int n = static_cast<int>(segments_.size());
  for (int i = 0; i < n; ++i) {
    const KDL::RigidBodyInertia& inertia = segments_[i].segment->getInertia();
    subtreeMassMoment_[i] = inertia.getMass() * (worldFromSegment_[i] * inertia.getCOG());
  }
  KDL::Vector total = KDL::Vector::Zero();
  for (int i = n - 1; i >= 0; --i) {
    if (segments_[i].parent >= 0) subtreeMassMoment_[segments_[i].parent] += subtreeMassMoment_[i];
    else total += subtreeMassMoment_[i];
  }
  centerOfMass_ = total / totalMass_;
  return centerOfMass_;
}

void KdlPeer::centerOfMassJacobian(Eigen::Ref<Eigen::Matrix3Xd> jacobian) const {
  const int n = static_cast<int>(segments_.size());
  for (int i = 0; i < n; ++i) {
    const FlatSegment& s = segments_[i];
    if (s.joint < 0) continue;
    const JointInWorld j = jointInWorld(i);
    // A joint moves its subtree: d(com)/dq = axis x (c_sub - o) m_sub / M, or axis m_sub / M.
    const KDL::Vector column =
        j.prismatic ? j.axis * (subtreeMass_[i] / totalMass_)
                    : (j.axis * (subtreeMassMoment_[i] - subtreeMass_[i] * j.origin)) / totalMass_;
    jacobian.col(s.joint) = Eigen::Vector3d(column.x(), column.y(), column.z());
  }
}

}  // namespace stance::bench
