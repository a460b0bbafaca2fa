#pragma once
// stance::sqp::Solver with the settings the HS tests use (tests/sqp/hs_solver_settings.hpp):
// "stance" with the quasi-Newton model, "stance_exact" with the problem's exact Hessian
// where it has one (HessianMode::Automatic).
#include <stance/sqp/solver.hpp>

#include "solver_adapter.hpp"

namespace stance::bench {

class StanceAdapter final : public SolverAdapter {
 public:
  StanceAdapter(const char* name, const sqp::Settings& settings);
  const char* name() const override { return name_; }
  SolveOutcome solve(sqp::Problem& problem, const sqp::Vector& start) override;

 private:
  const char* name_;
  sqp::Solver solver_;  // reused: a solve with the same sizes allocates nothing
};

}  // namespace stance::bench
