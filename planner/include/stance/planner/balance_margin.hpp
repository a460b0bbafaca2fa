#pragma once
/// @file
/// How robustly a posture balances on its contacts, without looking at any forces:
/// the distance from the centre of mass to the boundary of the static-equilibrium CoM
/// region of the contact set (Bretl & Lall 2008): the horizontal positions of the CoM
/// at which some contact forces, inside their friction cones, hold the robot still
/// under gravity. The region is a vertical prism with a convex cross-section; on
/// horizontal contacts it is the support polygon.
///
/// Method: a point is in the region when a non-negative least-squares problem (the
/// friction cones as pyramids of many sides, inscribed) has a zero residual; along
/// each of a fan of horizontal directions the region's extent is found by bisection,
/// and the star polygon of those extents, inscribed in the region, gives a lower
/// bound of the margin (sound: every vertex is a balanced point), the smallest extent
/// an upper bound. Written apart from the posture generator (which enforces the margin
/// by other means), to check it.
#include "stance/planner/contact.hpp"
#include "stance/planner/scene.hpp"

namespace stance::planner {

struct BalanceMarginOptions {
  double frictionScale = 1.0;  ///< cones of friction coefficient frictionScale * mu
  int coneSides = 16;          ///< pyramid sides, inscribed in each cone
  int directions = 32;         ///< horizontal directions of the fan
  double reach = 2.0;          ///< extents are searched up to this distance (m)
  double resolution = 1e-7;    ///< bisection stops at this width (m)
};

struct BalanceMargin {
  bool balanced = false;  ///< the CoM itself is in the region
  /// Bounds of the distance from the CoM to the region's boundary (m); both 0 when not
  /// balanced. lower >= the true margin times cos(pi / directions), minus resolution.
  double lower = 0.0;
  double upper = 0.0;
};

/// Contacts placed by the posture q (the robot surfaces where forward kinematics puts
/// them; their polygons' vertices are where forces may act).
BalanceMargin balanceMargin(const Scene& scene, const ContactSet& contacts, const Eigen::VectorXd& q,
                            const BalanceMarginOptions& options = {});

/// Whether some forces inside the cones hold the robot with its CoM at `com` (only the
/// horizontal position matters), the contacts placed by q.
bool canBalanceAt(const Scene& scene, const ContactSet& contacts, const Eigen::VectorXd& q, const Vector3& com,
                  const BalanceMarginOptions& options = {});

}  // namespace stance::planner
