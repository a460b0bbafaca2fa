#pragma once
// The stance SQP settings used on the Hock-Schittkowski set, by tests/sqp/hs_solve_test.cpp
// and by bench/sqp (so the test and the benchmark judge the same solver).
// Stationarity and complementarity keep the solver's defaults (1e-6, scaled by
// max(1, ||grad f||)); the constraints are held to 1e-8 like IPOPT's constr_viol_tol
// and SLSQP's per-row tolerance in bench/sqp/solver_adapter.hpp. The result itself
// is judged by hs::checkAgainstOptimum, identically for every solver.
// The quasi-Newton model, as SLSQP: with the exact Hessian (bench row stance_exact,
// sqp/README.md) HS002 goes to the local minimum of its valley nearest the start.
#include <stance/sqp/solver.hpp>

namespace stance::sqp::hs {

inline Settings hsSolverSettings() {
  Settings settings;
  settings.maxIterations = 3000;
  settings.feasibilityTolerance = 1e-8;
  settings.hessian = HessianMode::QuasiNewton;
  return settings;
}

}  // namespace stance::sqp::hs
