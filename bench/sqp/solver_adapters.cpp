#include "solver_adapters.hpp"

#include "ipopt_adapter.hpp"
#include "nlopt_slsqp_adapter.hpp"
#ifdef STANCE_BENCH_HAS_SQP_SOLVER
#include "hs_solver_settings.hpp"
#include "stance_adapter.hpp"
#endif

namespace stance::bench {

std::vector<std::unique_ptr<SolverAdapter>> solverAdapters() {
  std::vector<std::unique_ptr<SolverAdapter>> solvers;
#ifdef STANCE_BENCH_HAS_SQP_SOLVER
  solvers.push_back(std::make_unique<StanceAdapter>("stance", sqp::hs::hsSolverSettings()));
  sqp::Settings exact = sqp::hs::hsSolverSettings();
  exact.hessian = sqp::HessianMode::Automatic;
  solvers.push_back(std::make_unique<StanceAdapter>("stance_exact", exact));
#endif
  solvers.push_back(std::make_unique<IpoptAdapter>());
  solvers.push_back(std::make_unique<NloptSlsqpAdapter>());
  return solvers;
}

}  // namespace stance::bench
