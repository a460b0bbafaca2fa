// PostureCatalogue/<solver>: the posture catalogue of issue 5 from perturbed starts
// (posture_instances.hpp), one pass per solver. The stance SQP solves every instance;
// IPOPT and SLSQP (up to 3000 iterations each, which makes their failures slow) the
// first kPeerPerturbations starts of each entry, and stance's subset_* counters are
// measured on exactly those instances for the comparison. Counters: the
// success rate over feasible instances, infeasible instances wrongly "solved",
// median, p95 and maximum thread CPU time per solve (all instances, and the planner-shaped
// transitions alone), and stance's most SQP iterations in one generation beside its
// iteration budget (PostureSettings::iterationBudget: what bounds a generation's worst
// case, at the most costly iteration seen, max_ms_per_iteration). After the run, a table per catalogue entry and solver, and the slowest instance.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "ipopt_adapter.hpp"
#include "nlopt_slsqp_adapter.hpp"
#include "posture_instances.hpp"
#include "posture_problem.hpp"

namespace stance::bench {
namespace {

constexpr int kPerturbations = 10;
constexpr int kPeerPerturbations = 3;

const planner::Scene& scene() {
  static const planner::Scene s = planner::makeScene(testing::hrp2c(), testing::catalogueEnvironment());
  return s;
}
const std::vector<PostureInstance>& instances() {
  static const std::vector<PostureInstance> all = makePostureInstances(scene(), kPerturbations, 7);
  return all;
}

// One catalogue entry's attempts by one solver.
struct Cell {
  int solved = 0, tried = 0;  // feasible instances
  std::vector<double> milliseconds, iterations;
  std::vector<std::string> failures;  // "perturbation k: message", feasible instances only
};
// entry -> solver -> cell
std::map<std::string, std::map<std::string, Cell>>& table() {
  static std::map<std::string, std::map<std::string, Cell>> t;
  return t;
}

double quantile(std::vector<double> values, double q) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const std::size_t i = std::min(values.size() - 1, static_cast<std::size_t>(q * (values.size() - 1) + 0.5));
  return values[i];
}

struct Tally {
  std::vector<double> times, transitionTimes;
  int feasible = 0, solved = 0, wronglySolved = 0, transitions = 0, transitionsSolved = 0, maxIterations = 0;
  double maxPerIteration = 0.0;  // s
  std::string slowest;  // "entry, start k: ms, iterations"

  void add(const PostureInstance& instance, const PostureAttempt& attempt) {
    if (times.empty() || attempt.seconds > *std::max_element(times.begin(), times.end())) {
      slowest = instance.entry + ", start " + std::to_string(instance.perturbation) + ": " +
                std::to_string(1e3 * attempt.seconds) + " ms, " + std::to_string(attempt.iterations) + " iterations";
    }
    maxIterations = std::max(maxIterations, attempt.iterations);
    if (attempt.iterations > 0) maxPerIteration = std::max(maxPerIteration, attempt.seconds / attempt.iterations);
    times.push_back(attempt.seconds);
    if (instance.transition) transitionTimes.push_back(attempt.seconds);
    if (!instance.feasible) {
      wronglySolved += attempt.solved;
      return;
    }
    ++feasible;
    solved += attempt.solved;
    transitions += instance.transition;
    transitionsSolved += instance.transition && attempt.solved;
  }
  void report(benchmark::State& state, const std::string& prefix) const {
    state.counters[prefix + "solves"] = static_cast<double>(times.size());
    state.counters[prefix + "success"] = feasible ? static_cast<double>(solved) / feasible : 0.0;
    state.counters[prefix + "infeasible_solved"] = wronglySolved;
    state.counters[prefix + "median_ms"] = 1e3 * quantile(times, 0.5);
    state.counters[prefix + "p95_ms"] = 1e3 * quantile(times, 0.95);
    state.counters[prefix + "max_ms"] = 1e3 * quantile(times, 1.0);
    state.counters[prefix + "max_iterations"] = maxIterations;
    if (!prefix.empty()) return;
    state.counters["max_ms_per_iteration"] = 1e3 * maxPerIteration;
    state.counters["transition_success"] = transitions ? static_cast<double>(transitionsSolved) / transitions : 0.0;
    state.counters["transition_median_ms"] = 1e3 * quantile(transitionTimes, 0.5);
    state.counters["transition_p95_ms"] = 1e3 * quantile(transitionTimes, 0.95);
  }
};

std::map<std::string, std::string>& slowestBySolver() {
  static std::map<std::string, std::string> slowest;
  return slowest;
}

template <class Solve>
void runCatalogue(benchmark::State& state, const std::string& solver, bool peer, Solve solve) {
  Tally all, subset;
  for (auto _ : state) {
    all = subset = Tally{};
    for (const PostureInstance& instance : instances()) {
      const bool inSubset = instance.perturbation < kPeerPerturbations;
      if (peer && !inSubset) continue;
      const PostureAttempt attempt = solve(instance);
      all.add(instance, attempt);
      if (inSubset) subset.add(instance, attempt);
      Cell& cell = table()[instance.entry][solver];
      cell.milliseconds.push_back(1e3 * attempt.seconds);
      cell.iterations.push_back(attempt.iterations);
      if (!instance.feasible) continue;
      cell.solved += attempt.solved;
      cell.tried += 1;
      if (!attempt.solved && !attempt.failure.empty())
        cell.failures.push_back("start " + std::to_string(instance.perturbation) + ": " + attempt.failure);
    }
  }
  all.report(state, "");
  if (!peer) subset.report(state, "subset_");
  slowestBySolver()[solver] = all.slowest;
}

void catalogueStance(benchmark::State& state) {
  planner::PostureGenerator generator(scene());
  state.counters["iteration_budget"] = planner::PostureSettings{}.iterationBudget;
  runCatalogue(state, "stance", false, [&](const PostureInstance& i) { return solveWithGenerator(generator, i); });
}

template <class Peer>
void cataloguePeer(benchmark::State& state, const char* name) {
  Peer peer;
  const planner::PostureSettings settings;
  planner::PostureProblem problem(scene(), settings);
  runCatalogue(state, name, true, [&](const PostureInstance& i) { return solveWithPeer(peer, problem, scene(), settings, i); });
}

void catalogueIpopt(benchmark::State& state) { cataloguePeer<IpoptAdapter>(state, "ipopt"); }
void catalogueSlsqp(benchmark::State& state) { cataloguePeer<NloptSlsqpAdapter>(state, "slsqp"); }

BENCHMARK(catalogueStance)->Name("PostureCatalogue/stance")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(catalogueIpopt)->Name("PostureCatalogue/ipopt")->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(catalogueSlsqp)->Name("PostureCatalogue/slsqp")->Iterations(1)->Unit(benchmark::kMillisecond);

void printTable() {
  if (table().empty()) return;
  std::vector<std::string> solvers;
  for (const auto& [entry, row] : table()) {
    for (const auto& [solver, cell] : row) {
      if (std::find(solvers.begin(), solvers.end(), solver) == solvers.end()) solvers.push_back(solver);
    }
  }
  std::printf("\nper catalogue entry and solver: solved / feasible instances, median ms, median iterations\n%-28s",
              "entry");
  for (const std::string& s : solvers) std::printf(" %24s", s.c_str());
  std::printf("\n");
  for (const auto& [entry, row] : table()) {
    std::printf("%-28s", entry.c_str());
    for (const std::string& s : solvers) {
      const auto it = row.find(s);
      if (it == row.end()) {
        std::printf(" %24s", "-");
      } else {
        const Cell& c = it->second;
        std::printf(" %5d/%-2d %8.2f ms %5.0f it", c.solved, c.tried, quantile(c.milliseconds, 0.5),
                    quantile(c.iterations, 0.5));
      }
    }
    std::printf("\n");
  }
  std::printf("\nthe slowest instance per solver\n");
  for (const auto& [solver, slowest] : slowestBySolver()) std::printf("%-8s %s\n", solver.c_str(), slowest.c_str());
  std::printf("\nfailures of feasible instances\n");
  for (const auto& [entry, row] : table()) {
    for (const auto& [solver, cell] : row) {
      for (const std::string& f : cell.failures) std::printf("%-28s %-8s %s\n", entry.c_str(), solver.c_str(), f.c_str());
    }
  }
}

}  // namespace
}  // namespace stance::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  stance::bench::printTable();
  return 0;
}
