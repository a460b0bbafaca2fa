// Planner throughput: nodes and posture generations per second on the shipped
// scenarios, with 1 and 2 threads (the plan is the same for both).
#include <benchmark/benchmark.h>
#include <sched.h>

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

// The same one-thread plan pinned to each core in turn. Shared hosts' virtual cores
// need not be equally fast (seen here: one 37 % slower than the other for an hour),
// so a 1 -> 2 thread ratio is read against these: with cores of speeds 1/t0 and
// 1/t1, two threads can at best reach t0 t1 / (t0 + t1).
void planPinned(benchmark::State& state, int core) {
  cpu_set_t previous, pinned;
  if (sched_getaffinity(0, sizeof previous, &previous) != 0 || !CPU_ISSET(core, &previous)) {
    state.SkipWithError("core not available to this process");
    return;
  }
  CPU_ZERO(&pinned);
  CPU_SET(core, &pinned);
  sched_setaffinity(0, sizeof pinned, &pinned);
  planScenario(state, "stairs", 1);
  sched_setaffinity(0, sizeof previous, &previous);
}
BENCHMARK_CAPTURE(planPinned, core0, 0)->Name("PlanStairsPinned/stance_core0")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(planPinned, core1, 1)->Name("PlanStairsPinned/stance_core1")->Unit(benchmark::kMillisecond)->UseRealTime();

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
