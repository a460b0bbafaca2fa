// The motion between stances: transitions per second on the shipped scenarios' plans
// (planned once, outside the timing), with 1 and 2 threads, and the motion's time
// against the search's (target: the whole motion of a plan in less time than its
// search).
#include <benchmark/benchmark.h>

#include <string>
#include <utility>

#include "stance/formats/scenario_file.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/motion.hpp"

namespace {

using namespace stance::planner;

void motionOfPlan(benchmark::State& state, const std::string& name, int threads) {
  Scenario scenario = stance::formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
  // The search alone (transition postures checked), against which the motion is timed;
  // by default the search makes the motion itself (the same one where no step fails).
  scenario.planner.transitions = TransitionCheck::KeyPostures;
  const Plan plan = planContacts(scenario);
  if (!plan.statistics.success) {
    state.SkipWithError("the scenario does not plan");
    return;
  }
  MotionSettings settings;
  settings.threads = threads;
  double transitions = 0, complete = 0, samples = 0, runs = 0, seconds = 0;
  for (auto _ : state) {
    const Motion motion = planMotion(scenario, plan, settings);
    transitions += static_cast<double>(motion.transitions.size());
    for (const Transition& t : motion.transitions) {
      complete += t.ok;
      samples += static_cast<double>(t.samples.size());
    }
    seconds += motion.seconds;
    ++runs;
    benchmark::DoNotOptimize(motion.transitions.data());
  }
  state.counters["transitions_per_second"] = benchmark::Counter(transitions, benchmark::Counter::kIsRate);
  state.counters["transitions_made"] = complete / transitions;
  state.counters["samples"] = samples / runs;
  // Motion time over the search's (same threads; below 1: the motion costs less).
  state.counters["motion_over_search"] = seconds / runs / plan.statistics.seconds;
}

}  // namespace

int main(int argc, char** argv) {
  const std::pair<const char*, const char*> scenarios[] = {
      {"default", "Default"}, {"walk_flat", "WalkFlat"}, {"stairs", "Stairs"},
      {"under_table", "UnderTable"}, {"sit_glass", "SitGlass"}};
  for (const auto& [file, name] : scenarios) {
    for (const int threads : {1, 2}) {
      const std::string title = std::string("MotionOfPlan") + name + "/stance_threads" + std::to_string(threads);
      benchmark::RegisterBenchmark(title.c_str(),
                                   [file = std::string(file), threads](benchmark::State& state) {
                                     motionOfPlan(state, file, threads);
                                   })
          ->Unit(benchmark::kMillisecond)
          ->UseRealTime();
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
