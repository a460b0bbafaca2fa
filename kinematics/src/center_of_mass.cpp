#include "stance/kinematics/center_of_mass.hpp"
#include "stance/kinematics/detail/argument_check.hpp"

namespace stance::kinematics {

const Vector3& centerOfMass(const Model& model, Data& data) {
  detail::checkData("centerOfMass", model, data);
  const int n = model.bodyCount();
  for (Index b = 0; b < n; ++b) {
    const Inertia& inertia = model.inertia[b];
    data.subtreeMassMoment[b] = inertia.mass * data.worldFromBody[b].act(inertia.centerOfMass);
  }
  // Children have larger indices than their parent: one backward sweep sums subtrees.
  for (Index b = n - 1; b > 0; --b) data.subtreeMassMoment[model.parent[b]] += data.subtreeMassMoment[b];
  data.centerOfMass = model.totalMass > 0.0 ? Vector3(data.subtreeMassMoment[0] / model.totalMass)
                                            : data.worldFromBody[0].translation;
  return data.centerOfMass;
}

void centerOfMassJacobian(const Model& model, const Data& data, Eigen::Ref<Matrix3X> jacobian) {
  detail::checkData("centerOfMassJacobian", model, data);
  detail::checkSize("centerOfMassJacobian", "jacobian (columns)", jacobian.cols(), model.nv);
  const double inverseMass = model.totalMass > 0.0 ? 1.0 / model.totalMass : 0.0;
  if (model.hasFreeFlyer()) {
    jacobian.leftCols<3>().setIdentity();
    jacobian.middleCols<3>(3) = -skew(data.centerOfMass - data.worldFromBody[0].translation);
  }
  const int n = model.bodyCount();
  for (Index b = 1; b < n; ++b) {
    // A joint moves its whole subtree: d(com)/dq = a x (c_sub - o) * m_sub / M.
    const Vector3 a = jointAxisInWorld(model, data, b);
    const double subtreeMass = model.subtreeMass[b];
    if (model.jointType[b] == JointType::Prismatic) {
      jacobian.col(model.vIndex[b]) = (subtreeMass * inverseMass) * a;
    } else {
      const Vector3 arm = data.subtreeMassMoment[b] - subtreeMass * data.worldFromBody[b].translation;
      jacobian.col(model.vIndex[b]) = inverseMass * a.cross(arm);
    }
  }
}

}  // namespace stance::kinematics
