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

void extractPlan(const Scenario& scenario, const SearchTree& tree, int goal, std::vector<Transition> transitions,
                 double motionSeconds, Plan& plan) {
  NodeExtraction nodes(scenario);
  for (int id : tree.pathTo(goal)) plan.nodes.push_back(nodes.node(tree, id));
  if (scenario.planner.transitions != TransitionCheck::Motion) return;
  plan.motion = motionOf(scenario, MotionSettings{}, std::move(transitions));
  plan.motion.seconds = motionSeconds;
}

}  // namespace stance::planner::detail
