// QP36/stance_sparse/<m> and QP36/stance_dense/<m>: the stance QP solver, cold start,
// on the humanoid-shaped QP of issue 4 (n = 36, 30 equality rows, m inequality rows,
// bounds; every row touches the 6 free-flyer columns and one limb chain), with its
// KKT system forced onto the SuiteSparse LDL path or the dense Eigen path.
#include <benchmark/benchmark.h>

#include <stance/sqp/qp.hpp>
#include <stance/sqp/test_problems.hpp>

#include "solver_adapters.hpp"

namespace stance::bench {

namespace {

constexpr int kVariables = 36;
constexpr int kEqualities = 30;

void solveQp36(benchmark::State& state, sqp::KktBackend backend) {
  const int inequalities = static_cast<int>(state.range(0));
  const sqp::OwnedQp qp = sqp::makeHumanoidLikeQp(kVariables, kEqualities, inequalities, 1);
  sqp::QpSettings settings;
  settings.kktBackend = backend;
  sqp::QpSolver solver(kVariables, kEqualities, inequalities, settings);
  const sqp::QpProblem view = qp.view();
  for (auto _ : state) {
    const sqp::QpResult& result = solver.solve(view);
    benchmark::DoNotOptimize(result.objective);
  }
  const sqp::QpResult& result = solver.result();
  state.counters["solved"] = result.status == sqp::QpStatus::Solved ? 1.0 : 0.0;
  state.counters["iterations"] = result.iterations;
  state.counters["active"] = result.activeCount;
  state.counters["sparse_kkt"] = result.usedSparseKkt ? 1.0 : 0.0;
}

}  // namespace

void registerQp36Benchmarks() {
  benchmark::RegisterBenchmark("QP36/stance_sparse", solveQp36, sqp::KktBackend::Sparse)
      ->Arg(100)
      ->Arg(300)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("QP36/stance_dense", solveQp36, sqp::KktBackend::Dense)
      ->Arg(100)
      ->Arg(300)
      ->Unit(benchmark::kMicrosecond);
}

}  // namespace stance::bench
