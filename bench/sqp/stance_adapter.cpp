#include "stance_adapter.hpp"

namespace stance::bench {

StanceAdapter::StanceAdapter(const char* name, const sqp::Settings& settings) : name_(name), solver_(settings) {}

SolveOutcome StanceAdapter::solve(sqp::Problem& problem, const sqp::Vector& start) {
  const sqp::Result& result = solver_.solve(problem, start);
  SolveOutcome outcome;
  outcome.finished = result.status == sqp::Status::Converged;
  outcome.x = result.x;
  outcome.iterations = result.iterations;
  outcome.evaluations = result.functionEvaluations;
  outcome.status = sqp::toString(result.status);
  outcome.exactHessian = result.exactHessianIterations > 0;
  return outcome;
}

}  // namespace stance::bench
