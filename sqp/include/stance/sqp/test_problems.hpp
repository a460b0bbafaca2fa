#pragma once
/// @file
/// Generated QPs shaped like the posture generator's subproblems (QP36: 36 variables,
/// the humanoid-like shape), for tests and benchmarks.
#include <stance/sqp/qp.hpp>

#include <cstdint>

namespace stance::sqp {

/// A QP that owns its data; view() hands it to QpSolver::solve.
struct OwnedQp {
  Eigen::MatrixXd hessian;
  Vector gradient;
  RowMatrix equalityRows;
  Vector equalityValues;
  RowMatrix inequalityRows;
  Vector inequalityLower, inequalityUpper;
  Vector lowerBounds, upperBounds;

  QpProblem view() const {
    return {hessian,        gradient,        equalityRows, equalityValues, inequalityRows,
            inequalityLower, inequalityUpper, lowerBounds,  upperBounds};
  }
};

struct HumanoidLikeQpOptions {
  int variables = 36;  ///< 6 free-flyer columns + limbs x limbColumns
  int equalities = 30;
  int inequalities = 100;
  int limbs = 5;
  std::uint64_t seed = 1;
  /// false: H = J'J + mu I with J rows shaped like the constraints (free flyer + one
  /// limb), the sparsity of a Gauss-Newton posture criterion; true: a dense SPD H,
  /// as a BFGS model has.
  bool denseHessian = false;
  /// Standard deviation of the unconstrained minimiser around the feasible point:
  /// larger pulls more constraints active (3: QP36, ~6 active; 0.3: a few, the
  /// posture generator's case of rows mostly far from active).
  double targetSpread = 3.0;
};

/// QP36-like problem: every constraint row touches the 6 free-flyer columns and the
/// columns of one limb chain (rows cycle over the limbs); equalities, one- and
/// two-sided inequalities and bounds are consistent (a known strictly feasible
/// point exists) and the gradient pulls the solution onto several constraints.
OwnedQp makeHumanoidLikeQp(const HumanoidLikeQpOptions& options = {});

/// Same with the argument list: makeHumanoidLikeQp(36, 30, 100, seed).
OwnedQp makeHumanoidLikeQp(int variables, int equalities, int inequalities, std::uint64_t seed);

}  // namespace stance::sqp
