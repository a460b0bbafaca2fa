#pragma once
// From the search tree to the plan: a node as the plan holds it (its centre of mass
// and static joint torques computed), and the path to the goal with its motion.
#include <vector>

#include "stance/kinematics/model.hpp"
#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"
#include "search_tree.hpp"

namespace stance::planner::detail {

class NodeExtraction {
 public:
  explicit NodeExtraction(const Scenario& scenario);
  // Node `id` of `tree` as the plan holds it.
  PlanNode node(const SearchTree& tree, int id);

 private:
  const Scenario& scenario_;
  kinematics::Data data_;
};

// The nodes from the root to `goal`, and their motion (made by the search when it
// checks the motion: `transitions`, one per step, and the seconds spent on them).
void extractPlan(const Scenario& scenario, const SearchTree& tree, int goal, std::vector<Transition> transitions,
                 double motionSeconds, Plan& plan);
// The nodes from the root to the node of lowest potential still in the search (the
// first of equals), without a motion: the plan of a search stopped short of the goal.
void extractPartialPlan(const Scenario& scenario, const SearchTree& tree, Plan& plan);

}  // namespace stance::planner::detail
