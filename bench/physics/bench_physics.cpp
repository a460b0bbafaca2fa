// The physics check's cost: one node of the default plan held and pushed four times
// (7.8 s simulated at 1 ms steps: servo control, contacts, measurements), beside
// MuJoCo's bare step on the same model and state, so the controller's and the
// measurements' share is read from one run.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/physics/mujoco_model.hpp"
#include "stance/physics/plan_reference.hpp"
#include "stance/physics/plan_simulation.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/motion.hpp"
#include "stance/formats/plan_file.hpp"

namespace {

using namespace stance;

// The default scenario's plan as `stance simulate` reads it, and its MuJoCo model.
struct Setup {
  planner::Scenario scenario = stance::formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/default.yaml");
  collision::CollisionModel shapes = scenario.robot->collision;
  physics::PlanReference reference;
  std::unique_ptr<physics::MujocoModel> model;

  Setup() {
    planner::Plan plan = planner::planContacts(scenario);
    if (plan.motion.transitions.empty()) plan.motion = planner::planMotion(scenario, plan);
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("stance_bench_physics_" + std::to_string(::getpid()) + ".json")).string();
    stance::formats::writePlanJson(plan, scenario, path);
    const stance::formats::PlanFile file = stance::formats::readPlanFile(path);
    std::filesystem::remove(path);
    reference = physics::planReference(file, *scenario.robot);
    reference.nodes.resize(1);
    model = std::make_unique<physics::MujocoModel>(scenario.robot->model, shapes, reference.obstacles,
                                                   physics::contactPads(*scenario.robot));
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void nodeHoldAndPushes(benchmark::State& state) {
  const Setup& s = setup();
  physics::SimulationSettings settings;
  settings.motion = false;
  settings.threads = 1;
  const double simulated = settings.settleTime + 4 * (settings.pushDuration + settings.recoverTime);
  double runs = 0;
  for (auto _ : state) {
    const physics::SimulationReport report = physics::simulatePlan(*s.model, s.reference, settings);
    benchmark::DoNotOptimize(report.nodesHolding);
    ++runs;
  }
  state.counters["steps_per_second"] =
      benchmark::Counter(runs * simulated / settings.model.timestep, benchmark::Counter::kIsRate);
}

void bareStep(benchmark::State& state) {
  const Setup& s = setup();
  const mjModel* m = s.model->get();
  mjData* data = mj_makeData(m);
  long steps = 0;
  for (auto _ : state) {
    if (steps % 200 == 0) {  // back to the standing node before the unpowered robot sags far
      state.PauseTiming();
      s.model->setConfiguration(data, s.reference.nodes.front().q);
      state.ResumeTiming();
    }
    mj_step(m, data);
    ++steps;
  }
  mj_deleteData(data);
  state.counters["steps_per_second"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(nodeHoldAndPushes)->Name("NodeHoldAndPushes/stance")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(bareStep)->Name("Step/mujoco")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
