#pragma once
/// @file
/// Null-space form of the Goldfarb-Idnani dual active-set method (GI 1983, with the
/// equalities eliminated first): for the equality rows A_E (rank k) take
///   A_E' P = Q [R_E; 0],  Q = [Y Z],  Z: n x r (r = n - k) an orthonormal null-space basis,
///   Z'HZ = L L' (the reduced Hessian; convexity is only needed on null(A_E)),
///   J = Z L^-T,  so  M = J J' = Z (Z'HZ)^-1 Z'  is the reduced inverse Hessian.
/// GI's factors for the active inequality normals C (q of them) are then
///   J_q = J Q_q,   J_q' C' = [R; 0]   (R: q x q upper triangular),
/// kept by Givens rotations (r-dimensional), so a step costs O(n r) instead of a
/// solve with the whole KKT matrix: with the posture generator's 30 equalities on 36
/// variables, r = 6. The step towards a violated normal n_p is
///   d = J_q' n_p,  z = J_q[:, q:] d[q:]  (primal),  u-step = R^-1 d[:q]  (dual),
/// and its curvature n_p'z = |d[q:]|^2.
#include <stance/sqp/problem.hpp>

#include <Eigen/Core>
#include <vector>

namespace stance::sqp {

class QpNullSpace {
 public:
  enum class Outcome { Ok, Infeasible, NonConvex, NumericalFailure };
  /// Rank decision of the pivoted QR: a remaining column norm below this fraction of
  /// the largest equality row norm counts as zero (redundant, consistent rows).
  static constexpr double rankTolerance = 1e-10;

  void reserve(int variables, int equalities);

  /// Factorises and writes the equality-constrained minimiser of 1/2 x'Hx + g'x
  /// into xEqualities. Infeasible: A_E x = b_E inconsistent; NonConvex: Z'HZ not
  /// positive definite. Resets the active set to empty.
  Outcome factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian, const Eigen::Ref<const Vector>& gradient,
                    const Eigen::Ref<const RowMatrix>& equalityRows, const Eigen::Ref<const Vector>& equalityValues,
                    Vector& xEqualities);

  /// The same H and A_E as the last successful factorize(), new g and b_E (a
  /// second-order correction): only the equality solution is redone. Resets the
  /// active set to empty.
  Outcome refactorize(const Eigen::Ref<const Vector>& gradient, const Eigen::Ref<const RowMatrix>& equalityRows,
                      const Eigen::Ref<const Vector>& equalityValues, Vector& xEqualities);

  int reducedDimension() const { return r_; }
  /// H of the last factorize(), both triangles filled.
  const Eigen::MatrixXd& symmetricHessian() const { return symmetricHessian_; }
  int activeCount() const { return q_; }
  /// |J|_F^2 / r: the mean curvature n'Mn of a unit normal in the null space.
  double curvatureScale() const { return curvatureScale_; }

  /// For the normal n_p: fills primal step z (n), dual step (first q entries),
  /// returns the curvature n_p'z; `unprojected` = n_p'M n_p.
  double direction(const Eigen::Ref<const Vector>& normal, Vector& primal, Vector& dual, double& unprojected);
  /// |Z'n|^2 / |n|^2: the share of n outside the span of the equality rows, from the
  /// orthonormal basis alone. n'Mn weighs it by the curvature, so a direction the
  /// Hessian makes stiff can look dependent there without being so.
  double nullSpaceShare(const Eigen::Ref<const Vector>& normal);
  /// Appends the normal of the last direction() call as active position q.
  bool append();
  /// Removes active position `position`.
  void drop(int position);
  /// In place: v <- G^-1 v with G = C M C' = R'R (first q entries).
  void solveGram(Eigen::Ref<Vector> v) const;
  /// x += J[:, :q] R u  (= M C' u).
  void addActiveCombination(const Eigen::Ref<const Vector>& u, Eigen::Ref<Vector> x);
  /// Least-squares y with A_E' y = residual (the equality multipliers); residual is overwritten.
  void equalityMultipliers(Eigen::Ref<Vector> residual, Eigen::Ref<Vector> y) const;

 private:
  bool factorEqualityRows(const Eigen::Ref<const RowMatrix>& equalityRows);
  Outcome particularSolution(const Eigen::Ref<const RowMatrix>& equalityRows,
                             const Eigen::Ref<const Vector>& equalityValues, Vector& xEqualities);
  void formNullSpaceBasis();
  Outcome factorReducedHessian(const Eigen::Ref<const Eigen::MatrixXd>& hessian);
  Outcome equalityMinimiser(const Eigen::Ref<const Vector>& gradient, Vector& xEqualities);
  void applyReflectors(Eigen::Ref<Vector> v, bool transpose) const;
  void reflect(int k, Eigen::Ref<Eigen::MatrixXd> block);

  Vector shareWork_;
  int n_ = 0, me_ = 0, rank_ = 0, r_ = 0, q_ = 0;
  bool reusable_ = false;   ///< initialJ_ and the QR belong to the last factorize()
  double curvatureScale_ = 1.0;
  /// Householder QR of A_E' with column pivoting: reflectors below the diagonal.
  Eigen::MatrixXd qr_;
  Vector householder_, columnNorms_;
  std::vector<int> pivot_;
  Eigen::MatrixXd wyVectors_, wyFactor_, wyProduct_;  ///< V, T and T V2' of Q's compact WY form
  Eigen::MatrixXd j_;          ///< J_q (n x r), rotated in place
  Eigen::MatrixXd initialJ_;   ///< J before any rotation (q = 0)
  Eigen::MatrixXd upper_;     ///< R (r x r), upper triangle used
  Eigen::MatrixXd symmetricHessian_;  ///< H with its upper triangle mirrored
  Eigen::MatrixXd hz_;         ///< H Z (n x r)
  Eigen::MatrixXd reduced_;    ///< Z'HZ, then its Cholesky factor L (lower triangle)
  Vector d_, scratch_, small_, reflectWork_;
};

}  // namespace stance::sqp
