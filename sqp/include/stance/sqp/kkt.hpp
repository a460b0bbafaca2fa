#pragma once
/// @file
/// Factorisation of the equality-constrained KKT matrix of a QP,
///
///   K = [ H   A' ]        H: n x n (lower triangle read), A: m x n equality rows,
///       [ A  -dI ]        d > 0 a tiny regularisation,
///
/// which the dual active-set QP solver factorises once per solve and then only
/// solves with. The -dI block makes K quasi-definite (Vanderbei 1995): an LDL'
/// factorisation exists for every symmetric ordering, so the sparse path can take
/// its AMD ordering without numerical pivoting, and redundant but consistent
/// equality rows do not make K singular.
///
/// Two paths, chosen by KktBackend:
///  - dense:  range space, H = LL' and S = A H^-1 A' + dI = CC' (Eigen LLT, blocked);
///            needs H positive definite;
///  - sparse: SuiteSparse CAMD ordering (primal variables before multipliers) +
///            LDL, symbolic analysis kept while the nonzero pattern stays inside the
///            analysed one; needs H positive definite (checked by the signs of D).
#include <stance/sqp/problem.hpp>

#include <Eigen/Cholesky>
#include <vector>

namespace stance::sqp {

enum class KktBackend { Automatic, Dense, Sparse };

/// Dense range-space factorisation.
class DenseKkt {
 public:
  void reserve(int variables, int equalities);
  /// False when H is not positive definite (or not finite). `regularization` holds
  /// d_i > 0 for each equality row: K = [H A'; A -diag(d)].
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                 const Eigen::Ref<const RowMatrix>& equalityRows, const Eigen::Ref<const Vector>& regularization);
  /// Solves K [top; bottom] = [top; bottom] in place.
  void solve(Eigen::Ref<Vector> top, Eigen::Ref<Vector> bottom);

 private:
  int n_ = 0, m_ = 0;
  Eigen::LLT<Eigen::MatrixXd> hessianFactor_;
  Eigen::LLT<Eigen::MatrixXd> schurFactor_;
  Eigen::MatrixXd rowsOverL_;  ///< W = L^-1 A'  (n x m)
  Eigen::MatrixXd schur_;      ///< S = W'W + diag(d) (m x m)
  Vector scratch_;
};

/// Sparse LDL' of K with a constrained AMD ordering (SuiteSparse ldl + camd).
class SparseKkt {
 public:
  void reserve(int variables, int equalities);
  /// False when K is numerically singular or H is not positive definite.
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                 const Eigen::Ref<const RowMatrix>& equalityRows, const Eigen::Ref<const Vector>& regularization);
  void solve(Eigen::Ref<Vector> top, Eigen::Ref<Vector> bottom);

  /// The next factorize() analyses its own pattern (the ordering, hence the rounding,
  /// then depends on that matrix alone, not on the ones factorised before).
  void forgetAnalysis() { analysed_ = false; }
  /// Number of symbolic analyses so far (tests check that they are reused).
  int symbolicAnalyses() const { return symbolicAnalyses_; }
  int factorNonzeros() const { return lp_.empty() ? 0 : lp_.back(); }

 private:
  bool patternFits(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                   const Eigen::Ref<const RowMatrix>& equalityRows) const;
  void analyse(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
               const Eigen::Ref<const RowMatrix>& equalityRows);

  int n_ = 0, m_ = 0, size_ = 0;
  bool analysed_ = false;
  int symbolicAnalyses_ = 0;
  /// K, full symmetric, compressed columns; position_[i * size_ + j] is the index of
  /// entry (i, j) in ax_, or -1 outside the analysed pattern.
  std::vector<int> ap_, ai_, position_;
  std::vector<double> ax_;
  /// Factor and ldl work arrays.
  std::vector<int> lp_, parent_, lnz_, li_, flag_, pattern_, perm_, permInverse_;
  std::vector<double> lx_, d_, y_, rhs_;
};

/// The factorisation the QP solver holds: one of the two paths above.
class KktFactorization {
 public:
  void reserve(int variables, int equalities, KktBackend backend);
  bool factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                 const Eigen::Ref<const RowMatrix>& equalityRows, const Eigen::Ref<const Vector>& regularization);
  void solve(Eigen::Ref<Vector> top, Eigen::Ref<Vector> bottom);
  bool usesSparse() const { return useSparse_; }
  /// Whether factorize() would take (or try) the sparse path for this data; the QP
  /// solver uses its null-space form otherwise.
  bool prefersSparse(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                     const Eigen::Ref<const RowMatrix>& equalityRows) const;
  const SparseKkt& sparse() const { return sparse_; }
  /// Forget what earlier matrices taught (the sparse pattern and ordering, a fill found
  /// too dense): the next factorisations depend on their own data alone.
  void forgetAnalysis() {
    sparse_.forgetAnalysis();
    sparseTooDense_ = false;
  }

  /// The automatic rule (measured in sqp/README.md): dense below kSparseFromRows
  /// KKT rows (n + m) or with a dense-ish Hessian; otherwise sparse, unless its
  /// first symbolic analysis finds a factor fuller than kSparseMaxFill of a dense
  /// triangle, in which case dense for the rest of this setup.
  static constexpr int kSparseFromRows = 90;
  static constexpr double kSparseMaxHessianDensity = 0.35;
  static constexpr double kSparseMaxFill = 0.3;

 private:
  DenseKkt dense_;
  SparseKkt sparse_;
  KktBackend backend_ = KktBackend::Automatic;
  bool useSparse_ = false;
  bool sparseTooDense_ = false;
};

}  // namespace stance::sqp
