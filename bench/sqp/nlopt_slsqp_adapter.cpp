#include "nlopt_slsqp_adapter.hpp"

#include <nlopt.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "evaluation_cache.hpp"

namespace stance::bench {

namespace {

// NLopt callbacks cannot fail softly; on an evaluation error they force a stop and
// report a NaN, which NLopt turns into NLOPT_FORCED_STOP.
struct Callbacks {
  EvaluationCache cache;
  nlopt_opt optimizer;

  static double objective(unsigned, const double* x, double* gradient, void* data) {
    auto& self = *static_cast<Callbacks*>(data);
    const sqp::Evaluation* e = self.cache.at(x, gradient != nullptr);
    if (e == nullptr) {
      nlopt_force_stop(self.optimizer);
      return HUGE_VAL;
    }
    if (gradient != nullptr) std::copy(e->objectiveGradient.begin(), e->objectiveGradient.end(), gradient);
    return e->objective;
  }

  // Jacobians are row-major, exactly NLopt's m x n gradient layout.
  template <bool kEqualities>
  static void constraints(unsigned m, double* result, unsigned n, const double* x, double* gradient, void* data) {
    auto& self = *static_cast<Callbacks*>(data);
    const sqp::Evaluation* e = self.cache.at(x, gradient != nullptr);
    if (e == nullptr) {
      nlopt_force_stop(self.optimizer);
      std::fill(result, result + m, HUGE_VAL);
      return;
    }
    const sqp::Vector& values = kEqualities ? e->equalities : e->inequalities;
    const sqp::RowMatrix& jacobian = kEqualities ? e->equalityJacobian : e->inequalityJacobian;
    std::copy(values.begin(), values.end(), result);
    if (gradient != nullptr) std::copy(jacobian.data(), jacobian.data() + std::size_t{m} * n, gradient);
  }
};

}  // namespace

SolveOutcome NloptSlsqpAdapter::solve(sqp::Problem& problem, const sqp::Vector& start) {
  const sqp::Dimensions d = problem.dimensions();
  const auto n = static_cast<unsigned>(d.variables);
  Callbacks callbacks{EvaluationCache(problem), nlopt_create(NLOPT_LD_SLSQP, n)};
  nlopt_opt opt = callbacks.optimizer;

  sqp::Vector lower(d.variables), upper(d.variables);
  problem.bounds(lower, upper);
  nlopt_set_lower_bounds(opt, lower.data());
  nlopt_set_upper_bounds(opt, upper.data());
  nlopt_set_min_objective(opt, &Callbacks::objective, &callbacks);
  const std::vector<double> equalityTolerance(d.equalities, kConstraintTolerance);
  const std::vector<double> inequalityTolerance(d.inequalities, kConstraintTolerance);
  if (d.equalities > 0) {
    nlopt_add_equality_mconstraint(opt, d.equalities, &Callbacks::constraints<true>, &callbacks,
                                   equalityTolerance.data());
  }
  if (d.inequalities > 0) {
    nlopt_add_inequality_mconstraint(opt, d.inequalities, &Callbacks::constraints<false>, &callbacks,
                                     inequalityTolerance.data());
  }
  // Stop on the step only: an ftol criterion ends SLSQP early wherever f is flat or
  // constant (HS008 has f = -1) and lost it more HS problems than it saved time.
  nlopt_set_xtol_rel(opt, 1e-10);
  nlopt_set_maxeval(opt, kMaxEvaluations);

  // NLopt rejects a start outside the bounds; several published starts are, so project.
  SolveOutcome outcome;
  outcome.x = start.cwiseMax(lower).cwiseMin(upper);
  double objective = 0.0;
  const nlopt_result status = nlopt_optimize(opt, outcome.x.data(), &objective);
  outcome.finished = status > 0;
  outcome.status = nlopt_result_to_string(status);
  outcome.evaluations = callbacks.cache.evaluations();
  outcome.iterations = nlopt_get_numevals(opt);
  nlopt_destroy(opt);
  return outcome;
}

}  // namespace stance::bench
