#pragma once
// One interface over the solvers compared on the Hock-Schittkowski set (stance's SQP,
// IPOPT, NLopt SLSQP), so the benchmark loop is written once.
//
// Comparable tolerances. Each solver stops on its own criterion, set as close to the
// same target as its options allow:
//   stance  : stationarity 1e-6 scaled by max(1, ||grad f||) (its default), constraints 1e-8
//             (tests/sqp/hs_solver_settings.hpp)
//   IPOPT   : tol = 1e-6 (its scaled NLP error, as stance's stationarity), constr_viol_tol = 1e-8,
//             compl_inf_tol = 1e-8
//   SLSQP   : xtol_rel = 1e-10 (no ftol: see nlopt_slsqp_adapter.cpp), constraint tolerance 1e-8 per row
// All three get at most kMaxIterations iterations (SLSQP: kMaxEvaluations evaluations).
// Success is judged afterwards, identically for all, by hs::checkAgainstOptimum:
// |f - f*| <= max(1e-6 |f*|, 1e-8) and every bound and constraint violated by <= 1e-6.
#include <stance/sqp/problem.hpp>

#include <string>

namespace stance::bench {

inline constexpr double kStationarityTolerance = 1e-6;
inline constexpr double kConstraintTolerance = 1e-8;
inline constexpr int kMaxIterations = 3000;
inline constexpr int kMaxEvaluations = 10000;

struct SolveOutcome {
  bool finished = false;  // the solver itself reported success
  sqp::Vector x;
  int iterations = 0;
  int evaluations = 0;    // calls into Problem::evaluate
  bool exactHessian = false;  // the problem's Hessian was used (else a quasi-Newton model)
  std::string status;
};

class SolverAdapter {
 public:
  virtual ~SolverAdapter() = default;
  virtual const char* name() const = 0;
  virtual SolveOutcome solve(sqp::Problem& problem, const sqp::Vector& start) = 0;
};

}  // namespace stance::bench
