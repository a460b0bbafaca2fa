// stance simulate PLAN.json: the plan in MuJoCo.
// Exit status: 0 when the motion is followed and every node holds, 3 when the
// simulation ran and found otherwise, 1 on an error, 2 on a usage error.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "stance/formats/robot_file.hpp"
#include "stance/physics/mujoco_model.hpp"
#include "stance/physics/plan_reference.hpp"
#include "stance/physics/plan_simulation.hpp"
#include "stance/formats/atomic_file.hpp"
#include "stance/formats/plan_file.hpp"

namespace stance::app {
namespace {

struct SimulateOptions {
  std::string plan, model, report;
  std::string robots = defaultRobotsDirectory();
  physics::SimulationSettings settings;
  bool noMotion = false, noNodes = false;
};

int simulate(SimulateOptions& o) {
  o.settings.motion = !o.noMotion;
  o.settings.nodes = !o.noNodes;
  const formats::PlanFile plan = formats::readPlanFile(o.plan);
  const planner::Robot robot = formats::loadRobot(formats::robotSidecarPath(o.robots, plan.robot, o.plan));
  const collision::CollisionModel& shapes = robot.collision;
  const physics::PlanReference reference = physics::planReference(plan, robot);
  const physics::MujocoModel model(robot.model, shapes, reference.obstacles, physics::contactPads(robot), o.settings.model);
  if (!o.model.empty()) {
    formats::writeFileAtomically(o.model, model.mjcf());
    std::cerr << "MuJoCo model written to " << o.model << "\n";
  }
  const physics::SimulationReport report = physics::simulatePlan(model, reference, o.settings);
  std::cout << plan.scenario << " (" << o.plan << ") in MuJoCo: " << physics::briefReport(report, o.settings);
  if (!o.report.empty()) {
    formats::writeFileAtomically(o.report, physics::reportJson(report, o.settings));
    std::cerr << "report written to " << o.report << "\n";
  }
  return report.passed() ? 0 : 3;
}

}  // namespace

void addSimulateCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* c = app.add_subcommand(
      "simulate",
      "Play a plan's motion in MuJoCo (joint PD servos with the plan's torques as feed-forward, limited to the "
      "effort limits), then hold every node and push its waist for 0.2 s in +x, -x, +y, -y");
  c->add_option("plan", o->plan, "the plan file (with its motion)")->required();
  c->add_option("-o,--output", o->report, "a JSON report to write");
  c->add_option("--push", o->settings.pushForce, "the push, N (default: 5 % of the robot's weight)")
      ->check(CLI::Range(0.0, 1e6));
  c->add_option("--threads", o->settings.threads, "threads simulating nodes in parallel; 0: every core")
      ->check(CLI::Range(0, 1024));
  c->add_option("--robots", o->robots, "where the plan's robot is looked for")->capture_default_str();
  c->add_flag("--no-motion", o->noMotion, "do not play the motion");
  c->add_flag("--no-nodes", o->noNodes, "do not hold and push the nodes");
  c->add_option("--save-model", o->model, "write the MuJoCo model (MJCF) too");
  c->footer("Exit status: 0 when the motion is followed and every node holds, 3 when it does not, 1 on an error, "
            "2 on a usage error.");
  c->callback([o, &status] { status = simulate(*o); });
}

}  // namespace stance::app
