#pragma once
// Peers ask for the objective, its gradient, the constraints and their Jacobian in
// separate callbacks at the same x; this evaluates the Problem once per point.
#include <stance/sqp/problem.hpp>

namespace stance::bench {

class EvaluationCache {
 public:
  explicit EvaluationCache(sqp::Problem& problem);

  // Values at x (and derivatives when asked); nullptr when the problem cannot be
  // evaluated there or returns non-finite numbers.
  const sqp::Evaluation* at(const double* x, bool derivatives);

  const sqp::Dimensions& dimensions() const { return dims_; }
  int evaluations() const { return evaluations_; }

 private:
  sqp::Problem& problem_;
  sqp::Dimensions dims_;
  sqp::Evaluation values_;
  sqp::Vector x_;
  bool valid_ = false;
  bool hasDerivatives_ = false;
  int evaluations_ = 0;
};

}  // namespace stance::bench
