#include "plan_extraction.hpp"

#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/posture_check.hpp"
#include "step_motion.hpp"

namespace stance::planner::detail {

NodeExtraction::NodeExtraction(const Scenario& scenario) : scenario_(scenario), data_(scenario.robot->model) {}

PlanNode NodeExtraction::node(const SearchTree& tree, int id) {
  const TreeNode& node = tree[id];
  const kinematics::Model& model = scenario_.robot->model;
  PlanNode out;
  out.id = id;
  out.parent = node.parent;
  out.contacts = node.contacts;
  out.q = node.q;
  kinematics::forwardKinematics(model, data_, node.q);
  out.centerOfMass = kinematics::centerOfMass(model, data_);
  out.vertexForces = node.forces;
  out.torques = staticTorques(scenario_.scene, node.contacts, node.forces, node.q);
  out.potential = node.potential;
  return out;
}

namespace {

void extractPath(const Scenario& scenario, const SearchTree& tree, int last, Plan& plan) {
  NodeExtraction nodes(scenario);
  for (int id : tree.pathTo(last)) plan.nodes.push_back(nodes.node(tree, id));
}

}  // namespace

void extractPartialPlan(const Scenario& scenario, const SearchTree& tree, Plan& plan) {
  int best = -1;
  for (int id = 0; id < tree.size(); ++id) {
    if (!tree[id].dead && (best < 0 || tree[id].potential < tree[best].potential)) best = id;
  }
  if (best < 0) return;
  extractPath(scenario, tree, best, plan);
  plan.statistics.partial = true;
}

void extractPlan(const Scenario& scenario, const SearchTree& tree, int goal, std::vector<Transition> transitions,
                 double motionSeconds, Plan& plan) {
  extractPath(scenario, tree, goal, plan);
  if (scenario.planner.transitions != TransitionCheck::Motion) return;
  plan.motion = motionOf(scenario, MotionSettings{}, std::move(transitions));
  plan.motion.seconds = motionSeconds;
}

}  // namespace stance::planner::detail
