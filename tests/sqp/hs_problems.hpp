#pragma once
// Hock-Schittkowski test problems for stance::sqp, transcribed by the project from
//   W. Hock, K. Schittkowski, "Test Examples for Nonlinear Programming Codes",
//   Lecture Notes in Economics and Mathematical Systems 187, Springer, 1981,
// and K. Schittkowski, "More Test Examples for Nonlinear Programming Codes", 1987.
//
// Each transcription is written as the book writes it (inequalities g(x) >= 0,
// equalities h(x) = 0) and HsProblem converts once to stance's convention
// c_I(x) = -g(x) <= 0, so the formulas can be read side by side with the book.
// Shared by the sqp tests and by bench/sqp (the peer adapters).
#include <stance/sqp/problem.hpp>

#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace stance::sqp::hs {

// Fills objective, equalities h and inequalities g (book convention g >= 0) at x, and
// with `derivatives` also their gradients. Value vectors and Jacobians arrive sized;
// Jacobians and the gradient arrive zeroed, so only nonzeros need writing.
using HsEvaluate = void (*)(const Eigen::Ref<const Vector>& x, bool derivatives, Evaluation& out);

// Exact Hessian of sigma f + sum lambdaH_i h_i + sum lambdaG_i g_i (book convention):
// its lower triangle (i >= j) written into a zeroed n x n matrix, which HsProblem
// mirrors. Optional; every one is checked against differenced gradients (hs_test.cpp).
using HessianOut = Eigen::Ref<Eigen::MatrixXd>;
using HsHessian = void (*)(const Eigen::Ref<const Vector>& x, double sigma,
                           const Eigen::Ref<const Vector>& lambdaH,
                           const Eigen::Ref<const Vector>& lambdaG, HessianOut hessian);

inline constexpr double kNotPublished = std::numeric_limits<double>::quiet_NaN();

// One problem as published: sizes, bounds, standard start, optimum.
struct HsDefinition {
  std::string name;  // "HS071"
  Dimensions dimensions;
  std::vector<double> start;
  std::vector<double> lower;  // empty: unbounded below
  std::vector<double> upper;  // empty: unbounded above
  double optimalObjective = kNotPublished;
  std::vector<double> optimalPoint;        // empty when the book gives none
  double startObjective = kNotPublished;   // f(x0) as published, when it is
  // Relative accuracy of the published optimal point: the digits the book prints.
  double optimalPointAccuracy = 1e-6;
  HsEvaluate evaluate = nullptr;
  HsHessian hessian = nullptr;
};

// A definition with only its name and sizes filled, for the transcriptions to complete.
inline HsDefinition newDefinition(std::string name, Dimensions dimensions) {
  HsDefinition d;
  d.name = std::move(name);
  d.dimensions = dimensions;
  return d;
}

// A Hock-Schittkowski problem behind the stance::sqp::Problem interface.
class HsProblem final : public Problem {
 public:
  explicit HsProblem(HsDefinition definition);

  const HsDefinition& definition() const { return definition_; }
  const std::string& name() const { return definition_.name; }
  Vector start() const;
  double optimalObjective() const { return definition_.optimalObjective; }
  Vector optimalPoint() const;  // size 0 when not published

  Dimensions dimensions() const override { return definition_.dimensions; }
  void bounds(Eigen::Ref<Vector> lower, Eigen::Ref<Vector> upper) const override;
  bool evaluate(const Eigen::Ref<const Vector>& x, bool derivatives, Evaluation& out) override;
  bool hasHessian() const override { return definition_.hessian != nullptr; }
  bool lagrangianHessian(const Eigen::Ref<const Vector>& x, double sigma,
                         const Eigen::Ref<const Vector>& lambdaE, const Eigen::Ref<const Vector>& lambdaI,
                         Eigen::Ref<Eigen::MatrixXd> hessian) override;

 private:
  HsDefinition definition_;
  Vector lambdaG_;  // -lambdaI, preallocated
};

// How far a point is from the published optimum.
struct OptimumCheck {
  double objective = 0.0;
  double objectiveError = 0.0;   // |f(x) - f*|
  double maxViolation = 0.0;     // over bounds, equalities and inequalities
  bool solved = false;
};

// Tolerances used to call a solve "at the known optimum", the same for every solver:
// |f - f*| <= max(kObjectiveRelativeTolerance |f*|, kObjectiveAbsoluteTolerance) and
// the largest bound or constraint violation <= kFeasibilityTolerance.
inline constexpr double kObjectiveRelativeTolerance = 1e-6;
inline constexpr double kObjectiveAbsoluteTolerance = 1e-8;
inline constexpr double kFeasibilityTolerance = 1e-6;

OptimumCheck checkAgainstOptimum(HsProblem& problem, const Eigen::Ref<const Vector>& x);

// Every transcribed definition, in book order.
std::vector<HsDefinition> allDefinitions();
// The same, wrapped as problems.
std::vector<std::unique_ptr<HsProblem>> allProblems();
// Names only, for parameterised tests and benchmark registration.
std::vector<std::string> allNames();
std::unique_ptr<HsProblem> makeProblem(const std::string& name);  // nullptr if unknown

// Pieces two transcriptions share across translation units.
// HS34 and HS66: x2 >= exp(x1), x3 >= exp(x2) (book form g >= 0), same bounds and start.
void exponentialChainConstraints(const Eigen::Ref<const Vector>& x, bool derivatives, Evaluation& out);
// The constraints' part of the Lagrangian Hessian (added to H's diagonal).
void exponentialChainHessian(const Eigen::Ref<const Vector>& x, const Eigen::Ref<const Vector>& lambdaG,
                             HessianOut hessian);
HsDefinition exponentialChainDefinition(std::string name);
// HS46 and HS77 (objectives differing by (x1 - 1)^2): the Hessian of HS46's Lagrangian,
// (x1 - x2)^2 + (x3 - 1)^2 + (x4 - 1)^4 + (x5 - 1)^6 with x1^2 x4 + sin(x4 - x5) = c1,
// x2 + x3^4 x4^2 = c2.
void hs046Hessian(const Eigen::Ref<const Vector>& x, double sigma, const Eigen::Ref<const Vector>& lambdaH,
                  const Eigen::Ref<const Vector>& lambdaG, HessianOut hessian);
// H += scale times the Hessian of x1 x2 ... xn (HS45, HS78, HS80).
void addProductHessian(const Eigen::Ref<const Vector>& x, double scale, HessianOut hessian);

// Book order in groups, one translation unit each (hs_problems_*.cpp).
void appendProblems001To024(std::vector<HsDefinition>& out);
void appendProblems026To053(std::vector<HsDefinition>& out);
void appendProblems056To119(std::vector<HsDefinition>& out);

}  // namespace stance::sqp::hs
