#pragma once
// NLopt 2.7 (Debian libnlopt-dev) SLSQP: Kraft's sequential least-squares QP with a
// BFGS Hessian, through NLopt's C API (objective, equality and inequality
// m-constraints with gradients; NLopt's convention fc(x) <= 0, h(x) = 0 is stance's).
#include "solver_adapter.hpp"

namespace stance::bench {

class NloptSlsqpAdapter final : public SolverAdapter {
 public:
  const char* name() const override { return "slsqp"; }
  SolveOutcome solve(sqp::Problem& problem, const sqp::Vector& start) override;
};

}  // namespace stance::bench
