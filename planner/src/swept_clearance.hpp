#pragma once
// Collision pairs proven clear along a straight line in configuration space.
//
// Along q(t) = interpolate(qa, qb, t), no point of body b moves farther than
//   D_b = |dp_root| + |dw_root| R(root, b) + sum_j |dq_j| R(j, b)
// (dv = qb (-) qa; R(j, b) bounds the distance from joint j's axis origin to any point
// of b's collision shapes: the link offsets from j down to b plus the shapes' extent),
// because every joint velocity moves a point by at most its rate times that distance.
// A pair at distances d_a and d_b at the ends, whose bodies move at most D in all, is
// therefore at least (d_a + d_b - D) / 2 apart everywhere between; where that bound is
// below the pair's target (half its collision margin) the segment is split at its
// midpoint and both halves are checked again.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "stance/planner/scene.hpp"

namespace stance::planner::detail {

class SweptClearance {
 public:
  // Targets: half the environment and self-collision margins.
  SweptClearance(const Scene& scene, double environmentMargin, double selfMargin);

  // Upper bound on the distance any point of each body travels from qa to qb.
  void bodyTravel(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, std::vector<double>& travel) const;
  // The largest of bodyTravel.
  double maxTravel(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb) const;

  // The least distance proven for any pair along the segment (m; pairs of a body with
  // an environment object it rests on, listed in `resting` as (body, object), are left
  // out), and whether every pair was proven at least its target apart within
  // `maxSubdivisions` halvings.
  // `worstPair` (optional) receives the collision pair of the least bound.
  struct Proof {
    bool proven = true;
    double clearance = std::numeric_limits<double>::infinity();
    int worstPair = -1;  // of the least bound relative to its target
  };
  Proof provenClearance(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb,
                        const std::vector<std::pair<Index, int>>& resting, int maxSubdivisions) const;
  // "link / link" or "link / object shape" for messages.
  std::string pairName(int pair) const;

 private:
  void distances(const Eigen::VectorXd& q, const std::vector<int>& pairs, std::vector<double>& out) const;
  void prove(const Eigen::VectorXd& qa, const Eigen::VectorXd& qb, const std::vector<int>& pairs,
             const std::vector<double>& da, const std::vector<double>& db, int depth, Proof& proof,
             double& worstExcess) const;

  const Scene* scene_;
  std::vector<double> chainLength_;  // per body: sum of joint offsets from the root
  std::vector<double> extent_;       // per body: farthest shape point from its origin
  double environmentTarget_ = 0.0, selfTarget_ = 0.0;
};

}  // namespace stance::planner::detail
