#pragma once
// Alignment of a unit vector n with a target direction -p, written through the
// stereographic projection from the pole p onto a tangent t of the sphere (t . p = 0):
//   s = (n . t) / (1 - n . p),
// zero only at n = -p, with a full-rank Jacobian on the whole sphere but the pole.
// The plain n . t = 0 also vanishes at n = +p, and its gradient is zero wherever n
// lies along t (a palm facing sideways, a glass lying down at the start): the QP
// then sees no way to turn the vector. Used by the contact normals and the glass.
#include <algorithm>

#include "stance/kinematics/spatial.hpp"

namespace stance::planner::detail {

// Below this, 1 - n . p is clamped (callers keep n away from the pole by an inequality).
inline constexpr double kStereographicPoleGuard = 1e-3;

struct StereographicRow {
  double value = 0.0;
  kinematics::Vector3 angular = kinematics::Vector3::Zero();  // ds = angular . w when dn = w x n
};

inline StereographicRow stereographicRow(const kinematics::Vector3& n, const kinematics::Vector3& pole,
                                         const kinematics::Vector3& tangent) {
  // d(n . t) = (n x t) . w and d(n . p) = (n x p) . w.
  const double across = n.dot(tangent);
  const double denominator = std::max(1.0 - n.dot(pole), kStereographicPoleGuard);
  StereographicRow row;
  row.value = across / denominator;
  row.angular = n.cross(tangent) / denominator + (across / (denominator * denominator)) * n.cross(pole);
  return row;
}

}  // namespace stance::planner::detail
