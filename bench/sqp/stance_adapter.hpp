#pragma once
// stance::sqp::Solver with the settings the HS tests use (tests/sqp/hs_solver_settings.hpp).
#include <stance/sqp/solver.hpp>

#include "solver_adapter.hpp"

namespace stance::bench {

class StanceAdapter final : public SolverAdapter {
 public:
  StanceAdapter();
  const char* name() const override { return "stance"; }
  SolveOutcome solve(sqp::Problem& problem, const sqp::Vector& start) override;

 private:
  sqp::Solver solver_;  // reused: a solve with the same sizes allocates nothing
};

}  // namespace stance::bench
