#include "stance_adapter.hpp"

#include "hs_solver_settings.hpp"

namespace stance::bench {

StanceAdapter::StanceAdapter() : solver_(sqp::hs::hsSolverSettings()) {}

SolveOutcome StanceAdapter::solve(sqp::Problem& problem, const sqp::Vector& start) {
  const sqp::Result& result = solver_.solve(problem, start);
  SolveOutcome outcome;
  outcome.finished = result.status == sqp::Status::Converged;
  outcome.x = result.x;
  outcome.iterations = result.iterations;
  outcome.evaluations = result.functionEvaluations;
  outcome.status = sqp::toString(result.status);
  return outcome;
}

}  // namespace stance::bench
