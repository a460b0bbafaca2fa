// libFuzzer target: the SQP solver on small nonlinear programs made from the input
// bytes: up to 6 variables, a quadratic-plus-quartic objective, equality and
// inequality constraints that are linear, quadratic or a product of two variables,
// bounds (one-sided, crossed, infinite), starts from 1e-9 to 1e6, with either Hessian
// mode; in a "wild" input the problem also returns NaN, infinities, false or throws
// at some evaluations. Every outcome is a status; a Converged one has a finite x
// within the bounds and the feasibility tolerance (widened at the acceptable level as
// Settings says). Never a crash, a hang or NaN.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "byte_stream.hpp"
#include "stance/sqp/solver.hpp"

namespace {

using namespace stance::sqp;

using Bytes = stance::fuzz::ByteStream;

// Zero, moderate, or 1e6 or 1e-9 times moderate.
double scaled(Bytes& in) {
  switch (in.byte() % 8) {
    case 0: return 0.0;
    case 1: return 1e6 * in.moderate();
    case 2: return 1e-9 * in.moderate();
    default: return in.moderate();
  }
}

// c(x) = a' x + q x_i x_j - r, a row of the problem.
struct Row {
  std::vector<double> a;
  double q = 0.0, r = 0.0;
  int i = 0, j = 0;
  double value(const Eigen::Ref<const Vector>& x) const {
    double v = q * x[i] * x[j] - r;
    for (std::size_t k = 0; k < a.size(); ++k) v += a[k] * x[static_cast<Eigen::Index>(k)];
    return v;
  }
  void gradient(const Eigen::Ref<const Vector>& x, Eigen::Ref<Vector> out) const {
    for (std::size_t k = 0; k < a.size(); ++k) out[static_cast<Eigen::Index>(k)] = a[k];
    out[i] += q * x[j];
    out[j] += q * x[i];
  }
};

class FuzzedProblem final : public Problem {
 public:
  explicit FuzzedProblem(Bytes& in) {
    wild_ = in.byte() % 4 == 0;
    n_ = 1 + in.byte() % 6;
    const int me = in.byte() % (n_ + 1), mi = in.byte() % 5;
    for (int k = 0; k < n_; ++k) {
      weight_.push_back(in.moderate());
      linear_.push_back(scaled(in));
      quartic_.push_back(in.byte() % 4 == 0 ? std::abs(in.moderate()) : 0.0);
    }
    auto row = [&] {
      Row r;
      for (int k = 0; k < n_; ++k) r.a.push_back(in.byte() % 3 == 0 ? 0.0 : scaled(in));
      r.q = in.byte() % 2 ? in.moderate() : 0.0;
      r.i = in.byte() % n_;
      r.j = in.byte() % n_;
      r.r = scaled(in);
      return r;
    };
    for (int k = 0; k < me; ++k) equalities_.push_back(row());
    for (int k = 0; k < mi; ++k) inequalities_.push_back(row());
    for (int k = 0; k < n_; ++k) {
      const double a = scaled(in), width = std::abs(scaled(in));
      switch (in.byte() % 4) {
        case 0: lower_.push_back(-kInfinity); upper_.push_back(kInfinity); break;
        case 1: lower_.push_back(a); upper_.push_back(kInfinity); break;
        case 2: lower_.push_back(-kInfinity); upper_.push_back(a); break;
        default: lower_.push_back(a); upper_.push_back(wild_ && in.byte() % 4 == 0 ? a - width : a + width); break;
      }
    }
    badEvaluation_ = wild_ ? 1 + in.byte() % 40 : 0;
    badKind_ = in.byte() % 4;
    exactHessian_ = in.byte() % 2;
  }

  Dimensions dimensions() const override {
    return {n_, static_cast<int>(equalities_.size()), static_cast<int>(inequalities_.size())};
  }
  void bounds(Eigen::Ref<Vector> lower, Eigen::Ref<Vector> upper) const override {
    for (int k = 0; k < n_; ++k) {
      lower[k] = lower_[static_cast<std::size_t>(k)];
      upper[k] = upper_[static_cast<std::size_t>(k)];
    }
  }
  bool evaluate(const Eigen::Ref<const Vector>& x, bool derivatives, Evaluation& out) override {
    if (++evaluations_ == badEvaluation_) {
      switch (badKind_) {
        case 0: return false;
        case 1: throw std::runtime_error("fuzzed evaluation error");
        case 2: out.objective = std::nan(""); return true;
        default: out.objective = kInfinity; return true;
      }
    }
    out.objective = 0.0;
    for (int k = 0; k < n_; ++k) {
      const auto s = static_cast<std::size_t>(k);
      out.objective += 0.5 * weight_[s] * x[k] * x[k] + linear_[s] * x[k] + quartic_[s] * std::pow(x[k], 4);
      if (derivatives) out.objectiveGradient[k] = weight_[s] * x[k] + linear_[s] + 4.0 * quartic_[s] * std::pow(x[k], 3);
    }
    for (std::size_t r = 0; r < equalities_.size(); ++r) {
      out.equalities[static_cast<Eigen::Index>(r)] = equalities_[r].value(x);
      if (derivatives) equalities_[r].gradient(x, out.equalityJacobian.row(static_cast<Eigen::Index>(r)).transpose());
    }
    for (std::size_t r = 0; r < inequalities_.size(); ++r) {
      out.inequalities[static_cast<Eigen::Index>(r)] = inequalities_[r].value(x);
      if (derivatives)
        inequalities_[r].gradient(x, out.inequalityJacobian.row(static_cast<Eigen::Index>(r)).transpose());
    }
    return true;
  }
  bool hasHessian() const override { return exactHessian_; }
  bool lagrangianHessian(const Eigen::Ref<const Vector>& x, double sigma, const Eigen::Ref<const Vector>& lambdaE,
                         const Eigen::Ref<const Vector>& lambdaI, Eigen::Ref<Eigen::MatrixXd> hessian) override {
    hessian.setZero();
    for (int k = 0; k < n_; ++k) {
      const auto s = static_cast<std::size_t>(k);
      hessian(k, k) = sigma * (weight_[s] + 12.0 * quartic_[s] * x[k] * x[k]);
    }
    auto add = [&](const Row& row, double lambda) {
      hessian(row.i, row.j) += lambda * row.q;
      hessian(row.j, row.i) += lambda * row.q;
    };
    for (std::size_t r = 0; r < equalities_.size(); ++r) add(equalities_[r], lambdaE[static_cast<Eigen::Index>(r)]);
    for (std::size_t r = 0; r < inequalities_.size(); ++r) add(inequalities_[r], lambdaI[static_cast<Eigen::Index>(r)]);
    return true;
  }

  bool wild() const { return wild_; }
  double lower(int k) const { return lower_[static_cast<std::size_t>(k)]; }
  double upper(int k) const { return upper_[static_cast<std::size_t>(k)]; }

 private:
  bool wild_ = false, exactHessian_ = false;
  int n_ = 1, evaluations_ = 0, badEvaluation_ = 0, badKind_ = 0;
  std::vector<double> weight_, linear_, quartic_, lower_, upper_;
  std::vector<Row> equalities_, inequalities_;
};

[[noreturn]] void fail(const char* what, const Result& r) {
  std::fprintf(stderr, "fuzz_sqp: %s\n%s\n", what, r.briefReport().c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  FuzzedProblem problem(in);
  const int n = problem.dimensions().variables;
  Vector x0(n);
  for (int k = 0; k < n; ++k) x0[k] = scaled(in);
  if (problem.wild() && in.byte() % 8 == 0) x0[0] = std::nan("");
  Settings settings;
  settings.maxIterations = 60;
  settings.limitedMemory = in.byte() % 2 ? 4 : 0;
  Solver solver(settings);
  const Result& r = solver.solve(problem, x0);
  if (r.status == Status::NotRun) fail("a solve that did not run", r);
  if (r.status != Status::Converged) return 0;
  if (r.x.size() != n) fail("x of the wrong size", r);
  if (!r.x.allFinite() || !std::isfinite(r.objective)) fail("a non-finite converged point", r);
  for (int k = 0; k < n; ++k) {
    if (r.x[k] < problem.lower(k) || r.x[k] > problem.upper(k)) fail("a bound violated", r);
  }
  // (At the acceptable level the tolerances are acceptableFactor x wider.)
  const double feasible = settings.feasibilityTolerance * (r.acceptableLevel ? settings.acceptableFactor : 1.0);
  if (!(r.feasibility <= feasible)) fail("converged while infeasible", r);
  return 0;
}
