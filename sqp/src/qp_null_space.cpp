// Null-space factors of the Goldfarb-Idnani QP (see qp_null_space.hpp).
#include <stance/sqp/qp_null_space.hpp>

#include <Eigen/Cholesky>
#include <Eigen/Jacobi>
#include <algorithm>
#include <cmath>

namespace stance::sqp {

namespace {

// Columns (a, b) of `m` become (c a + s b, -s a + c b); Eigen's plane rotation
// is vectorised (a scalar loop here was a fifth of a 60-variable QP's time).
void rotateColumns(Eigen::MatrixXd& m, int a, int b, double c, double s) {
  m.applyOnTheRight(a, b, Eigen::JacobiRotation<double>(c, -s));
}

}  // namespace

void QpNullSpace::reserve(int variables, int equalities) {
  n_ = variables;
  me_ = equalities;
  qr_.setZero(n_, me_);
  householder_.setZero(std::max(me_, 1));
  columnNorms_.setZero(std::max(me_, 1));
  pivot_.assign(static_cast<std::size_t>(std::max(me_, 1)), 0);
  j_.setZero(n_, n_);
  wyVectors_.setZero(n_, std::max(me_, 1));
  wyFactor_.setZero(std::max(me_, 1), std::max(me_, 1));
  wyProduct_.setZero(std::max(me_, 1), n_);
  upper_.setZero(n_, n_);
  hz_.setZero(n_, n_);
  initialJ_.setZero(n_, n_);
  reusable_ = false;
  symmetricHessian_.setZero(n_, n_);
  reduced_.setZero(n_, n_);
  d_.setZero(n_);
  shareWork_.setZero(n_);
  scratch_.setZero(n_);
  small_.setZero(std::max(n_, me_));
  reflectWork_.setZero(std::max(n_, me_));
  rank_ = r_ = q_ = 0;
}

// Applies H_k to `block` (rows k..n-1 of some matrix): w' = v'B, B -= tau v w',
// as one product and one rank-1 update rather than column by column.
void QpNullSpace::reflect(int k, Eigen::Ref<Eigen::MatrixXd> block) {
  const Eigen::Index cols = block.cols(), tail = block.rows() - 1;
  if (cols == 0) return;
  auto v = qr_.col(k).tail(tail);
  auto w = reflectWork_.head(cols);
  w = block.row(0).transpose();
  w.noalias() += block.bottomRows(tail).transpose() * v;
  w *= householder_[k];
  block.row(0) -= w.transpose();
  block.bottomRows(tail).noalias() -= v * w.transpose();
}

// v <- Q'v (transpose) or Q v, Q = H_0 H_1 ... H_{rank-1}, H_k = I - tau v v', v_k = 1.
void QpNullSpace::applyReflectors(Eigen::Ref<Vector> v, bool transpose) const {
  for (int step = 0; step < rank_; ++step) {
    const int k = transpose ? step : rank_ - 1 - step;
    const int tail = n_ - k - 1;
    double w = v[k] + qr_.col(k).tail(tail).dot(v.tail(tail));
    w *= householder_[k];
    v[k] -= w;
    v.tail(tail) -= w * qr_.col(k).tail(tail);
  }
}

QpNullSpace::Outcome QpNullSpace::factorize(const Eigen::Ref<const Eigen::MatrixXd>& hessian,
                                            const Eigen::Ref<const Vector>& gradient,
                                            const Eigen::Ref<const RowMatrix>& equalityRows,
                                            const Eigen::Ref<const Vector>& equalityValues,
                                            Vector& xEqualities) {
  reusable_ = false;
  q_ = 0;
  if (!factorEqualityRows(equalityRows)) return Outcome::NumericalFailure;
  Outcome outcome = particularSolution(equalityRows, equalityValues, xEqualities);
  if (outcome == Outcome::Ok) outcome = factorReducedHessian(hessian);
  if (outcome != Outcome::Ok) return outcome;
  reusable_ = true;
  return equalityMinimiser(gradient, xEqualities);
}

QpNullSpace::Outcome QpNullSpace::refactorize(const Eigen::Ref<const Vector>& gradient,
                                              const Eigen::Ref<const RowMatrix>& equalityRows,
                                              const Eigen::Ref<const Vector>& equalityValues,
                                              Vector& xEqualities) {
  if (!reusable_) return Outcome::NumericalFailure;
  q_ = 0;
  // Undo the active set's rotations: any rotation of J gives the same M = JJ', but
  // the unrotated J makes the result bit-identical to a fresh factorize().
  j_.leftCols(r_) = initialJ_.leftCols(r_);
  const Outcome outcome = particularSolution(equalityRows, equalityValues, xEqualities);
  return outcome == Outcome::Ok ? equalityMinimiser(gradient, xEqualities) : outcome;
}

// Householder QR of A_E' with column pivoting (largest remaining column first),
// norms recomputed exactly at each step: me is small and this is rank revealing.
// False when the rows hold a NaN or an infinity.
bool QpNullSpace::factorEqualityRows(const Eigen::Ref<const RowMatrix>& equalityRows) {
  rank_ = 0;
  bool finite = true;
  if (me_ > 0) qr_ = equalityRows.transpose();
  double largest = 0.0;
  for (int k = 0; k < std::min(n_, me_); ++k) {
    int best = k;
    double bestNorm = -1.0;
    for (int c = k; c < me_; ++c) {
      const double norm = qr_.col(c).tail(n_ - k).squaredNorm();
      if (norm > bestNorm) {
        bestNorm = norm;
        best = c;
      }
    }
    if (k == 0) {
      largest = bestNorm;
      for (int c = 0; c < me_; ++c) pivot_[static_cast<std::size_t>(c)] = c;
    }
    if (!std::isfinite(bestNorm)) {
      finite = false;
      break;
    }
    if (bestNorm <= rankTolerance * rankTolerance * largest || bestNorm == 0.0) break;
    if (best != k) {
      qr_.col(k).swap(qr_.col(best));
      std::swap(pivot_[static_cast<std::size_t>(k)], pivot_[static_cast<std::size_t>(best)]);
    }
    // Reflector H = I - tau v v' with H x = beta e_1 (LAPACK dlarfg convention).
    const double alpha = qr_(k, k);
    const double norm = std::sqrt(bestNorm);
    const double beta = alpha >= 0.0 ? -norm : norm;
    const int tail = n_ - k - 1;
    householder_[k] = (beta - alpha) / beta;
    qr_.col(k).tail(tail) /= (alpha - beta);
    qr_(k, k) = beta;
    reflect(k, qr_.block(k, k + 1, n_ - k, me_ - k - 1));
    rank_ = k + 1;
  }
  r_ = n_ - rank_;
  return finite;
}

// x_p = Q [R11^-T (P'b)_1; 0] and the consistency of A_E x = b.
QpNullSpace::Outcome QpNullSpace::particularSolution(const Eigen::Ref<const RowMatrix>& equalityRows,
                                                     const Eigen::Ref<const Vector>& equalityValues,
                                                     Vector& xEqualities) {
  scratch_.setZero();
  for (int i = 0; i < rank_; ++i) {
    double value = equalityValues[pivot_[static_cast<std::size_t>(i)]];
    for (int k = 0; k < i; ++k) value -= qr_(k, i) * scratch_[k];
    scratch_[i] = value / qr_(i, i);
  }
  applyReflectors(scratch_, /*transpose=*/false);
  xEqualities = scratch_;
  if (me_ > 0) {
    const double bScale = 1.0 + equalityValues.cwiseAbs().maxCoeff();
    small_.head(me_).noalias() = equalityRows * xEqualities;
    small_.head(me_) -= equalityValues;
    if (!small_.head(me_).allFinite()) return Outcome::NumericalFailure;
    if (small_.head(me_).cwiseAbs().maxCoeff() > 1e-6 * bScale) return Outcome::Infeasible;
  }
  return Outcome::Ok;
}

// Z = Q[:, rank:] = H_0 ... H_{rank-1} [0; I], by whichever costs fewer flops
// (halved for the WY form, whose blocked products run about twice as fast):
// * the reflectors one by one, bottom up: 2 r sum_k (n - k) -- QP36 (rank 30, r 6);
// * the compact WY form (Schreiber & Van Loan 1989): Q = I - V T V' with V the unit
//   lower-trapezoidal reflectors and T upper triangular (LAPACK dlarft), so
//   Z = [0; I] - V (T V2') with V2 = V[rank:, :] is one matrix product -- the posture
//   generator (rank ~24, r ~44), where it halved the instructions of the loop.
void QpNullSpace::formNullSpaceBasis() {
  const int r = r_;
  auto z = j_.leftCols(r);
  double oneByOne = 0.0, compact = 0.0;
  for (int k = 0; k < rank_; ++k) {
    oneByOne += 2.0 * r * (n_ - k);
    compact += static_cast<double>(k) * (n_ - k) + 0.5 * k * k;
  }
  compact += 0.5 * rank_ * rank_ * r + static_cast<double>(n_) * rank_ * r;
  if (oneByOne < 0.5 * compact) {
    z.setZero();
    z.bottomRows(r).setIdentity();
    for (int k = rank_ - 1; k >= 0; --k) reflect(k, z.bottomRows(n_ - k));
    return;
  }
  auto v = wyVectors_.leftCols(rank_);
  auto t = wyFactor_.topLeftCorner(rank_, rank_);
  // V's strict upper triangle is never written: zero since reserve(). T's strict lower
  // triangle is never read. (Zeroing them per column cost 125 memset calls per
  // factorisation once GCC turned the column loops into calls.)
  for (int k = 0; k < rank_; ++k) {
    v(k, k) = 1.0;
    v.col(k).tail(n_ - k - 1) = qr_.col(k).tail(n_ - k - 1);
  }
  for (int k = 0; k < rank_; ++k) {
    // T(0:k, k) = -tau_k T(0:k, 0:k) V(:, 0:k)' v_k
    auto product = small_.head(k);  // workspace: the triangular product must not alias
    product.noalias() = v.leftCols(k).bottomRows(n_ - k).transpose() * v.col(k).tail(n_ - k);
    t.col(k).head(k).noalias() = t.topLeftCorner(k, k).triangularView<Eigen::Upper>() * product;
    t.col(k).head(k) *= -householder_[k];
    t(k, k) = householder_[k];
  }
  auto product = wyProduct_.topLeftCorner(rank_, r);
  product.noalias() = t.triangularView<Eigen::Upper>() * v.bottomRows(r).transpose();
  z.noalias() = -v * product;
  z.bottomRows(r).diagonal().array() += 1.0;
}

// Z, the reduced Hessian's Cholesky factor and J = Z L^-T (kept for refactorize()).
QpNullSpace::Outcome QpNullSpace::factorReducedHessian(const Eigen::Ref<const Eigen::MatrixXd>& hessian) {
  const int r = r_;
  formNullSpaceBasis();
  auto z = j_.leftCols(r);

  // Reduced Hessian Z'HZ = LL' (H's lower triangle read).
  // H mirrored from its lower triangle: plain products then pick Eigen's small-size
  // (coefficient-based) kernels, where selfadjoint/triangular products always block.
  symmetricHessian_.triangularView<Eigen::Lower>() = hessian;
  symmetricHessian_.triangularView<Eigen::StrictlyUpper>() = hessian.transpose();
  auto reduced = reduced_.topLeftCorner(r, r);
  if (rank_ == 0) {
    reduced = symmetricHessian_;  // Z = I: no products
  } else {
    hz_.leftCols(r).noalias() = symmetricHessian_ * z;
    // Lower triangle only (what the Cholesky factorisation reads): half the product.
    reduced.triangularView<Eigen::Lower>() = z.transpose() * hz_.leftCols(r);
  }
  for (int c = 0; c < r; ++c)
    if (!reduced.col(c).tail(r - c).allFinite()) return Outcome::NumericalFailure;
  // Relative to H's own scale too: a reduced Hessian made of round-off alone (H has no
  // curvature left on the null space of A_E) is singular, however its entries compare.
  const double scale = std::max({reduced.diagonal().cwiseAbs().maxCoeff(),
                                 symmetricHessian_.diagonal().cwiseAbs().maxCoeff(), 1e-300});
  {
    // In place, blocked (Eigen's LLT on a Ref); a pivot below 1e-14 of the
    // largest diagonal entry counts as singular, i.e. not positive definite. (Pivots
    // do not track eigenvalues: a reduced Hessian with an eigenvalue of -4e-15 against
    // 39 can pass with a last squared pivot of 7e-11; the solution's equalities are
    // checked in QpSolver::finish.)
    Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> factor(reduced);
    if (factor.info() != Eigen::Success) return Outcome::NonConvex;
    if (r > 0 && reduced.diagonal().minCoeff() <= std::sqrt(1e-14 * scale)) return Outcome::NonConvex;
  }
  // J = Z L^-T:  J L' = Z.
  reduced.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(j_.leftCols(r));

  curvatureScale_ = r > 0 ? j_.leftCols(r).squaredNorm() / r : 1.0;
  initialJ_.leftCols(r) = j_.leftCols(r);
  return Outcome::Ok;
}

// Equality-constrained minimiser x_E = x_p - J J'(H x_p + g), x_p given in xEqualities.
QpNullSpace::Outcome QpNullSpace::equalityMinimiser(const Eigen::Ref<const Vector>& gradient, Vector& xEqualities) {
  const int r = r_;
  scratch_.noalias() = symmetricHessian_ * xEqualities;
  scratch_ += gradient;
  small_.head(r).noalias() = j_.leftCols(r).transpose() * scratch_;
  xEqualities.noalias() -= j_.leftCols(r) * small_.head(r);
  return xEqualities.allFinite() ? Outcome::Ok : Outcome::NumericalFailure;
}

double QpNullSpace::direction(const Eigen::Ref<const Vector>& normal, Vector& primal, Vector& dual,
                              double& unprojected) {
  const int r = r_, q = q_;
  d_.head(r).noalias() = j_.leftCols(r).transpose() * normal;
  unprojected = d_.head(r).squaredNorm();
  primal.noalias() = j_.middleCols(q, r - q) * d_.segment(q, r - q);
  dual.head(q) = d_.head(q);
  upper_.topLeftCorner(q, q).triangularView<Eigen::Upper>().solveInPlace(dual.head(q));
  return d_.segment(q, r - q).squaredNorm();
}

double QpNullSpace::nullSpaceShare(const Eigen::Ref<const Vector>& normal) {
  const double total = normal.squaredNorm();
  if (!(total > 0.0)) return 0.0;
  shareWork_ = normal;
  applyReflectors(shareWork_, /*transpose=*/true);
  return shareWork_.tail(n_ - rank_).squaredNorm() / total;
}

bool QpNullSpace::append() {
  const int q = q_;
  if (q >= r_) return false;
  // Rotate d[q+1:] into d[q] (and J's columns alike), bottom up.
  for (int j = r_ - 1; j > q; --j) {
    const double a = d_[j - 1], b = d_[j];
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);  // entries are O(|J||n|): no overflow
    const double c = a / h, s = b / h;
    d_[j - 1] = h;
    d_[j] = 0.0;
    rotateColumns(j_, j - 1, j, c, s);
  }
  if (!(d_[q] != 0.0) || !std::isfinite(d_[q])) return false;
  if (d_[q] < 0.0) {
    d_[q] = -d_[q];
    j_.col(q) = -j_.col(q);
  }
  upper_.col(q).head(q + 1) = d_.head(q + 1);
  ++q_;
  return true;
}

void QpNullSpace::drop(int position) {
  const int q = q_;
  for (int c = position + 1; c < q; ++c) upper_.col(c - 1).head(c + 1) = upper_.col(c).head(c + 1);
  upper_.col(q - 1).setZero();
  // R is now upper Hessenberg from `position`: rotate rows (j, j+1) back to triangular.
  for (int j = position; j < q - 1; ++j) {
    const double a = upper_(j, j), b = upper_(j + 1, j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);  // entries are O(|J||n|): no overflow
    const double c = a / h, s = b / h;
    for (int l = j; l < q - 1; ++l) {
      const double t1 = upper_(j, l), t2 = upper_(j + 1, l);
      upper_(j, l) = c * t1 + s * t2;
      upper_(j + 1, l) = -s * t1 + c * t2;
    }
    upper_(j + 1, j) = 0.0;
    rotateColumns(j_, j, j + 1, c, s);
  }
  for (int j = position; j < q - 1; ++j) {
    if (upper_(j, j) < 0.0) {  // keep R's diagonal positive
      upper_.row(j).segment(j, q - 1 - j) *= -1.0;
      j_.col(j) = -j_.col(j);
    }
  }
  q_ = q - 1;
}

void QpNullSpace::solveGram(Eigen::Ref<Vector> v) const {
  const auto r = upper_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>();
  r.transpose().solveInPlace(v.head(q_));
  r.solveInPlace(v.head(q_));
}

void QpNullSpace::addActiveCombination(const Eigen::Ref<const Vector>& u, Eigen::Ref<Vector> x) {
  small_.head(q_).noalias() = upper_.topLeftCorner(q_, q_).triangularView<Eigen::Upper>() * u.head(q_);
  x.noalias() += j_.leftCols(q_) * small_.head(q_);
}

void QpNullSpace::equalityMultipliers(Eigen::Ref<Vector> residual, Eigen::Ref<Vector> y) const {
  y.setZero();
  if (rank_ == 0) return;
  applyReflectors(residual, /*transpose=*/true);
  // R11 (P'y)_1 = (Q' residual)_1, back substitution; redundant rows get 0.
  for (int i = rank_ - 1; i >= 0; --i) {
    double value = residual[i];
    for (int k = i + 1; k < rank_; ++k) value -= qr_(i, k) * residual[k];
    residual[i] = value / qr_(i, i);
  }
  for (int i = 0; i < rank_; ++i) y[pivot_[static_cast<std::size_t>(i)]] = residual[i];
}

}  // namespace stance::sqp
