#pragma once
/// @file
/// Convex QP solver for the SQP subproblems:
///
///   min_x  1/2 x'Hx + g'x
///   s.t.   A_E x  = b_E                   (equality rows)
///          l_I <= A_I x <= u_I            (inequality rows; +-kInfinity for one-sided)
///          l_x <=   x   <= u_x            (bounds)
///
/// Method: the dual active-set method of Goldfarb & Idnani (Math. Prog. 27, 1983).
/// Two forms of its factors, chosen by QpSettings::kktBackend:
///  - null space (Dense, and Automatic unless the sparse rule below applies): the
///    equalities are eliminated by a pivoted Householder QR of A_E', the reduced
///    Hessian Z'HZ is factorised, and the active inequalities are kept as GI's
///    J = Z L^-T and R, updated by Givens rotations in the r = n - rank(A_E)
///    dimensional null space (QpNullSpace): a step costs O(n r);
///  - range space / Schur complement (Sparse, and Automatic for large sparse KKT
///    systems; cf. Bartlett & Biegler's QPSchur): K = [H A_E'; A_E -dI] is
///    factorised once per solve (KktFactorization: SuiteSparse LDL + CAMD, or dense),
///    and the active inequalities C enter through the small dense Schur complement
///    G = C M C' (M = the reduced inverse Hessian), a Cholesky factor grown by one
///    row per add and repaired by a rank-1 update per drop.
/// Inactive rows cost nothing per iteration while they are farther from violation
/// than the iterate has moved since their slacks were last computed (Cauchy-Schwarz
/// on row-normalised slacks); the slacks are refreshed by one product A_I x when
/// more than a quarter of the rows come that close. Iterates are dual feasible; a
/// primal-infeasible QP is detected when a violated constraint can be neither added
/// nor approached (GI step 2(c)).
///
/// Multiplier convention (the same as the SQP's Lagrangian):
///   H x + g + A_E' y_E + A_I' y_I + z_x = 0,
/// y_I[i] > 0 when row i is at its upper bound, < 0 at its lower bound; z_x alike.
#include <stance/sqp/kkt.hpp>
#include <stance/sqp/problem.hpp>
#include <stance/sqp/qp_null_space.hpp>

#include <vector>

namespace stance::sqp {

enum class QpStatus {
  Solved,
  Infeasible,        ///< constraints inconsistent (equalities, inequalities or bounds)
  NonConvex,         ///< H not positive definite (on the null space of A_E)
  IterationLimit,
  NumericalFailure,  ///< non-finite data, or a factorisation that lost accuracy
};
const char* toString(QpStatus status);

struct QpSettings {
  int maxIterations = 1000;
  /// A constraint counts as violated when its residual, divided by its row norm,
  /// is below -feasibilityTolerance.
  double feasibilityTolerance = 1e-9;
  /// A constraint whose Schur pivot n'z is below this fraction of n'z0 (its
  /// curvature before projecting out the active set) is linearly dependent on the
  /// active set. Must stay well above kktRegularization, whose soft equalities
  /// leave O(d) curvature in exactly dependent directions.
  double dependenceTolerance = 1e-8;
  /// d in the (2,2) block of K, relative to max_i |a_i|^2 / max diag H (the scale
  /// of A H^-1 A').
  double kktRegularization = 1e-12;
  KktBackend kktBackend = KktBackend::Automatic;
};

/// Views of the QP data; the solver never keeps them past solve(). Empty matrices
/// (0 rows) stand for absent constraint groups. H must be symmetric; its lower
/// triangle is read.
struct QpProblem {
  Eigen::Ref<const Eigen::MatrixXd> hessian;
  Eigen::Ref<const Vector> gradient;
  Eigen::Ref<const RowMatrix> equalityRows;
  Eigen::Ref<const Vector> equalityValues;
  Eigen::Ref<const RowMatrix> inequalityRows;
  Eigen::Ref<const Vector> inequalityLower;
  Eigen::Ref<const Vector> inequalityUpper;
  Eigen::Ref<const Vector> lowerBounds;
  Eigen::Ref<const Vector> upperBounds;
};

struct QpResult {
  QpStatus status = QpStatus::NumericalFailure;
  int iterations = 0;  ///< active-set changes (adds, drops, dual steps)
  double objective = 0.0;
  Vector x;
  Vector equalityMultipliers;    ///< y_E
  Vector inequalityMultipliers;  ///< y_I
  Vector boundMultipliers;       ///< z_x
  int activeCount = 0;           ///< active inequality rows and bounds at the solution
  bool usedSparseKkt = false;    ///< range-space form on the SuiteSparse LDL path
  bool usedNullSpace = false;    ///< null-space form
};

class QpSolver {
 public:
  QpSolver() = default;
  QpSolver(int variables, int equalities, int inequalities, const QpSettings& settings = {}) {
    setup(variables, equalities, inequalities, settings);
  }

  /// Allocates the workspace; solve() allocates nothing afterwards.
  void setup(int variables, int equalities, int inequalities, const QpSettings& settings = {});
  int variables() const { return n_; }
  int equalities() const { return me_; }
  int inequalities() const { return mi_; }
  QpSettings& settings() { return settings_; }

  /// warmStart: start from the active set of the previous solve (same sizes);
  /// constraints of it that are now dependent or have negative multipliers are dropped.
  const QpResult& solve(const QpProblem& problem, bool warmStart = false);
  /// The same hessian, equality and inequality rows as the previous solve() (a
  /// second-order correction changes only the right-hand sides and the gradient):
  /// the factorisation is reused where the previous solve made one, else as solve().
  const QpResult& resolve(const QpProblem& problem, bool warmStart = false);
  const QpResult& result() const { return result_; }
  const KktFactorization& kkt() const { return kkt_; }
  /// The next solves choose and order their KKT factorisation from their own data, as
  /// a freshly set-up solver would (see KktFactorization::forgetAnalysis).
  void forgetAnalysis() { kkt_.forgetAnalysis(); }
  /// The active set a warm start begins from (the last solved one), to put back
  /// after a solve whose outcome is not used: allocation-free once `out` has held
  /// as many constraints.
  void saveWarmStart(std::vector<int>& out) const {
    out.assign(previousActive_.begin(), previousActive_.begin() + previousActiveSize_);
  }
  void restoreWarmStart(const std::vector<int>& saved) {
    std::copy(saved.begin(), saved.end(), previousActive_.begin());
    previousActiveSize_ = static_cast<int>(saved.size());
  }

 private:
  /// Inequality constraints in ">= form" n_j'x >= b_j: index 2i / 2i+1 are the
  /// lower / upper side of row i, 2*mi + 2k / +1 those of bound k.
  double normalDot(int constraint, const Eigen::Ref<const Vector>& v) const;
  void fillNormal(int constraint, Eigen::Ref<Vector> v) const;
  double constraintRhs(int constraint) const;
  bool computeStep(int constraint, bool reuseBase);
  bool appendActive(int constraint);
  void dropActive(int position);
  void restoreFromActiveSet();
  int mostViolated();
  void solveOnce(const QpProblem& problem, bool warmStart, bool nullSpace, bool reuseFactors = false);
  void finish(QpStatus status);
  bool equalitiesHold(const QpProblem& problem, const Vector& x);
  bool activeConstraintsHold() const;

  QpSettings settings_;
  int n_ = 0, me_ = 0, mi_ = 0, maxActive_ = 0;
  const QpProblem* problem_ = nullptr;  ///< during solve() only
  bool nullSpace_ = true, factorized_ = false;
  QpNullSpace nullSpaceFactor_;
  KktFactorization kkt_;
  QpResult result_;

  Vector rowInverseNorm_, rowLower_, rowUpper_, boundLower_, boundUpper_;
  /// Row slacks (scaled by the row norms) at referenceX_, for skipping far rows.
  Vector rowActivity_, referenceLower_, referenceUpper_, referenceX_;
  bool referenceValid_ = false;

  /// Active set: ids and multipliers; for the range-space form also
  /// V = [M C'; ...] split into its x and y_E parts and the Cholesky factor of G.
  std::vector<int> active_, previousActive_;
  std::vector<char> isActive_;
  int activeSize_ = 0, previousActiveSize_ = 0;
  Vector activeMultipliers_;
  Eigen::MatrixXd directionsX_, directionsY_, schurFactor_;

  /// Current iterate and step.
  Vector x_, equalityWeights_;  ///< range space: w with K [x; w] = [-g; b_E] plus the active part
  Vector regularization_;  ///< d_i of the range-space form's KKT matrix, per equality row
  Vector normal_, stepX_, stepY_, stepDual_, schurRhs_, scratchX_, scratchY_, unconstrainedX_,
      unconstrainedY_;
  double stepCurvature_ = 0.0, baseCurvature_ = 0.0;
};

}  // namespace stance::sqp
