#pragma once
// IPOPT 3.11 (Debian coinor-libipopt-dev) through its C++ TNLP interface.
// Exact Hessian when the problem provides one (Problem::hasHessian, e.g. HS071),
// otherwise IPOPT's limited-memory quasi-Newton Hessian (hessian_approximation =
// limited-memory). Linear solver: MUMPS, as Debian builds it.
#include <memory>

#include "solver_adapter.hpp"

namespace stance::bench {

class IpoptAdapter final : public SolverAdapter {
 public:
  IpoptAdapter();
  ~IpoptAdapter() override;
  const char* name() const override { return "ipopt"; }
  SolveOutcome solve(sqp::Problem& problem, const sqp::Vector& start) override;

 private:
  struct Application;
  std::unique_ptr<Application> application_;
};

}  // namespace stance::bench
