#include "stance/kinematics/static_torques.hpp"
#include "stance/kinematics/detail/argument_check.hpp"

#include <algorithm>

namespace stance::kinematics {

StaticTorques::StaticTorques(const Model& model)
    : subtreeEnd_(model.bodyCount()),
      force_(model.bodyCount()),
      moment_(model.bodyCount()),
      spread_(model.bodyCount()) {
  const int n = model.bodyCount();
  for (Index b = 0; b < n; ++b) subtreeEnd_[b] = b + 1;
  // Depth-first numbering: a subtree is a contiguous range ending at its last body.
  for (Index b = n - 1; b > 0; --b) subtreeEnd_[model.parent[b]] = std::max(subtreeEnd_[model.parent[b]], subtreeEnd_[b]);
}

void StaticTorques::reset(const Model& model, const Data& data, const Vector3& gravity) {
  detail::checkData("StaticTorques::reset", model, data);
  detail::checkSize("StaticTorques::reset", "model (bodies of the model it was made for)", model.bodyCount(),
                    static_cast<long long>(force_.size()));
  for (Index b = 0; b < model.bodyCount(); ++b) {
    const Inertia& inertia = model.inertia[b];
    const Vector3 weight = inertia.mass * gravity;
    const Vector3 com = data.worldFromBody[b].act(inertia.centerOfMass);
    force_[b] = weight;
    moment_[b] = com.cross(weight);
    spread_[b] = com * weight.transpose();
  }
  summed_ = false;
}

void StaticTorques::addForce(Index body, const Vector3& pointWorld, const Vector3& forceWorld) {
  detail::checkIndex("StaticTorques::addForce", "body", body, static_cast<long long>(force_.size()));
  force_[body] += forceWorld;
  moment_[body] += pointWorld.cross(forceWorld);
  spread_[body] += pointWorld * forceWorld.transpose();
}

void StaticTorques::torques(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> tau) {
  detail::checkData("StaticTorques::torques", model, data);
  detail::checkSize("StaticTorques::torques", "model (bodies of the model it was made for)", model.bodyCount(),
                    static_cast<long long>(force_.size()));
  detail::checkSize("StaticTorques::torques", "tau", tau.size(), model.nv);
  const int n = model.bodyCount();
  if (!summed_) {
    for (Index b = n - 1; b > 0; --b) {
      const Index p = model.parent[b];
      force_[p] += force_[b];
      moment_[p] += moment_[b];
      spread_[p] += spread_[b];
    }
    summed_ = true;
  }
  const auto& s = data.jointJacobians;
  for (int k = 0; k < model.rootNv; ++k) {
    tau[k] = -(s.col(k).head<3>().dot(force_[0]) + s.col(k).tail<3>().dot(moment_[0]));
  }
  for (Index b = 1; b < n; ++b) {
    const Index col = model.vIndex[b];
    tau[col] = -(s.col(col).head<3>().dot(force_[b]) + s.col(col).tail<3>().dot(moment_[b]));
  }
}

void StaticTorques::addJointTorqueGradient(const Model& model, const Data& data, Index body, double scale,
                                           Eigen::Ref<Eigen::RowVectorXd> row) const {
  detail::checkIndex("StaticTorques::addJointTorqueGradient", "body (the joint's child)", body, model.bodyCount(), 1);
  detail::checkSize("StaticTorques::addJointTorqueGradient", "row", row.size(), model.nv);
  const auto& s = data.jointJacobians;
  const Index j = model.vIndex[body];
  const Vector3 vj = s.col(j).head<3>(), wj = s.col(j).tail<3>();
  // Strict ancestors (the free-flyer's rotation included) carry the whole subtree.
  const Vector3 carried = force_[body].cross(vj) + spread_[body].trace() * wj - spread_[body] * wj;
  for (int k = 3; k < model.rootNv; ++k) row[k] += scale * s.col(k).tail<3>().dot(carried);
  for (Index a = model.supportOffset[body]; a < model.supportOffset[body + 1]; ++a) {
    const Index ancestor = model.supportBodies[a];
    if (ancestor == body) continue;
    const Index i = model.vIndex[ancestor];
    row[i] += scale * s.col(i).tail<3>().dot(carried);
  }
  // The subtree (the joint itself included) moves its own forces' points.
  for (Index d = body; d < subtreeEnd_[body]; ++d) {
    const Index i = model.vIndex[d];
    const Vector3 vi = s.col(i).head<3>(), wi = s.col(i).tail<3>();
    const Matrix3& spread = spread_[d];
    row[i] -= scale * (wj.dot(vi.cross(force_[d])) + wj.dot(spread * wi) - wj.dot(wi) * spread.trace());
  }
}

Vector3 StaticTorques::forceGradient(const Model& model, const Data& data, Index body, Index applicationBody,
                                     const Vector3& pointWorld) const {
  if (applicationBody < body || applicationBody >= subtreeEnd_[body]) return Vector3::Zero();
  const auto& s = data.jointJacobians;
  const Index j = model.vIndex[body];
  return -(s.col(j).head<3>() + s.col(j).tail<3>().cross(pointWorld));
}

}  // namespace stance::kinematics
