#pragma once
// The stance SQP settings used on the Hock-Schittkowski set, by tests/sqp/hs_solve_test.cpp
// and by bench/sqp (so the test and the benchmark judge the same solver). The
// tolerances match what IPOPT and SLSQP are given in bench/sqp/solver_adapter.hpp.
#include <stance/sqp/solver.hpp>

namespace stance::sqp::hs {

inline Settings hsSolverSettings() {
  Settings settings;
  settings.maxIterations = 3000;
  settings.optimalityTolerance = 1e-8;
  settings.feasibilityTolerance = 1e-8;
  settings.complementarityTolerance = 1e-8;
  return settings;
}

}  // namespace stance::sqp::hs
