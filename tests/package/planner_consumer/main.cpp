// Plans a 0.6 m walk on a floor built in code, then cancels a search whose goal is
// out of reach from another thread, and reports how long the cancel took.
#include <chrono>
#include <cstdio>
#include <stop_token>
#include <thread>

#include "stance/formats/robot_file.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/scenario_builder.hpp"

using namespace stance::planner;

namespace {

Scenario walk(const char* robotFile, double goalX) {
  Robot robot = stance::formats::loadRobot(robotFile);
  Eigen::VectorXd start = robot.postures.at("half_sitting");
  start[2] = 0.6486973981146498;  // soles on the floor
  Eigen::VectorXd ahead = start;
  ahead[0] = goalX;
  Environment environment;
  environment.addFloor("floor");
  ScenarioBuilder builder(std::move(robot), std::move(environment), "walk in code");
  builder.start(start, {{"r_sole", "floor"}, {"l_sole", "floor"}})
      .guide({start, ahead})
      .candidates({"r_sole", "l_sole"}, {"floor"})
      .bodyField("r_sole")
      .bodyField("l_sole")
      .goalContacts({{"r_sole", "floor"}, {"l_sole", "floor"}})
      .goalRegion("BODY", {goalX - 0.1, -0.3, 0.0}, {goalX + 0.3, 0.3, 2.0});
  builder.posture().referenceWeight = 3.0;
  builder.planner().threads = 2;
  return builder.build();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const Scenario near = walk(argv[1], 0.6);
  int expansions = 0;
  PlanControl control;
  control.progress = [&](const PlannerProgress&) { ++expansions; };
  const Plan plan = planContacts(near, control);
  if (!plan.statistics.success) {
    std::printf("no plan: %s\n", toString(plan.statistics.stopReason));
    return 1;
  }
  std::printf("planned: %zu nodes, motion %s, %d progress reports\n", plan.nodes.size(),
              plan.motion.complete ? "complete" : "incomplete", expansions);

  Scenario far = walk(argv[1], 60.0);  // far beyond what 10 s reach
  far.planner.maxSeconds = 10.0;
  std::stop_source stop;
  control.stop = stop.get_token();
  control.progress = nullptr;
  std::chrono::steady_clock::time_point requested;
  std::jthread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    requested = std::chrono::steady_clock::now();
    stop.request_stop();
  });
  const Plan cancelled = planContacts(far, control);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - requested).count();
  canceller.join();
  if (cancelled.statistics.stopReason != StopReason::Cancelled) {
    std::printf("the far search ended otherwise: %s\n", toString(cancelled.statistics.stopReason));
    return 1;
  }
  std::printf("cancelled: returned %.1f ms after the request\n", ms);
  return 0;
}
