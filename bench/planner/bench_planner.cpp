// Planner throughput: nodes and posture generations per second on the shipped
// scenarios, with 1 and 2 threads (the plan is the same for both).
#include <benchmark/benchmark.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <stop_token>
#include <thread>
#include <vector>

#include "stance/formats/scenario_file.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/posture_batch.hpp"
#include "stance/planner/potential.hpp"

namespace {

using namespace stance::planner;

void planScenario(benchmark::State& state, const std::string& name, int threads) {
  Scenario scenario = stance::formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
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

// The generator's throughput on a scenario's own generations: each step of its plan
// (planned once, on one thread) generated again from its father's witness, all steps
// as one batch over 1 or 2 threads. A chain-shaped search (the walks, the stairs) has
// one generation at a time to give the cores; this is what its generations reach
// when there is work for both.
std::vector<PostureRequest> planSteps(const Scenario& scenario, const Plan& plan, const GuidePotential& potential) {
  std::vector<PostureRequest> steps;
  for (std::size_t i = 1; i < plan.nodes.size(); ++i) {
    const ContactSet& father = plan.nodes[i - 1].contacts;
    PostureRequest r;
    for (Contact c : plan.nodes[i].contacts) {
      c.fixed = std::any_of(father.begin(), father.end(), [&](const Contact& f) { return f.sameSurfaces(c); });
      r.contacts.push_back(c);  // a held contact keeps its placement: the father's
    }
    r.tasks = scenario.tasks;
    r.start = r.reference = plan.nodes[i - 1].q;
    r.criterion = &potential;
    steps.push_back(std::move(r));
  }
  return steps;
}

// A scenario's plan steps, planned once per process (Google Benchmark calls a
// benchmark function several times while it sizes the iteration count).
struct PlanSteps {
  Scenario scenario;
  std::unique_ptr<GuidePotential> potential;  // the steps' criterion: kept in place
  std::vector<PostureRequest> steps;
};

const PlanSteps* planStepsOf(const std::string& name) {
  static std::map<std::string, std::unique_ptr<PlanSteps>> prepared;
  std::unique_ptr<PlanSteps>& entry = prepared[name];
  if (!entry) {
    entry = std::make_unique<PlanSteps>();
    entry->scenario = stance::formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
    entry->scenario.planner.threads = 1;
    const Plan plan = planContacts(entry->scenario);
    if (!plan.statistics.success) return nullptr;
    entry->potential = std::make_unique<GuidePotential>(entry->scenario.robot->model, entry->scenario.guide,
                                                        entry->scenario.potential);
    entry->steps = planSteps(entry->scenario, plan, *entry->potential);
  }
  return entry->steps.empty() ? nullptr : entry.get();
}

void generatePlanSteps(benchmark::State& state, const std::string& name, int threads) {
  const PlanSteps* prepared = planStepsOf(name);
  if (!prepared) {
    state.SkipWithError("the scenario did not plan");
    return;
  }
  const Scenario& scenario = prepared->scenario;
  const std::vector<PostureRequest>& steps = prepared->steps;
  double generations = 0, solved = 0;
  for (auto _ : state) {
    const std::vector<PostureResult> results = generatePostures(scenario.scene, scenario.posture, steps, threads);
    generations += static_cast<double>(results.size());
    solved += static_cast<double>(std::count_if(results.begin(), results.end(), [](const PostureResult& r) {
      return r.status == PostureStatus::Solved;
    }));
  }
  state.counters["generations_per_second"] = benchmark::Counter(generations, benchmark::Counter::kIsRate);
  state.counters["steps"] = static_cast<double>(steps.size());
  state.counters["solved"] = generations > 0 ? solved / generations : 0.0;
}

#define STANCE_STEPS_BENCHMARK(Operation, file)                                                              \
  BENCHMARK_CAPTURE(generatePlanSteps, stance_threads1, std::string(file), 1)                               \
      ->Name(#Operation "/stance_threads1")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);    \
  BENCHMARK_CAPTURE(generatePlanSteps, stance_threads2, std::string(file), 2)                               \
      ->Name(#Operation "/stance_threads2")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(0.5);

STANCE_STEPS_BENCHMARK(GeneratePlanStepsDefault, "default")
STANCE_STEPS_BENCHMARK(GeneratePlanStepsWalkFlat, "walk_flat")
STANCE_STEPS_BENCHMARK(GeneratePlanStepsStairs, "stairs")
STANCE_STEPS_BENCHMARK(GeneratePlanStepsUnderTable, "under_table")
STANCE_STEPS_BENCHMARK(GeneratePlanStepsSitGlass, "sit_glass")

}  // namespace

// How soon a search ends once stopped from another thread (PlanControl::stop): the
// time from the request to planContacts' return, the stop requested at a different
// moment of the search each iteration (50 to 450 ms in). Target: under 50 ms.
void cancelLatency(benchmark::State& state, const std::string& name) {
  const Scenario scenario = stance::formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  using Clock = std::chrono::steady_clock;
  double worst = 0.0;
  int iteration = 0;
  for (auto _ : state) {
    std::stop_source source;
    PlanControl control;
    control.stop = source.get_token();
    Plan plan;
    std::jthread search([&] { plan = planContacts(scenario, control); });
    std::this_thread::sleep_for(std::chrono::milliseconds(50 + (iteration++ * 73) % 400));
    const auto requested = Clock::now();
    source.request_stop();
    search.join();
    const double latency = std::chrono::duration<double>(Clock::now() - requested).count();
    state.SetIterationTime(latency);
    worst = std::max(worst, latency);
    if (plan.statistics.stopReason != StopReason::Cancelled && !plan.statistics.success) {
      state.SkipWithError("the search ended otherwise");
      return;
    }
  }
  state.counters["worst_ms"] = worst * 1e3;
}
BENCHMARK_CAPTURE(cancelLatency, under_table, std::string("under_table"))
    ->Name("CancelLatency/stance_under_table")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(20);
BENCHMARK_CAPTURE(cancelLatency, sit_glass, std::string("sit_glass"))
    ->Name("CancelLatency/stance_sit_glass")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(20);

// How far past PlannerSettings::maxSeconds a search returns (the deadline interrupts
// the generations under way). Target: within 5 % or 50 ms.
void timeLimitOvershoot(benchmark::State& state, const std::string& name, double limit) {
  Scenario scenario = stance::formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  scenario.planner.maxSeconds = limit;
  double worst = 0.0;
  for (auto _ : state) {
    const Plan plan = planContacts(scenario);
    if (plan.statistics.stopReason != StopReason::TimeLimit) {
      state.SkipWithError("the search ended before its time limit");
      return;
    }
    const double over = plan.statistics.seconds - limit;
    state.SetIterationTime(std::max(over, 0.0));
    worst = std::max(worst, over);
  }
  state.counters["worst_ms"] = worst * 1e3;
}
BENCHMARK_CAPTURE(timeLimitOvershoot, under_table, std::string("under_table"), 1.0)
    ->Name("TimeLimitOvershoot/stance_under_table_1s")->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(5);

BENCHMARK_MAIN();
