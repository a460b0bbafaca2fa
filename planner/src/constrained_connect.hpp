#pragma once
// Two postures that hold the same contacts, joined by a path round the obstacles: a
// bidirectional RRT on the manifold of postures that hold them (CBiRRT, Berenson et
// al. 2009). Where a phase of a transition cannot follow the straight line between its
// ends (a hand that must go round a table's edge, a forearm under the table top that
// must come out before the hand goes up), local solves drawn to that line stall at
// the obstacle; a tree grown from each end by random extensions does not.
//
// Each extension draws a random configuration of the sampled coordinates (every joint:
// drawing the moving limb's alone leaves the trunk where it is, and a trunk that must
// duck under a table's edge, or a stance leg that must make way for the swing leg,
// is then never tried), steps from the nearest tree node towards it by a
// bounded amount, and projects the step onto the constraint manifold with the
// posture generator (started at the nearest node, drawn to the step): the new node
// holds the contacts, is balanced with the scenario's margins, within the joint and
// torque limits and the collision margins. The segment from the nearest node is
// proven clear (swept_clearance.hpp) before the node joins. After each extension the
// other tree is grown greedily towards the new node (RRT-Connect, Kuffner & LaValle
// 2000) until the two meet by a proven segment. The path found is then shortened
// greedily (a node skipped wherever the segment that skips it is proven clear).
//
// The random stream is drawn from the two end postures alone: the same ends give the
// same path on any thread.
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "stance/planner/plan.hpp"
#include "stance/planner/posture_generator.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::planner::detail {

class SweptClearance;

struct ConnectSettings {
  int maxSolves = 160;          // posture-generator solves in all
  double jointStep = 0.35;      // rad (or m), the largest change of a sampled coordinate per extension
  double spread = 0.5;          // rad (or m), standard deviation of the samples about the straight line
  double maxTravel = 0.1;       // m, the largest motion of any point per extension
  int maxSubdivisions = 12;     // bisections when proving a segment clear
};

struct ConnectResult {
  std::vector<MotionSample> samples;  // between the two ends, both left out
  int solves = 0;
};

// A path from `from` to `to` with `contacts` held all along; nullopt when none was
// found within the budget. `sampled`: the configuration coordinates drawn at random
// (the others follow the nearest node). `resting`: the (body, object) pairs of the
// held contacts, left out of the proofs.
std::optional<ConnectResult> connectPostures(const Scenario& scenario, PostureGenerator& generator,
                                             const SweptClearance& swept, const ContactSet& contacts,
                                             const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                             const std::vector<int>& sampled,
                                             const std::vector<std::pair<Index, int>>& resting,
                                             const ConnectSettings& settings = {});

}  // namespace stance::planner::detail
