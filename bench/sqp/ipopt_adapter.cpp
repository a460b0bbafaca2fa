#include "ipopt_adapter.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>

#include "evaluation_cache.hpp"

namespace stance::bench {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// IPOPT's "infinite" bound; anything beyond nlp_upper_bound_inf (1e19) is treated as none.
constexpr double kIpoptInfinity = 2e19;

double finiteOr(double bound) {
  return std::isfinite(bound) ? bound : std::copysign(kIpoptInfinity, bound);
}

// g(x) = [c_E(x); c_I(x)] with bounds [0, 0] and (-inf, 0].
class ProblemTnlp final : public Ipopt::TNLP {
 public:
  ProblemTnlp(sqp::Problem& problem, const sqp::Vector& start, SolveOutcome& outcome)
      : problem_(problem), cache_(problem), start_(start), outcome_(outcome) {
    const sqp::Dimensions& d = cache_.dimensions();
    const sqp::JacobianStructure structure = problem.jacobianStructure();
    if (structure.isDense()) {
      for (int i = 0; i < d.equalities + d.inequalities; ++i) {
        for (int j = 0; j < d.variables; ++j) nonzeros_.emplace_back(i, j);
      }
    } else {
      nonzeros_ = structure.nonzeros;
    }
    if (problem.hasHessian()) {
      hessian_.setZero(d.variables, d.variables);
      lambdaE_.setZero(d.equalities);
      lambdaI_.setZero(d.inequalities);
    }
  }

  int evaluations() const { return cache_.evaluations(); }

  bool get_nlp_info(Index& n, Index& m, Index& nnzJacobian, Index& nnzHessian, IndexStyleEnum& style) override {
    const sqp::Dimensions& d = cache_.dimensions();
    n = d.variables;
    m = d.equalities + d.inequalities;
    nnzJacobian = static_cast<Index>(nonzeros_.size());
    nnzHessian = problem_.hasHessian() ? n * (n + 1) / 2 : 0;
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* xLower, Number* xUpper, Index m, Number* gLower, Number* gUpper) override {
    sqp::Vector lower(n), upper(n);
    problem_.bounds(lower, upper);
    for (Index i = 0; i < n; ++i) {
      xLower[i] = finiteOr(lower[i]);
      xUpper[i] = finiteOr(upper[i]);
    }
    const int me = cache_.dimensions().equalities;
    for (Index i = 0; i < m; ++i) {
      gLower[i] = i < me ? 0.0 : -kIpoptInfinity;
      gUpper[i] = 0.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool initX, Number* x, bool initZ, Number*, Number*, Index, bool initLambda,
                          Number*) override {
    if (initZ || initLambda || !initX) return false;
    std::copy(start_.data(), start_.data() + n, x);
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& objective) override {
    const sqp::Evaluation* e = cache_.at(x, false);
    if (e == nullptr) return false;
    objective = e->objective;
    return true;
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* gradient) override {
    const sqp::Evaluation* e = cache_.at(x, true);
    if (e == nullptr) return false;
    std::copy(e->objectiveGradient.data(), e->objectiveGradient.data() + n, gradient);
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index m, Number* g) override {
    const sqp::Evaluation* e = cache_.at(x, false);
    if (e == nullptr) return false;
    const int me = cache_.dimensions().equalities;
    for (Index i = 0; i < m; ++i) g[i] = i < me ? e->equalities[i] : e->inequalities[i - me];
    return true;
  }

  bool eval_jac_g(Index, const Number* x, bool, Index, Index count, Index* rows, Index* columns,
                  Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < count; ++k) {
        rows[k] = nonzeros_[k].first;
        columns[k] = nonzeros_[k].second;
      }
      return true;
    }
    const sqp::Evaluation* e = cache_.at(x, true);
    if (e == nullptr) return false;
    const int me = cache_.dimensions().equalities;
    for (Index k = 0; k < count; ++k) {
      const auto [i, j] = nonzeros_[k];
      values[k] = i < me ? e->equalityJacobian(i, j) : e->inequalityJacobian(i - me, j);
    }
    return true;
  }

  bool eval_h(Index n, const Number* x, bool, Number sigma, Index, const Number* lambda, bool, Index, Index* rows,
              Index* columns, Number* values) override {
    if (!problem_.hasHessian()) return false;
    if (values == nullptr) {
      Index k = 0;
      for (Index i = 0; i < n; ++i) {
        for (Index j = 0; j <= i; ++j, ++k) {
          rows[k] = i;
          columns[k] = j;
        }
      }
      return true;
    }
    const sqp::Dimensions& d = cache_.dimensions();
    for (int i = 0; i < d.equalities; ++i) lambdaE_[i] = lambda[i];
    for (int i = 0; i < d.inequalities; ++i) lambdaI_[i] = lambda[d.equalities + i];
    const Eigen::Map<const sqp::Vector> xMap(x, n);
    if (!problem_.lagrangianHessian(xMap, sigma, lambdaE_, lambdaI_, hessian_)) return false;
    Index k = 0;
    for (Index i = 0; i < n; ++i) {
      for (Index j = 0; j <= i; ++j) values[k++] = hessian_(i, j);
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    outcome_.x = Eigen::Map<const sqp::Vector>(x, n);
    outcome_.finished = status == Ipopt::SUCCESS || status == Ipopt::STOP_AT_ACCEPTABLE_POINT;
  }

 private:
  sqp::Problem& problem_;
  EvaluationCache cache_;
  const sqp::Vector& start_;
  SolveOutcome& outcome_;
  std::vector<std::pair<int, int>> nonzeros_;
  Eigen::MatrixXd hessian_;
  sqp::Vector lambdaE_, lambdaI_;
};

}  // namespace

struct IpoptAdapter::Application {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
};

IpoptAdapter::IpoptAdapter() : application_(std::make_unique<Application>()) {
  Ipopt::IpoptApplication& app = *application_->app;
  app.Options()->SetIntegerValue("print_level", 0);
  app.Options()->SetStringValue("sb", "yes");  // no banner
  app.Options()->SetNumericValue("tol", kStationarityTolerance);
  app.Options()->SetNumericValue("constr_viol_tol", kConstraintTolerance);
  app.Options()->SetNumericValue("compl_inf_tol", kConstraintTolerance);
  app.Options()->SetIntegerValue("max_iter", kMaxIterations);
  app.Initialize();
}

IpoptAdapter::~IpoptAdapter() = default;

SolveOutcome IpoptAdapter::solve(sqp::Problem& problem, const sqp::Vector& start) {
  SolveOutcome outcome;
  outcome.x = start;
  Ipopt::IpoptApplication& app = *application_->app;
  app.Options()->SetStringValue("hessian_approximation", problem.hasHessian() ? "exact" : "limited-memory");
  auto* raw = new ProblemTnlp(problem, start, outcome);
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp = raw;
  const Ipopt::ApplicationReturnStatus status = app.OptimizeTNLP(tnlp);
  outcome.evaluations = raw->evaluations();
  outcome.exactHessian = problem.hasHessian();
  outcome.status = "ipopt status " + std::to_string(static_cast<int>(status));
  if (Ipopt::SmartPtr<Ipopt::SolveStatistics> statistics = app.Statistics(); Ipopt::IsValid(statistics)) {
    outcome.iterations = statistics->IterationCount();
  }
  return outcome;
}

}  // namespace stance::bench
