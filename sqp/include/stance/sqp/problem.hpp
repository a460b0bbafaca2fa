#pragma once
/// @file
/// The nonlinear program solved by stance::sqp:
///
///   min_x  f(x)   s.t.  lower <= x <= upper,  c_E(x) = 0,  c_I(x) <= 0
///
/// The solver owns all storage; a problem only fills what it is handed. sqp knows
/// nothing about robots: the posture generator, the Hock-Schittkowski test set and
/// the peer adapters (IPOPT, NLopt) all go through this interface.
#include <cstdint>
#include <Eigen/Core>
#include <limits>
#include <vector>

namespace stance::sqp {

using Vector = Eigen::VectorXd;
using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Sizes of a problem; fixed for the life of a solve.
struct Dimensions {
  int variables = 0;
  int equalities = 0;
  int inequalities = 0;
};

/// Where the solver wants values written. Jacobians are dense, row-major, one row
/// per constraint (equalities: equalities x variables, inequalities likewise).
struct Evaluation {
  double objective = 0.0;
  Vector objectiveGradient;
  Vector equalities;
  Vector inequalities;
  RowMatrix equalityJacobian;
  RowMatrix inequalityJacobian;
  /// The problem's own: the solver never changes it and moves it with the contents
  /// (swaps), and resize() zeroes it. A problem may use it to recognise what it wrote
  /// into this storage before (e.g. which rows it must clear).
  std::uint64_t problemTag = 0;

  void resize(const Dimensions& d) {
    problemTag = 0;
    objectiveGradient.setZero(d.variables);
    equalities.setZero(d.equalities);
    inequalities.setZero(d.inequalities);
    equalityJacobian.setZero(d.equalities, d.variables);
    inequalityJacobian.setZero(d.inequalities, d.variables);
  }
};

/// Nonzero structure of the constraint Jacobians, declared once. Entries outside
/// it must be zero in every evaluation. Empty vectors mean "dense".
struct JacobianStructure {
  /// (row, column) pairs, rows counted over the equalities first, then the inequalities.
  std::vector<std::pair<int, int>> nonzeros;
  bool isDense() const { return nonzeros.empty(); }
};

class Problem {
 public:
  virtual ~Problem() = default;

  virtual Dimensions dimensions() const = 0;

  /// Variable bounds; +-kInfinity where unbounded. Default: unbounded.
  virtual void bounds(Eigen::Ref<Vector> lower, Eigen::Ref<Vector> upper) const {
    lower.setConstant(-kInfinity);
    upper.setConstant(kInfinity);
  }

  /// Fills objective and constraint values at x, and when `derivatives` is true also
  /// the objective gradient and both Jacobians. Returns false when x cannot be
  /// evaluated (the solver then backtracks or stops with an evaluation-error status).
  /// The solver also catches exceptions and non-finite values.
  virtual bool evaluate(const Eigen::Ref<const Vector>& x, bool derivatives, Evaluation& out) = 0;

  /// Optional exact Hessian of the Lagrangian
  ///   L = sigma f + lambdaE' c_E + lambdaI' c_I   (dense, variables x variables).
  /// Return false (the default) to let the solver use its quasi-Newton model.
  virtual bool hasHessian() const { return false; }
  virtual bool lagrangianHessian(const Eigen::Ref<const Vector>& /*x*/, double /*sigma*/,
                                 const Eigen::Ref<const Vector>& /*lambdaE*/,
                                 const Eigen::Ref<const Vector>& /*lambdaI*/,
                                 Eigen::Ref<Eigen::MatrixXd> /*hessian*/) {
    return false;
  }

  /// Optional diagonal of the Lagrangian's Hessian where the problem knows it
  /// exactly: d_k > 0 where d^2 L / dx_k^2 = d_k everywhere (a variable that no
  /// constraint is more than linear in, with a quadratic regularisation), 0 where
  /// unknown. The quasi-Newton model starts (and restarts) from diag(d) on those
  /// variables and the scaled identity on the others, instead of learning over many
  /// iterations a curvature orders of magnitude from the rest. Return false (the
  /// default): none known.
  virtual bool knownCurvature(Eigen::Ref<Vector> /*diagonal*/) const { return false; }

  /// Optional sparsity of the constraint Jacobians (see JacobianStructure).
  virtual JacobianStructure jacobianStructure() const { return {}; }
};

}  // namespace stance::sqp
