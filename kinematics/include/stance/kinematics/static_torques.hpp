#pragma once
/// @file
/// Static joint torques: the torques the actuators must produce to hold a posture
/// still under gravity and given external point forces (contact forces, world frame,
/// applied by the environment on the robot):
///
///   tau = g(q) - sum_k J_k(q)' f_k          (nv, tangent layout of model.hpp)
///
/// g(q) is the generalised gravity (the gradient of the potential energy). The root
/// rows of a free-flyer are the residual wrench of gravity and the forces (zero when
/// the forces balance the robot); the joint rows are what the effort limits bound.
///
/// Method: one backward pass sums, per subtree, the external force F, its moment n
/// about the world origin and the matrix M = sum r f' (r the application point); a
/// joint's torque is then -S' [F; n] with S its spatial column (joint Jacobians at the
/// world origin), and the derivative of every joint torque with respect to every
/// tangent coordinate is closed-form in those sums, with the forces held fixed in the
/// world (their magnitudes are other variables of the caller):
///   dof i a strict ancestor of joint j:  d tau_j / d v_i =  w_i . (F x v_j + w_j tr M - M w_j)
///   dof i in joint j's subtree:          d tau_j / d v_i = -(w_j . (v_i x F_i) + w_j' M_i w_i - (w_j . w_i) tr M_i)
///   otherwise 0,
/// with (v, w) the linear and angular parts of the spatial columns and F, M those of
/// joint j's subtree (first line) or dof i's (second). No allocation after construction.
#include <vector>

#include "stance/kinematics/model.hpp"

namespace stance::kinematics {

inline constexpr double kStandardGravity = 9.81;  ///< m/s^2, along -z of the world

class StaticTorques {
 public:
  explicit StaticTorques(const Model& model);

  /// Starts over with gravity alone. Needs forwardKinematics().
  void reset(const Model& model, const Data& data, const Vector3& gravity = Vector3(0.0, 0.0, -kStandardGravity));
  /// Adds a force (N, world) applied on `body` at `pointWorld`.
  void addForce(Index body, const Vector3& pointWorld, const Vector3& forceWorld);
  /// Sums the subtrees and writes tau (nv). Needs computeJointJacobians(). Call once
  /// after the last addForce(); the derivatives below then use the same sums.
  void torques(const Model& model, const Data& data, Eigen::Ref<Eigen::VectorXd> tau);
  /// row += scale * d tau_dof / d v (nv) for the joint of `body` (>= 1), after torques().
  void addJointTorqueGradient(const Model& model, const Data& data, Index body, double scale,
                              Eigen::Ref<Eigen::RowVectorXd> row) const;
  /// d tau_dof / d f (3) of a force applied on `applicationBody` at `pointWorld`, for
  /// the joint of `body`: -(v + w x p), zero when the point is not in its subtree.
  Vector3 forceGradient(const Model& model, const Data& data, Index body, Index applicationBody,
                        const Vector3& pointWorld) const;

  /// Bodies of the subtree of b: [b, subtreeEnd(b)).
  Index subtreeEnd(Index body) const { return subtreeEnd_[body]; }

 private:
  std::vector<Index> subtreeEnd_;
  std::vector<Vector3> force_;   ///< per body: own forces, then (after torques()) the subtree's
  std::vector<Vector3> moment_;  ///< about the world origin
  std::vector<Matrix3> spread_;  ///< sum r f'
  bool summed_ = false;
};

}  // namespace stance::kinematics
