#pragma once
/// @file
/// Independent re-check of a witness posture, written apart from the NLP: forward
/// kinematics, every collision pair without broadphase, the equilibrium of the
/// reported forces (inside the friction cones less the friction margin), the static
/// joint torques within their bounds, joint limits and tasks. (The balance margin is
/// checked apart, by balance_margin.hpp, which needs no forces.) The generator refuses any solution this
/// check does not pass, and the planner's verifier uses it on every plan node.
#include <vector>

#include "stance/planner/posture_generator.hpp"

namespace stance::planner {

struct PostureCheckInput {
  const Scene* scene = nullptr;
  const PostureSettings* settings = nullptr;  ///< margins, stability model, friction sides
  ContactSet contacts;                         ///< with worldFromRobotSurface = the placement
  std::vector<std::vector<Vector3>> vertexForces;  ///< newtons, per contact per polygon vertex
  std::vector<std::shared_ptr<const Task>> tasks;
  Eigen::VectorXd q;
  // Placements of free contacts are checked against the surface (on the plane,
  // inside the polygon, normals opposed); fixed ones must also equal their placement;
  // those held only above their surface (Contact::onlyAbove) must have every vertex
  // at least their clearance above its plane.
};

PostureViolations checkPosture(const PostureCheckInput& input);

/// Static joint torques of a posture held by the given vertex forces (N, per contact
/// per polygon vertex): tau = g(q) - sum J_c' f (nv; the root's rows are the residual
/// wrench), computed as gravity through the CoM Jacobian and the forces through point
/// Jacobians, apart from the NLP's own (stance::kinematics::StaticTorques).
Eigen::VectorXd staticTorques(const Scene& scene, const ContactSet& contacts,
                              const std::vector<std::vector<Vector3>>& vertexForces, const Eigen::VectorXd& q);

}  // namespace stance::planner
