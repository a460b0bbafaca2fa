// Chooses between the dense and the sparse KKT path (rule measured in sqp/README.md).
#include <stance/sqp/kkt.hpp>

namespace stance::sqp {

void KktFactorization::reserve(int variables, int equalities, KktBackend backend) {
  backend_ = backend;
  // Only the paths that may be chosen get storage.
  if (backend != KktBackend::Sparse) dense_.reserve(variables, equalities);
  if (backend != KktBackend::Dense && (backend == KktBackend::Sparse ||
                                       variables + equalities >= kSparseFromRows))
    sparse_.reserve(variables, equalities);
  useSparse_ = backend == KktBackend::Sparse;
  sparseTooDense_ = false;
}

static double lowerDensity(const Eigen::Ref<const Eigen::MatrixXd>& hessian) {
  const Eigen::Index n = hessian.rows();
  if (n == 0) return 0.0;
  Eigen::Index nonzeros = 0;
  for (Eigen::Index j = 0; j < n; ++j)
    for (Eigen::Index i = j; i < n; ++i) nonzeros += hessian(i, j) != 0.0;
  return static_cast<double>(nonzeros) / static_cast<double>(n * (n + 1) / 2);
}

bool KktFactorization::prefersSparse(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                                     const Eigen::Ref<const RowMatrix>& equalityRows) const {
  if (backend_ != KktBackend::Automatic) return backend_ == KktBackend::Sparse;
  return !sparseTooDense_ && hessian.rows() + equalityRows.rows() >= kSparseFromRows &&
         lowerDensity(hessian) <= kSparseMaxHessianDensity;
}

bool KktFactorization::factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                                 const Eigen::Ref<const RowMatrix>& equalityRows,
                                 const Eigen::Ref<const Vector>& regularization) {
  if (backend_ == KktBackend::Automatic) {
    const Eigen::Index rows = hessian.rows() + equalityRows.rows();
    useSparse_ = !sparseTooDense_ && rows >= kSparseFromRows &&
                 lowerDensity(hessian) <= kSparseMaxHessianDensity;
    if (useSparse_) {
      // The ordering only pays when the factor stays sparse; measured on QP36-like
      // rows (all touching the free flyer) it never does, so check the fill once.
      const bool ok = sparse_.factorize(hessian, equalityRows, regularization);
      const double denseEntries = 0.5 * static_cast<double>(rows) * static_cast<double>(rows + 1);
      if (sparse_.factorNonzeros() <= kSparseMaxFill * denseEntries) return ok;
      sparseTooDense_ = true;
      useSparse_ = false;
    }
  }
  return useSparse_ ? sparse_.factorize(hessian, equalityRows, regularization)
                    : dense_.factorize(hessian, equalityRows, regularization);
}

void KktFactorization::solve(Eigen::Ref<Vector> top, Eigen::Ref<Vector> bottom) {
  if (useSparse_)
    sparse_.solve(top, bottom);
  else
    dense_.solve(top, bottom);
}

}  // namespace stance::sqp
