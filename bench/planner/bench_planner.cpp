// Planner throughput: nodes and posture generations per second on the shipped
// scenarios, with 1 and 2 threads (the plan is the same for both).
#include <benchmark/benchmark.h>

#include <string>

#include "stance/planner/contact_planner.hpp"

namespace {

using namespace stance::planner;

void planScenario(benchmark::State& state, const std::string& name, int threads) {
  Scenario scenario = loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  scenario.planner.threads = threads;
  double nodes = 0, generations = 0, successes = 0, runs = 0, busy = 0, wall = 0;
  for (auto _ : state) {
    const Plan plan = planContacts(scenario);
    nodes += plan.statistics.nodesGenerated;
    generations += plan.statistics.postureGenerations;
    successes += plan.statistics.success ? 1 : 0;
    ++runs;
    busy += plan.statistics.workerSeconds;
    wall += plan.statistics.seconds * plan.statistics.threads;
    benchmark::DoNotOptimize(plan.nodes.data());
  }
  state.counters["nodes_per_second"] = benchmark::Counter(nodes, benchmark::Counter::kIsRate);
  state.counters["generations_per_second"] = benchmark::Counter(generations, benchmark::Counter::kIsRate);
  state.counters["success"] = successes / runs;
  state.counters["nodes"] = nodes / runs;
  // How busy the workers were: the scheduler's share of the speed-up, which the
  // host's cores (here two of unequal speed) do not change.
  state.counters["busy"] = wall > 0 ? busy / wall : 0.0;
}

// The optional tail goes on each registration: the paper's two experiments plan for
// seconds, so they run once per thread count (`->Iterations(1)`).
#define STANCE_PLAN_BENCHMARK(Operation, file, ...)                                                   \
  BENCHMARK_CAPTURE(planScenario, stance_threads1, std::string(file), 1)                            \
      ->Name(#Operation "/stance_threads1")->Unit(benchmark::kMillisecond)->UseRealTime() __VA_ARGS__; \
  BENCHMARK_CAPTURE(planScenario, stance_threads2, std::string(file), 2)                            \
      ->Name(#Operation "/stance_threads2")->Unit(benchmark::kMillisecond)->UseRealTime() __VA_ARGS__;

STANCE_PLAN_BENCHMARK(PlanDefault, "default")
STANCE_PLAN_BENCHMARK(PlanWalkFlat, "walk_flat")
STANCE_PLAN_BENCHMARK(PlanStairs, "stairs")
STANCE_PLAN_BENCHMARK(PlanUnderTable, "under_table", ->Iterations(1))
STANCE_PLAN_BENCHMARK(PlanSitGlass, "sit_glass", ->Iterations(1))

}  // namespace

BENCHMARK_MAIN();
