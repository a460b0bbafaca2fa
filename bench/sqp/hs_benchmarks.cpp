// HSnnn/<solver>: every transcribed Hock-Schittkowski problem solved from its
// standard start by every solver in solverAdapters(); counters say whether the known
// optimum was reached (see solver_adapter.hpp for the tolerances). After the run a
// table gives each solver's success count and median solve time.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <ostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hs_problems.hpp"
#include "solver_adapters.hpp"

namespace stance::bench {
namespace {

void solveHsProblem(benchmark::State& state, SolverAdapter* solver, sqp::hs::HsProblem* problem) {
  const sqp::Vector start = problem->start();
  SolveOutcome outcome;
  for (auto _ : state) {
    outcome = solver->solve(*problem, start);
    benchmark::DoNotOptimize(outcome.x.data());
  }
  const sqp::hs::OptimumCheck check = sqp::hs::checkAgainstOptimum(*problem, outcome.x);
  state.counters["solved"] = check.solved ? 1.0 : 0.0;
  state.counters["finished"] = outcome.finished ? 1.0 : 0.0;
  state.counters["iterations"] = outcome.iterations;
  state.counters["evaluations"] = outcome.evaluations;
  state.counters["exact_hessian"] = outcome.exactHessian ? 1.0 : 0.0;
  state.counters["f"] = check.objective;
  state.counters["f_error"] = check.objectiveError;
  state.counters["violation"] = check.maxViolation;
  if (!check.solved) state.SetLabel(outcome.status);
}

// Forwards to the reporter --benchmark_format asks for and keeps what the summary needs.
class SummaryReporter final : public benchmark::BenchmarkReporter {
 public:
  explicit SummaryReporter(benchmark::BenchmarkReporter* display) : display_(display) {}

  bool ReportContext(const Context& context) override {
    display_->SetOutputStream(&GetOutputStream());
    display_->SetErrorStream(&GetErrorStream());
    return display_->ReportContext(context);
  }

  void ReportRuns(const std::vector<Run>& runs) override {
    display_->ReportRuns(runs);
    for (const Run& run : runs) {
      const std::string name = run.benchmark_name();
      const auto slash = name.find('/');
      const auto solved = run.counters.find("solved");
      if (name.rfind("HS", 0) != 0 || slash == std::string::npos || solved == run.counters.end()) continue;
      if (run.run_type != Run::RT_Iteration) continue;
      Entry& entry = solvers_[name.substr(slash + 1)];
      // Time per solve, in seconds.
      const double toSeconds = 1.0 / benchmark::GetTimeUnitMultiplier(run.time_unit);
      entry.realSeconds.push_back(run.GetAdjustedRealTime() * toSeconds);
      entry.cpuSeconds.push_back(run.GetAdjustedCPUTime() * toSeconds);
      entry.solved += solved->second.value > 0.5 ? 1 : 0;
      const auto exact = run.counters.find("exact_hessian");
      entry.exactHessian += exact != run.counters.end() && exact->second.value > 0.5 ? 1 : 0;
    }
  }

  void Finalize() override {
    display_->Finalize();
    if (solvers_.empty() || printed_) return;
    printed_ = true;
    // Keep machine-readable output clean: the table goes to stdout only for the console format.
    std::ostream& out =
        dynamic_cast<benchmark::ConsoleReporter*>(display_) != nullptr ? GetOutputStream() : GetErrorStream();
    char line[160];
    out << "\nHock-Schittkowski summary (solved = known optimum reached; median over all problems)\n";
    std::snprintf(line, sizeof line, "%-13s %8s %10s %18s %18s %16s\n", "solver", "solved", "problems",
                  "median real time", "median CPU time", "exact Hessian on");
    out << line;
    for (auto& [solver, entry] : solvers_) {
      std::snprintf(line, sizeof line, "%-13s %8d %10zu %15.1f us %15.1f us %16d\n", solver.c_str(), entry.solved,
                    entry.realSeconds.size(), median(entry.realSeconds) * 1e6, median(entry.cpuSeconds) * 1e6,
                    entry.exactHessian);
      out << line;
    }
    out.flush();
  }

 private:
  static double median(std::vector<double> t) {
    std::sort(t.begin(), t.end());
    const std::size_t k = t.size() / 2;
    return t.size() % 2 == 1 ? t[k] : 0.5 * (t[k - 1] + t[k]);
  }

  struct Entry {
    std::vector<double> realSeconds, cpuSeconds;
    int solved = 0;
    int exactHessian = 0;  // problems solved with the problem's Hessian (else quasi-Newton)
  };
  benchmark::BenchmarkReporter* display_;
  std::map<std::string, Entry> solvers_;
  bool printed_ = false;
};

}  // namespace
}  // namespace stance::bench

int main(int argc, char** argv) {
  using namespace stance;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  std::vector<std::unique_ptr<bench::SolverAdapter>> solvers = bench::solverAdapters();
  std::vector<std::unique_ptr<sqp::hs::HsProblem>> problems = sqp::hs::allProblems();
  for (auto& problem : problems) {
    for (auto& solver : solvers) {
      const std::string name = problem->name() + "/" + solver->name();
      benchmark::RegisterBenchmark(name.c_str(), bench::solveHsProblem, solver.get(), problem.get())
          ->Unit(benchmark::kMicrosecond);
    }
  }
  bench::registerQp36Benchmarks();

  std::unique_ptr<benchmark::BenchmarkReporter> display(benchmark::CreateDefaultDisplayReporter());
  bench::SummaryReporter reporter(display.get());
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
