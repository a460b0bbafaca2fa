// Sparse LDL' of the quasi-definite K = [H A'; A -dI] with SuiteSparse: a
// constrained AMD ordering (CAMD) and ldl's symbolic analysis (elimination tree,
// column counts) run only when a nonzero falls outside the analysed pattern;
// every other factorisation is numeric only.
//
// Why CAMD, not plain AMD: any ordering of a quasi-definite matrix has an LDL',
// but an unconstrained one may pivot on a -d multiplier entry early, and with
// d ~ 1e-12 the growth costs 5-6 digits (measured: 1e-5 errors on QP36). Ordering
// every primal variable before every multiplier makes the first n pivots those of
// the positive definite H and the last m those of -(A H^-1 A' + dI): stable
// without pivoting or refinement. The fill is that of the range-space method,
// which on humanoid rows (all touching the free flyer) is small anyway.
#include <stance/sqp/kkt.hpp>

#include <algorithm>
#include <cmath>

extern "C" {
#include <camd.h>
#include <ldl.h>
}

namespace stance::sqp {

void SparseKkt::reserve(int variables, int equalities) {
  n_ = variables;
  m_ = equalities;
  size_ = n_ + m_;
  const std::size_t size = static_cast<std::size_t>(size_);
  analysed_ = false;
  ap_.assign(size + 1, 0);
  ai_.assign(size * size, 0);
  ax_.assign(size * size, 0.0);
  position_.assign(size * size, -1);
  lp_.assign(size + 1, 0);
  parent_.assign(size, 0);
  lnz_.assign(size, 0);
  flag_.assign(size, 0);
  pattern_.assign(size, 0);
  perm_.assign(size, 0);
  permInverse_.assign(size, 0);
  // A dense factor is the worst case; reserving it keeps later analyses allocation-free.
  li_.reserve(size * (size + 1) / 2);
  lx_.reserve(size * (size + 1) / 2);
  d_.assign(size, 0.0);
  y_.assign(size, 0.0);
  rhs_.assign(size, 0.0);
}

// Entry (i, j) of K, i >= j taken from the lower triangle of H.
static double kktEntry(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                       const Eigen::Ref<const RowMatrix>& rows, int n, int i, int j) {
  if (i < n && j < n) return i >= j ? hessian(i, j) : hessian(j, i);
  if (i >= n && j >= n) return 0.0;  // the -dI block is added on the diagonal
  return i >= n ? rows(i - n, j) : rows(j - n, i);
}

bool SparseKkt::patternFits(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                            const Eigen::Ref<const RowMatrix>& rows) const {
  for (int j = 0; j < size_; ++j) {
    for (int i = j; i < size_; ++i) {
      if (position_[static_cast<std::size_t>(i) * size_ + j] < 0 &&
          kktEntry(hessian, rows, n_, i, j) != 0.0)
        return false;
    }
  }
  return true;
}

void SparseKkt::analyse(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                        const Eigen::Ref<const RowMatrix>& rows) {
  int count = 0;
  for (int j = 0; j < size_; ++j) {
    ap_[j] = count;
    for (int i = 0; i < size_; ++i) {
      const std::size_t at = static_cast<std::size_t>(i) * size_ + j;
      if (i == j || kktEntry(hessian, rows, n_, std::max(i, j), std::min(i, j)) != 0.0) {
        ai_[count] = i;
        position_[at] = count++;
      } else {
        position_[at] = -1;
      }
    }
  }
  ap_[size_] = count;
  for (int k = 0; k < size_; ++k) flag_[k] = k < n_ ? 0 : 1;  // CAMD constraint sets
  camd_order(size_, ap_.data(), ai_.data(), perm_.data(), nullptr, nullptr, flag_.data());
  ldl_symbolic(size_, ap_.data(), ai_.data(), lp_.data(), parent_.data(), lnz_.data(),
               flag_.data(), perm_.data(), permInverse_.data());
  li_.resize(static_cast<std::size_t>(lp_[size_]));
  lx_.resize(static_cast<std::size_t>(lp_[size_]));
  analysed_ = true;
  ++symbolicAnalyses_;
}

bool SparseKkt::factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                          const Eigen::Ref<const RowMatrix>& rows, const Eigen::Ref<const Vector>& regularization) {
  if (!analysed_ || !patternFits(hessian, rows)) analyse(hessian, rows);
  for (int j = 0; j < size_; ++j) {
    for (int p = ap_[j]; p < ap_[j + 1]; ++p) {
      const int i = ai_[p];
      ax_[p] = kktEntry(hessian, rows, n_, std::max(i, j), std::min(i, j));
    }
    if (j >= n_) ax_[position_[static_cast<std::size_t>(j) * size_ + j]] = -regularization[j - n_];
  }
  const int done = ldl_numeric(size_, ap_.data(), ai_.data(), ax_.data(), lp_.data(),
                               parent_.data(), lnz_.data(), li_.data(), lx_.data(), d_.data(),
                               y_.data(), pattern_.data(), flag_.data(), perm_.data(),
                               permInverse_.data());
  if (done != size_) return false;
  // Inertia (n, m): H positive definite. In a quasi-definite K every positive pivot is
  // at least H's least eigenvalue (eliminating a row of the negative block only adds
  // A' D^-1 A to the rest of H), so a positive pivot at round-off level means H is
  // singular, not definite: below 1e-10 of H's largest diagonal entry it does not count
  // (a factor of condition beyond 1e10; pivots do not track eigenvalues: an H with an
  // eigenvalue of -2e-15 can give a positive pivot of 1e-13 of its scale).
  double hessianScale = 0.0;
  for (int j = 0; j < n_; ++j) hessianScale = std::max(hessianScale, std::abs(hessian(j, j)));
  const double smallest = 1e-10 * hessianScale;
  int positive = 0;
  for (int k = 0; k < size_; ++k) {
    if (!std::isfinite(d_[k])) return false;
    positive += d_[k] > smallest;
  }
  return positive == n_;
}

void SparseKkt::solve(Eigen::Ref<Vector> top, Eigen::Ref<Vector> bottom) {
  for (int i = 0; i < n_; ++i) rhs_[i] = top[i];
  for (int i = 0; i < m_; ++i) rhs_[n_ + i] = bottom[i];
  ldl_perm(size_, y_.data(), rhs_.data(), perm_.data());
  ldl_lsolve(size_, y_.data(), lp_.data(), li_.data(), lx_.data());
  ldl_dsolve(size_, y_.data(), d_.data());
  ldl_ltsolve(size_, y_.data(), lp_.data(), li_.data(), lx_.data());
  ldl_permt(size_, rhs_.data(), y_.data(), perm_.data());
  for (int i = 0; i < n_; ++i) top[i] = rhs_[i];
  for (int i = 0; i < m_; ++i) bottom[i] = rhs_[n_ + i];
}

}  // namespace stance::sqp
