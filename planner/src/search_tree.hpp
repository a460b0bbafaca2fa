#pragma once
// The search tree of the contact planner (paper section II-A): its nodes (a contact
// set with every contact fixed where a witness posture puts it), the test that a
// new son is too close to a node already there, and the goal test.
#include <Eigen/Core>
#include <vector>

#include "stance/kinematics/model.hpp"
#include "stance/planner/contact.hpp"
#include "stance/planner/scenario.hpp"
#include "nodes_by_surfaces.hpp"

namespace stance::planner::detail {

struct TreeNode {
  ContactSet contacts;  // every contact fixed at its placement
  Eigen::VectorXd q;    // the witness posture
  std::vector<std::vector<Vector3>> forces;  // per contact per vertex
  double potential = 0.0;
  int parent = -1;
  // Out of the search: the motion to it, or to one of its ancestors, could not be made
  // (TransitionCheck::Motion).
  bool dead = false;
};

// The same contact surfaces, placements aside.
bool sameSurfaceSet(const ContactSet& a, const ContactSet& b);
// Two nodes with the same contact surfaces whose placements all lie within the
// node distance (metres, and radians of yaw) are the same node for the search.
// `slack` tightens both bounds: a son whose fixed contacts may still move by up to
// the re-check's tolerance is too close whatever its witness, once tooClose with
// that slack holds.
bool tooClose(const ContactSet& a, const ContactSet& b, double distance, double slack = 0.0);
// The same node: same contacts at the same placements, same posture (bit for bit).
bool sameNode(const TreeNode& a, const TreeNode& b);
// Every contact fixed: a son that removes one from its father.
bool allFixed(const ContactSet& contacts);

class SearchTree {
 public:
  explicit SearchTree(const Scenario& scenario);

  int size() const { return static_cast<int>(nodes_.size()); }
  const TreeNode& operator[](int id) const { return nodes_[static_cast<std::size_t>(id)]; }
  TreeNode& operator[](int id) { return nodes_[static_cast<std::size_t>(id)]; }
  // Adds `node` (its parent set); returns its id.
  int add(TreeNode node);

  // A node still in the search too close to `contacts` (tooClose with `slack`).
  // Not const: the index lookup writes a scratch key, so one thread at a time.
  bool isDuplicate(const ContactSet& contacts, double slack);
  // A son whose contacts are all fixed (one removed from its father) and whose set is
  // a node already is discarded whatever its witness: not worth generating.
  bool knownDuplicate(const ContactSet& contacts);
  // Whether the robot at `node`'s witness meets the scenario's end condition.
  bool reachesGoal(const TreeNode& node);

  // Takes `id` and its subtree out of the search.
  void kill(int id);
  // The ids from the root to `id`.
  std::vector<int> pathTo(int id) const;

 private:
  const Scenario& scenario_;
  std::vector<TreeNode> nodes_;
  NodesBySurfaces bySurfaces_;
  kinematics::Data data_;
};

}  // namespace stance::planner::detail
