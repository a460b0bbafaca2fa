#include "evaluation_cache.hpp"

#include <algorithm>
#include <cmath>

namespace stance::bench {

EvaluationCache::EvaluationCache(sqp::Problem& problem) : problem_(problem), dims_(problem.dimensions()) {
  values_.resize(dims_);
  x_.setZero(dims_.variables);
}

const sqp::Evaluation* EvaluationCache::at(const double* x, bool derivatives) {
  const bool samePoint = valid_ && std::equal(x, x + dims_.variables, x_.data());
  if (samePoint && (hasDerivatives_ || !derivatives)) return &values_;
  std::copy(x, x + dims_.variables, x_.data());
  ++evaluations_;
  bool ok = false;
  try {
    ok = problem_.evaluate(x_, derivatives, values_);
  } catch (...) {
    ok = false;
  }
  ok = ok && std::isfinite(values_.objective) && values_.equalities.allFinite() && values_.inequalities.allFinite();
  if (ok && derivatives) {
    ok = values_.objectiveGradient.allFinite() && values_.equalityJacobian.allFinite() &&
         values_.inequalityJacobian.allFinite();
  }
  valid_ = ok;
  hasDerivatives_ = ok && derivatives;
  return ok ? &values_ : nullptr;
}

}  // namespace stance::bench
