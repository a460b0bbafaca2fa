#include "stance/kinematics/model.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace stance::kinematics {
namespace {

template <typename Names>
Index findName(const Names& names, std::string_view name) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Index>(i);
  }
  return kNoIndex;
}

Index orThrow(Index index, const char* what, std::string_view name) {
  if (index == kNoIndex) {
    throw std::out_of_range(std::string("model has no ") + what + " named '" + std::string(name) + "'");
  }
  return index;
}

AxisKind classifyAxis(const Vector3& axis) {
  if (axis.isApprox(Vector3::UnitX(), 1e-12)) return AxisKind::X;
  if (axis.isApprox(Vector3::UnitY(), 1e-12)) return AxisKind::Y;
  if (axis.isApprox(Vector3::UnitZ(), 1e-12)) return AxisKind::Z;
  return AxisKind::General;
}

// Inertia of `b` moved into frame of `a` and added to `a` (parallel-axis theorem).
Inertia combine(const Inertia& a, const Transform& aFromB, const Inertia& b) {
  const double mass = a.mass + b.mass;
  if (mass <= 0.0) return a;
  const Vector3 comB = aFromB.act(b.centerOfMass);
  const Vector3 com = (a.mass * a.centerOfMass + b.mass * comB) / mass;
  auto shifted = [&](double m, const Vector3& c, const Matrix3& rotational) {
    const Vector3 d = c - com;
    return Matrix3(rotational + m * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
  };
  const Matrix3 bRotational = aFromB.rotation * b.rotational * aFromB.rotation.transpose();
  Inertia out;
  out.mass = mass;
  out.centerOfMass = com;
  out.rotational = shifted(a.mass, a.centerOfMass, a.rotational) + shifted(b.mass, comB, bRotational);
  return out;
}

}  // namespace

Index Model::bodyIndex(std::string_view name) const { return findName(bodyNames, name); }
Index Model::jointIndex(std::string_view name) const {
  for (int b = 1; b < bodyCount(); ++b) {
    if (jointNames[b] == name) return b;
  }
  return kNoIndex;
}
Index Model::frameIndex(std::string_view name) const {
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].name == name) return static_cast<Index>(i);
  }
  return kNoIndex;
}
Index Model::bodyIndexOrThrow(std::string_view name) const { return orThrow(bodyIndex(name), "body", name); }
Index Model::frameIndexOrThrow(std::string_view name) const { return orThrow(frameIndex(name), "frame", name); }
Index Model::jointIndexOrThrow(std::string_view name) const { return orThrow(jointIndex(name), "joint", name); }

bool Model::isAncestor(Index ancestor, Index body) const {
  while (body > ancestor) body = parent[body];
  return body == ancestor;
}

ModelBuilder::ModelBuilder(RootJoint root, std::string rootBodyName, const Inertia& rootInertia) {
  model_.root = root;
  model_.rootNv = root == RootJoint::FreeFlyer ? 6 : 0;
  model_.bodyNames.push_back(rootBodyName);
  model_.jointNames.push_back(root == RootJoint::FreeFlyer ? "root_joint" : "");
  model_.parent.push_back(kNoIndex);
  model_.jointType.push_back(JointType::Revolute);
  model_.axisKind.push_back(AxisKind::Z);
  model_.jointAxis.push_back(Vector3::UnitZ());
  model_.parentFromJointFrame.push_back(Transform::Identity());
  model_.placementRotationIsIdentity.push_back(1);
  model_.qIndex.push_back(kNoIndex);
  model_.vIndex.push_back(kNoIndex);
  model_.inertia.push_back(rootInertia);
  model_.frames.push_back({std::move(rootBodyName), 0, Transform::Identity()});
  limits_.emplace_back();
}

Index ModelBuilder::addBody(Index parentBody, std::string bodyName, std::string jointName,
                            JointType type, const Vector3& axis, const Transform& parentFromJointFrame,
                            const JointLimits& limits, const Inertia& inertia) {
  if (parentBody < 0 || parentBody >= static_cast<Index>(model_.parent.size())) {
    throw std::invalid_argument("addBody '" + bodyName + "': parent body index out of range");
  }
  const double norm = axis.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) {
    throw std::invalid_argument("addBody '" + bodyName + "': joint axis must be a non-zero finite vector");
  }
  const Index index = static_cast<Index>(model_.parent.size());
  const Vector3 unitAxis = axis / norm;
  model_.bodyNames.push_back(bodyName);
  model_.jointNames.push_back(std::move(jointName));
  model_.parent.push_back(parentBody);
  model_.jointType.push_back(type);
  model_.axisKind.push_back(classifyAxis(unitAxis));
  model_.jointAxis.push_back(unitAxis);
  model_.parentFromJointFrame.push_back(parentFromJointFrame);
  model_.placementRotationIsIdentity.push_back(
      parentFromJointFrame.rotation.isIdentity(0.0) ? 1 : 0);
  model_.qIndex.push_back(kNoIndex);
  model_.vIndex.push_back(kNoIndex);
  model_.inertia.push_back(inertia);
  model_.frames.push_back({std::move(bodyName), index, Transform::Identity()});
  limits_.push_back(limits);
  return index;
}

void ModelBuilder::addInertia(Index body, const Transform& bodyFromLink, const Inertia& linkInertia) {
  model_.inertia.at(body) = combine(model_.inertia.at(body), bodyFromLink, linkInertia);
}

void ModelBuilder::addFrame(std::string name, Index body, const Transform& bodyFromFrame) {
  model_.frames.push_back({std::move(name), body, bodyFromFrame});
}

Model ModelBuilder::build() const {
  // Bodies may have been added in any order that respects parent < child; renumber
  // depth-first so that each subtree is contiguous and children follow their parent.
  const int n = static_cast<int>(model_.parent.size());
  std::vector<std::vector<Index>> children(n);
  for (Index b = 1; b < n; ++b) children[model_.parent[b]].push_back(b);
  std::vector<Index> order;  // new -> old
  std::vector<Index> stack{0};
  while (!stack.empty()) {
    const Index b = stack.back();
    stack.pop_back();
    order.push_back(b);
    for (auto it = children[b].rbegin(); it != children[b].rend(); ++it) stack.push_back(*it);
  }
  std::vector<Index> newIndex(n);
  for (Index i = 0; i < n; ++i) newIndex[order[i]] = i;

  Model m;
  m.root = model_.root;
  m.rootNv = model_.rootNv;
  const int rootNq = m.hasFreeFlyer() ? 7 : 0;
  m.nq = rootNq + (n - 1);
  m.nv = m.rootNv + (n - 1);
  auto permute = [&](auto& out, const auto& in) {
    out.resize(n);
    for (Index i = 0; i < n; ++i) out[i] = in[order[i]];
  };
  permute(m.bodyNames, model_.bodyNames);
  permute(m.jointNames, model_.jointNames);
  permute(m.jointType, model_.jointType);
  permute(m.axisKind, model_.axisKind);
  permute(m.jointAxis, model_.jointAxis);
  permute(m.parentFromJointFrame, model_.parentFromJointFrame);
  permute(m.placementRotationIsIdentity, model_.placementRotationIsIdentity);
  permute(m.inertia, model_.inertia);
  m.parent.assign(n, kNoIndex);
  m.qIndex.assign(n, kNoIndex);
  m.vIndex.assign(n, kNoIndex);
  for (Index i = 1; i < n; ++i) {
    m.parent[i] = newIndex[model_.parent[order[i]]];
    m.qIndex[i] = rootNq + i - 1;
    m.vIndex[i] = m.rootNv + i - 1;
  }
  m.frames = model_.frames;
  for (Frame& f : m.frames) f.body = newIndex[f.body];

  m.subtreeMass.assign(n, 0.0);
  for (Index i = n - 1; i >= 0; --i) {
    m.subtreeMass[i] += m.inertia[i].mass;
    if (i > 0) m.subtreeMass[m.parent[i]] += m.subtreeMass[i];
  }
  m.totalMass = m.subtreeMass[0];

  m.supportOffset.assign(n + 1, 0);
  for (Index i = 0; i < n; ++i) {
    std::vector<Index> path;
    for (Index b = i; b > 0; b = m.parent[b]) path.push_back(b);
    m.supportOffset[i + 1] = m.supportOffset[i] + static_cast<Index>(path.size());
    m.supportBodies.insert(m.supportBodies.end(), path.rbegin(), path.rend());
  }

  m.lowerLimit.setConstant(m.nq, -kInfinity);
  m.upperLimit.setConstant(m.nq, kInfinity);
  m.velocityLimit.setConstant(m.nv, kInfinity);
  m.effortLimit.setConstant(m.nv, kInfinity);
  if (m.hasFreeFlyer()) {
    m.lowerLimit.segment<4>(3).setConstant(-1.0);
    m.upperLimit.segment<4>(3).setConstant(1.0);
  }
  for (Index i = 1; i < n; ++i) {
    const JointLimits& l = limits_[order[i]];
    if (m.jointType[i] != JointType::Continuous) {
      m.lowerLimit[m.qIndex[i]] = l.lower;
      m.upperLimit[m.qIndex[i]] = l.upper;
    }
    m.velocityLimit[m.vIndex[i]] = l.velocity;
    m.effortLimit[m.vIndex[i]] = l.effort;
  }
  return m;
}

Data::Data(const Model& model)
    : worldFromBody(model.bodyCount()),
      jointJacobians(Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, model.nv)),
      subtreeMassMoment(model.bodyCount(), Vector3::Zero()),
      jointSin(Eigen::VectorXd::Zero(model.bodyCount())),
      jointCos(Eigen::VectorXd::Ones(model.bodyCount())) {}

}  // namespace stance::kinematics
