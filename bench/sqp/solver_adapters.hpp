#pragma once
// The solvers bench_sqp compares, and the QP36 registration (qp36_benchmarks.cpp).
#include <memory>
#include <vector>

#include "solver_adapter.hpp"

namespace stance::bench {

// stance's SQP (when built), IPOPT, NLopt SLSQP, in that order.
std::vector<std::unique_ptr<SolverAdapter>> solverAdapters();

void registerQp36Benchmarks();

}  // namespace stance::bench
