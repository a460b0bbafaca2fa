#include "fixture_plan.hpp"

#include "stance/formats/scenario_file.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/plan.hpp"

namespace stance::viewer::testing {

std::string writeGlassPlan(const std::string& path) {
  const planner::Scenario scenario = formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/sit_glass.yaml");
  const kinematics::Model& model = scenario.robot->model;
  kinematics::Data data(model);
  planner::Plan plan;
  plan.scenario = scenario.name;
  plan.statistics.success = true;
  plan.statistics.stopReason = planner::StopReason::GoalReached;
  for (int i = 0; i < 2; ++i) {
    planner::PlanNode node;
    node.id = i;
    node.parent = i - 1;
    node.contacts = scenario.startContacts;
    node.contacts.back().fixed = i == 0;  // node 1 "creates" its last contact
    node.q = scenario.startPosture;
    node.q[0] += 0.3 * i;
    kinematics::forwardKinematics(model, data, node.q);
    node.centerOfMass = kinematics::centerOfMass(model, data);
    plan.nodes.push_back(node);
    plan.exploration.push_back({node.q.head<3>(), true});
  }
  plan.exploration.push_back({kinematics::Vector3(0.1, 0.05, 0.64), false});
  // A motion of three samples between the two nodes.
  planner::Transition transition;
  transition.ok = true;
  transition.fromNode = 0;
  transition.toNode = 1;
  for (int k = 0; k < 3; ++k) {
    planner::MotionSample sample;
    sample.time = 0.5 * k;
    sample.q = plan.nodes[0].q;
    sample.q[0] += 0.15 * k;
    sample.contacts = scenario.startContacts;
    transition.samples.push_back(sample);
  }
  plan.motion.transitions.push_back(transition);
  plan.motion.complete = true;
  plan.motion.duration = 1.0;
  formats::writePlanJson(plan, scenario, path);
  return path;
}

}  // namespace stance::viewer::testing
