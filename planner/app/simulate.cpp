// stance simulate PLAN.json [-o REPORT.json] [--push NEWTONS] [--threads N] [--robots DIR]
//                           [--no-motion] [--no-nodes] [--save-model MODEL.xml]
// Exit status: 0 when the motion is followed and every node holds, 3 when the
// simulation ran and found otherwise, 1 on an error, 2 on a usage error.
#include "simulate.hpp"

#include <cstdlib>
#include <iostream>

#include "stance/physics/mujoco_model.hpp"
#include "stance/physics/plan_reference.hpp"
#include "stance/physics/plan_simulation.hpp"
#include "stance/planner/atomic_file.hpp"
#include "stance/viewer/plan_file.hpp"
#include "stance/viewer/viewer.hpp"

namespace stance::app {
namespace {

int usage(const std::string& why) {
  if (!why.empty()) std::cerr << "stance simulate: " << why << "\n";
  std::cerr << "usage: stance simulate PLAN.json [-o REPORT.json] [--push NEWTONS] [--threads N] [--robots DIR]\n"
               "                                 [--no-motion] [--no-nodes] [--save-model MODEL.xml]\n"
               "Plays the plan's motion in MuJoCo (joint PD servos with the plan's torques as feed-forward,\n"
               "limited to the effort limits), then holds every node and pushes its waist for 0.2 s in\n"
               "+x, -x, +y, -y (default push: 5 % of the robot's weight). Exit 0: followed and every node\n"
               "holds; 3: it does not.\n";
  return 2;
}

bool number(const std::string& text, double& out) {
  char* end = nullptr;
  out = std::strtod(text.c_str(), &end);
  return end != text.c_str() && *end == '\0';
}

}  // namespace

int simulate(const std::vector<std::string>& args) {
  std::string planPath, modelPath, reportPath;
  std::string robots = std::string(STANCE_SOURCE_DIR) + "/robots";
  physics::SimulationSettings settings;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    double value = 0.0;
    if (a == "--help" || a == "-h") {
      usage("");
      return 0;
    } else if (a == "--push" || a == "--threads") {
      if (i + 1 >= args.size() || !number(args[++i], value)) return usage(a + " expects a number");
      if (a == "--push") {
        if (!(value >= 0.0 && value < 1e6)) return usage("--push expects a force in N, >= 0");
        settings.pushForce = value;
      } else {
        if (!(value >= 0.0 && value <= 1024.0) || value != static_cast<int>(value))
          return usage("--threads expects a count >= 0 (0: all cores)");
        settings.threads = static_cast<int>(value);
      }
    } else if (a == "--robots" || a == "--save-model" || a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) return usage(a + " expects a path");
      (a == "--robots" ? robots : a == "--save-model" ? modelPath : reportPath) = args[++i];
    } else if (a == "--no-motion") {
      settings.motion = false;
    } else if (a == "--no-nodes") {
      settings.nodes = false;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else if (planPath.empty()) {
      planPath = a;
    } else {
      return usage("only one plan file may be given");
    }
  }
  if (planPath.empty()) return usage("simulate needs a plan file");

  const viewer::PlanFile plan = viewer::readPlanFile(planPath);
  const planner::Robot robot = planner::loadRobot(viewer::robotSidecarPath(robots, plan.robot, planPath));
  const collision::CollisionModel shapes = collision::loadCollisionModel(robot.model, robot.sidecarPath);
  const physics::PlanReference reference = physics::planReference(plan, robot);
  const physics::MujocoModel model(robot.model, shapes, reference.obstacles, physics::contactPads(robot), settings.model);
  if (!modelPath.empty()) {
    planner::writeFileAtomically(modelPath, model.mjcf());
    std::cerr << "MuJoCo model written to " << modelPath << "\n";
  }
  const physics::SimulationReport report = physics::simulatePlan(model, reference, settings);
  std::cout << plan.scenario << " (" << planPath << ") in MuJoCo: " << physics::briefReport(report, settings);
  if (!reportPath.empty()) {
    planner::writeFileAtomically(reportPath, physics::reportJson(report, settings));
    std::cerr << "report written to " << reportPath << "\n";
  }
  return report.passed() ? 0 : 3;
}

}  // namespace stance::app
