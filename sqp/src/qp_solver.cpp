// Goldfarb-Idnani dual active-set QP (see qp.hpp), in two forms.
//
// Null space (QpNullSpace): x = x_E + J_q[:, :q] R u, a step towards p is
// d = J_q' n_p, z = J_q[:, q:] d[q:], r = R^-1 d[:q].
//
// Range space, for the active inequalities C (rows n_j' in ">= form", rhs b_j):
//   x = x_E + V u,   w = w_E + V_E u,   [V; V_E] = K^-1 [C'; 0],   G = C V = LL',
// with x_E, w_E from K [x_E; w_E] = [-g; b_E], u >= 0 the active multipliers.
// A step towards a violated constraint p (GI step 2): K [z0; w0] = [n_p; 0],
// r = G^-1 V' n_p, z = z0 - V r (primal direction), w-step w0 - V_E r.
//
// Both: the multipliers move as u(t) = u - t r, u_p(t) = t; the Schur pivot of p is n_p'z.
#include <stance/sqp/qp.hpp>

#include <algorithm>
#include <cmath>

namespace stance::sqp {

const char* toString(QpStatus status) {
  switch (status) {
    case QpStatus::Solved: return "solved";
    case QpStatus::Infeasible: return "infeasible";
    case QpStatus::NonConvex: return "non-convex";
    case QpStatus::IterationLimit: return "iteration limit";
    case QpStatus::NumericalFailure: return "numerical failure";
  }
  return "unknown";
}

void QpSolver::setup(int variables, int equalities, int inequalities, const QpSettings& settings) {
  settings_ = settings;
  n_ = variables;
  me_ = equalities;
  mi_ = inequalities;
  maxActive_ = n_;
  factorized_ = false;
  nullSpaceFactor_.reserve(n_, me_);
  kkt_.reserve(n_, me_, settings_.kktBackend);
  rowInverseNorm_.setOnes(mi_);
  rowActivity_.setZero(mi_);
  referenceLower_.setZero(mi_);
  referenceUpper_.setZero(mi_);
  referenceX_.setZero(n_);
  referenceValid_ = false;
  rowLower_.setZero(mi_);
  rowUpper_.setZero(mi_);
  boundLower_.setZero(n_);
  boundUpper_.setZero(n_);
  active_.assign(static_cast<std::size_t>(maxActive_), -1);
  previousActive_.assign(static_cast<std::size_t>(maxActive_), -1);
  isActive_.assign(static_cast<std::size_t>(2 * mi_ + 2 * n_), 0);
  activeSize_ = previousActiveSize_ = 0;
  activeMultipliers_.setZero(maxActive_);
  directionsX_.setZero(n_, maxActive_);
  directionsY_.setZero(me_, maxActive_);
  schurFactor_.setZero(maxActive_, maxActive_);
  x_.setZero(n_);
  equalityWeights_.setZero(me_);
  normal_.setZero(n_);
  stepX_.setZero(n_);
  stepY_.setZero(me_);
  stepDual_.setZero(maxActive_);
  schurRhs_.setZero(maxActive_);
  scratchX_.setZero(n_);
  scratchY_.setZero(me_);
  unconstrainedX_.setZero(n_);
  unconstrainedY_.setZero(me_);
  regularization_.setZero(me_);
  result_ = QpResult{};
  result_.x.setZero(n_);
  result_.equalityMultipliers.setZero(me_);
  result_.inequalityMultipliers.setZero(mi_);
  result_.boundMultipliers.setZero(n_);
}

double QpSolver::normalDot(int constraint, const Eigen::Ref<const Vector>& v) const {
  const double sign = (constraint & 1) ? -1.0 : 1.0;
  if (constraint < 2 * mi_) return sign * problem_->inequalityRows.row(constraint / 2).dot(v);
  return sign * v[(constraint - 2 * mi_) / 2];
}

void QpSolver::fillNormal(int constraint, Eigen::Ref<Vector> v) const {
  const double sign = (constraint & 1) ? -1.0 : 1.0;
  if (constraint < 2 * mi_) {
    v = sign * problem_->inequalityRows.row(constraint / 2).transpose();
  } else {
    v.setZero();
    v[(constraint - 2 * mi_) / 2] = sign;
  }
}

double QpSolver::constraintRhs(int constraint) const {
  if (constraint < 2 * mi_) {
    const int row = constraint / 2;
    return (constraint & 1) ? -rowUpper_[row] : rowLower_[row];
  }
  const int k = (constraint - 2 * mi_) / 2;
  return (constraint & 1) ? -boundUpper_[k] : boundLower_[k];
}

// GI step direction towards constraint p: z, r and n_p'z in stepX_, stepDual_,
// stepCurvature_ (range space also: z0, w0 in scratchX_/scratchY_, L^-1 V'n_p in
// schurRhs_, the w-step in stepY_). False when p is linearly dependent on the
// equalities and the active set.
bool QpSolver::computeStep(int constraint, bool reuseBase) {
  double unprojected = 0.0;
  const int q = activeSize_;
  if (nullSpace_) {
    fillNormal(constraint, normal_);
    stepCurvature_ = nullSpaceFactor_.direction(normal_, stepX_, stepDual_, unprojected);
    // n_p in the span of the equality rows: J'n_p is round-off, and its square
    // is no curvature (a step of slack / 1e-31 would follow). A small n'Mn may also
    // be a stiff direction (Powell's relaxation puts 1e6 x the largest curvature on
    // theta), so it is confirmed by the geometry: n_p's share outside the span is
    // below the QR's rank tolerance, as for a redundant equality row. Taking such a
    // bound for dependent made relaxed QPs, feasible by construction, report
    // infeasible (18 % of sit_glass's solves).
    if (unprojected <= settings_.dependenceTolerance * normal_.squaredNorm() * nullSpaceFactor_.curvatureScale() &&
        nullSpaceFactor_.nullSpaceShare(normal_) <=
            QpNullSpace::rankTolerance * QpNullSpace::rankTolerance)
      return false;
  } else {
    // K [z0; w0] = [n_p; 0] depends on p only: after a drop the same p reuses it.
    if (!reuseBase) {
      fillNormal(constraint, scratchX_);
      scratchY_.setZero();
      kkt_.solve(scratchX_, scratchY_);
      baseCurvature_ = normalDot(constraint, scratchX_);
    }
    unprojected = baseCurvature_;
    for (int i = 0; i < q; ++i) schurRhs_[i] = normalDot(constraint, directionsX_.col(i));
    auto lower = schurFactor_.topLeftCorner(q, q).triangularView<Eigen::Lower>();
    lower.solveInPlace(schurRhs_.head(q));
    stepDual_.head(q) = schurRhs_.head(q);
    lower.transpose().solveInPlace(stepDual_.head(q));
    stepX_ = scratchX_;
    stepX_.noalias() -= directionsX_.leftCols(q) * stepDual_.head(q);
    stepY_ = scratchY_;
    stepY_.noalias() -= directionsY_.leftCols(q) * stepDual_.head(q);
    stepCurvature_ = normalDot(constraint, stepX_);
  }
  return std::isfinite(stepCurvature_) &&
         stepCurvature_ > settings_.dependenceTolerance * std::max(unprojected, 0.0) &&
         unprojected > 0.0;
}

// Appends the constraint of the last computeStep() to the active set.
bool QpSolver::appendActive(int constraint) {
  const int q = activeSize_;
  if (q >= maxActive_ || stepCurvature_ <= 0.0) return false;
  if (nullSpace_) {
    if (!nullSpaceFactor_.append()) return false;
  } else {
    directionsX_.col(q) = scratchX_;
    directionsY_.col(q) = scratchY_;
    schurFactor_.row(q).head(q) = schurRhs_.head(q).transpose();
    schurFactor_(q, q) = std::sqrt(stepCurvature_);
  }
  active_[q] = constraint;
  activeMultipliers_[q] = 0.0;
  isActive_[constraint] = 1;
  ++activeSize_;
  return true;
}

// Removes active position `position` (range space: shift the columns and delete
// row/column `position` of the Cholesky factor of G by a rank-1 update of its
// trailing block).
void QpSolver::dropActive(int position) {
  const int q = activeSize_;
  isActive_[active_[position]] = 0;
  for (int i = position; i < q - 1; ++i) {
    active_[i] = active_[i + 1];
    activeMultipliers_[i] = activeMultipliers_[i + 1];
  }
  --activeSize_;
  if (nullSpace_) {
    nullSpaceFactor_.drop(position);
    return;
  }
  const int trailing = q - 1 - position;
  // The column below the deleted pivot, kept in schurRhs_ (free at this point).
  for (int i = 0; i < trailing; ++i) schurRhs_[i] = schurFactor_(position + 1 + i, position);
  for (int i = position; i < q - 1; ++i) {
    directionsX_.col(i) = directionsX_.col(i + 1);
    directionsY_.col(i) = directionsY_.col(i + 1);
  }
  for (int i = position + 1; i < q; ++i) {
    for (int c = 0; c < position; ++c) schurFactor_(i - 1, c) = schurFactor_(i, c);
    for (int c = position + 1; c <= i; ++c) schurFactor_(i - 1, c - 1) = schurFactor_(i, c);
  }
  schurFactor_.row(q - 1).setZero();
  schurFactor_.col(q - 1).setZero();
  // L33 L33' + s s'  (s = the deleted column's trailing part).
  for (int k = 0; k < trailing; ++k) {
    const int kk = position + k;
    const double diagonal = schurFactor_(kk, kk);
    const double radius = std::hypot(diagonal, schurRhs_[k]);
    const double c = radius / diagonal, s = schurRhs_[k] / diagonal;
    schurFactor_(kk, kk) = radius;
    for (int i = k + 1; i < trailing; ++i) {
      double& entry = schurFactor_(position + i, kk);
      entry = (entry + s * schurRhs_[i]) / c;
      schurRhs_[i] = c * schurRhs_[i] - s * entry;
    }
  }
}

// Multipliers and iterate of a given active set: u = G^-1 (b_W - C x_E), dropping
// negative ones until the state is dual feasible (for warm starts).
void QpSolver::restoreFromActiveSet() {
  for (;;) {
    const int q = activeSize_;
    for (int i = 0; i < q; ++i)
      activeMultipliers_[i] = constraintRhs(active_[i]) - normalDot(active_[i], unconstrainedX_);
    if (nullSpace_) {
      nullSpaceFactor_.solveGram(activeMultipliers_);
    } else {
      auto lower = schurFactor_.topLeftCorner(q, q).triangularView<Eigen::Lower>();
      lower.solveInPlace(activeMultipliers_.head(q));
      lower.transpose().solveInPlace(activeMultipliers_.head(q));
    }
    int worst = -1;
    double worstValue = 0.0;
    for (int i = 0; i < q; ++i) {
      if (activeMultipliers_[i] < worstValue) {
        worstValue = activeMultipliers_[i];
        worst = i;
      }
    }
    if (worst < 0) break;
    dropActive(worst);
  }
  const int q = activeSize_;
  x_ = unconstrainedX_;
  if (nullSpace_) {
    nullSpaceFactor_.addActiveCombination(activeMultipliers_, x_);
    return;
  }
  x_.noalias() += directionsX_.leftCols(q) * activeMultipliers_.head(q);
  equalityWeights_ = unconstrainedY_;
  equalityWeights_.noalias() += directionsY_.leftCols(q) * activeMultipliers_.head(q);
}

// GI step 1: the most violated inactive constraint (slack scaled by the row norm),
// or -1. A row is skipped while its slack at referenceX_ exceeds |x - referenceX_|
// (its scaled slack cannot have dropped below zero since).
int QpSolver::mostViolated() {
  const double tolerance = settings_.feasibilityTolerance;
  int violated = -1;
  double worst = -tolerance;
  auto consider = [&](int i, double lowerSlack, double upperSlack) {
    if (lowerSlack < worst && !isActive_[2 * i]) { worst = lowerSlack; violated = 2 * i; }
    if (upperSlack < worst && !isActive_[2 * i + 1]) { worst = upperSlack; violated = 2 * i + 1; }
  };
  if (mi_ > 0) {
    int candidates = mi_;
    double threshold = kInfinity;
    if (referenceValid_) {
      threshold = (x_ - referenceX_).norm() - tolerance;
      candidates = 0;
      for (int i = 0; i < mi_; ++i)
        candidates += static_cast<int>(referenceLower_[i] < threshold) | static_cast<int>(referenceUpper_[i] < threshold);
    }
    if (4 * candidates > mi_) {
      rowActivity_.noalias() = problem_->inequalityRows * x_;
      referenceLower_ = (rowActivity_ - rowLower_).cwiseProduct(rowInverseNorm_);
      referenceUpper_ = (rowUpper_ - rowActivity_).cwiseProduct(rowInverseNorm_);
      referenceX_ = x_;
      referenceValid_ = true;
      for (int i = 0; i < mi_; ++i) consider(i, referenceLower_[i], referenceUpper_[i]);
    } else {
      for (int i = 0; i < mi_; ++i) {
        if (referenceLower_[i] >= threshold && referenceUpper_[i] >= threshold) continue;
        const double ax = problem_->inequalityRows.row(i).dot(x_);
        consider(i, (ax - rowLower_[i]) * rowInverseNorm_[i], (rowUpper_[i] - ax) * rowInverseNorm_[i]);
      }
    }
  }
  for (int k = 0; k < n_; ++k) {
    const int c = 2 * mi_ + 2 * k;
    const double lowerSlack = x_[k] - boundLower_[k];
    const double upperSlack = boundUpper_[k] - x_[k];
    if (lowerSlack < worst && !isActive_[c]) { worst = lowerSlack; violated = c; }
    if (upperSlack < worst && !isActive_[c + 1]) { worst = upperSlack; violated = c + 1; }
  }
  return violated;
}

// The range-space form's regularised equalities, checked row by row where it takes a
// point for their solution: a residual beyond round-off of that row's own terms means
// they are inconsistent.
bool QpSolver::equalitiesHold(const QpProblem& problem, const Vector& x) {
  if (me_ == 0) return true;
  const double xScale = x.cwiseAbs().maxCoeff();
  scratchY_.noalias() = problem.equalityRows * x;
  scratchY_ -= problem.equalityValues;
  for (int i = 0; i < me_; ++i) {
    const double terms = std::abs(problem.equalityValues[i]) + problem.equalityRows.row(i).cwiseAbs().sum() * xScale;
    if (!(std::abs(scratchY_[i]) <= 1e-6 * (1.0 + terms))) return false;
  }
  return true;
}

// The active constraints at x_, each to the tolerance the equalities are held to
// (mostViolated checks only the inactive ones).
bool QpSolver::activeConstraintsHold() const {
  const double xScale = x_.cwiseAbs().maxCoeff();
  for (int i = 0; i < activeSize_; ++i) {
    const int c = active_[i];
    const double rhs = constraintRhs(c);
    const double rowTerms = c < 2 * mi_ ? problem_->inequalityRows.row(c / 2).cwiseAbs().sum() : 1.0;
    if (!(normalDot(c, x_) - rhs >= -1e-6 * (1.0 + std::abs(rhs) + rowTerms * xScale))) return false;
  }
  return true;
}

void QpSolver::finish(QpStatus status) {
  const QpProblem& problem = *problem_;
  QpResult& r = result_;
  r.status = status;
  r.usedNullSpace = nullSpace_;
  r.usedSparseKkt = !nullSpace_ && kkt_.usesSparse();
  if (!x_.allFinite() || !equalityWeights_.allFinite()) {
    r.status = QpStatus::NumericalFailure;
    x_.setZero();
    equalityWeights_.setZero();
    activeSize_ = 0;
  }
  r.x = x_;
  r.inequalityMultipliers.setZero();
  r.boundMultipliers.setZero();
  for (int i = 0; i < activeSize_; ++i) {
    const int c = active_[i];
    const double signedValue = (c & 1) ? activeMultipliers_[i] : -activeMultipliers_[i];
    if (c < 2 * mi_)
      r.inequalityMultipliers[c / 2] += signedValue;
    else
      r.boundMultipliers[(c - 2 * mi_) / 2] += signedValue;
  }
  r.activeCount = activeSize_;
  const bool sizesValid = problem.hessian.rows() == n_ && problem.gradient.size() == n_;
  if (sizesValid) {
    if (nullSpace_ && factorized_)
      scratchX_.noalias() = nullSpaceFactor_.symmetricHessian() * x_;
    else
      scratchX_.noalias() = problem.hessian.selfadjointView<Eigen::Lower>() * x_;
    r.objective = 0.5 * x_.dot(scratchX_) + problem.gradient.dot(x_);
  } else {
    r.objective = 0.0;
  }
  if (nullSpace_) {
    // y_E from stationarity: A_E' y_E = -(H x + g) + C'u, least squares on the QR of A_E'.
    r.equalityMultipliers.setZero();
    if (factorized_ && (r.status == QpStatus::Solved || r.status == QpStatus::IterationLimit)) {
      scratchX_ += problem.gradient;
      scratchX_ = -scratchX_;
      for (int i = 0; i < activeSize_; ++i) {
        fillNormal(active_[i], normal_);
        scratchX_ += activeMultipliers_[i] * normal_;
      }
      nullSpaceFactor_.equalityMultipliers(scratchX_, r.equalityMultipliers);
    }
  } else {
    r.equalityMultipliers = equalityWeights_;
  }
  // A solution whose objective or multipliers overflow (data near the largest double)
  // is no solution to use.
  if (r.status == QpStatus::Solved &&
      (!std::isfinite(r.objective) || !r.equalityMultipliers.allFinite() || !r.inequalityMultipliers.allFinite() ||
       !r.boundMultipliers.allFinite())) {
    r.status = QpStatus::NumericalFailure;
  }
  if (r.status == QpStatus::Solved) {
    std::copy(active_.begin(), active_.begin() + activeSize_, previousActive_.begin());
    previousActiveSize_ = activeSize_;
  }
}

const QpResult& QpSolver::solve(const QpProblem& problem, bool warmStart) {
  const bool nullSpace = !kkt_.prefersSparse(problem.hessian, problem.equalityRows);
  solveOnce(problem, warmStart, nullSpace);
  return result_;
}

const QpResult& QpSolver::resolve(const QpProblem& problem, bool warmStart) {
  // The null-space factors survive a solve (the range-space path refactorises).
  if (!(nullSpace_ && factorized_)) return solve(problem, warmStart);
  solveOnce(problem, warmStart, /*nullSpace=*/true, /*reuseFactors=*/true);
  return result_;
}

void QpSolver::solveOnce(const QpProblem& problem, bool warmStart, bool nullSpace, bool reuseFactors) {
  problem_ = &problem;
  factorized_ = false;
  referenceValid_ = false;
  result_.iterations = 0;
  activeSize_ = 0;
  std::fill(isActive_.begin(), isActive_.end(), 0);
  x_.setZero();
  equalityWeights_.setZero();
  nullSpace_ = nullSpace;
  if (problem.hessian.rows() != n_ || problem.hessian.cols() != n_ ||
      problem.equalityRows.rows() != me_ || problem.inequalityRows.rows() != mi_ ||
      problem.gradient.size() != n_ || problem.lowerBounds.size() != n_ ||
      problem.upperBounds.size() != n_ || problem.equalityValues.size() != me_ ||
      problem.inequalityLower.size() != mi_ || problem.inequalityUpper.size() != mi_ ||
      (me_ > 0 && problem.equalityRows.cols() != n_) ||
      (mi_ > 0 && problem.inequalityRows.cols() != n_)) {
    finish(QpStatus::NumericalFailure);
    return;
  }
  rowLower_ = problem.inequalityLower;
  rowUpper_ = problem.inequalityUpper;
  boundLower_ = problem.lowerBounds;
  boundUpper_ = problem.upperBounds;
  if (mi_ > 0 && !reuseFactors) rowInverseNorm_.noalias() = problem.inequalityRows.rowwise().norm();
  // A non-finite row entry makes its norm non-finite.
  if (!rowInverseNorm_.allFinite() || rowLower_.hasNaN() || rowUpper_.hasNaN() || boundLower_.hasNaN() ||
      boundUpper_.hasNaN()) {
    finish(QpStatus::NumericalFailure);
    return;
  }
  if (!reuseFactors) {
    for (int i = 0; i < mi_; ++i) rowInverseNorm_[i] = rowInverseNorm_[i] > 0.0 ? 1.0 / rowInverseNorm_[i] : 1.0;
  }

  if (nullSpace_) {
    const QpNullSpace::Outcome outcome =
        reuseFactors ? nullSpaceFactor_.refactorize(problem.gradient, problem.equalityRows, problem.equalityValues,
                                                    unconstrainedX_)
                     : nullSpaceFactor_.factorize(problem.hessian, problem.gradient, problem.equalityRows,
                                                  problem.equalityValues, unconstrainedX_);
    switch (outcome) {
      case QpNullSpace::Outcome::Ok: break;
      case QpNullSpace::Outcome::Infeasible: finish(QpStatus::Infeasible); return;
      case QpNullSpace::Outcome::NonConvex: finish(QpStatus::NonConvex); return;
      case QpNullSpace::Outcome::NumericalFailure: finish(QpStatus::NumericalFailure); return;
    }
    maxActive_ = nullSpaceFactor_.reducedDimension();
  } else {
    maxActive_ = n_;
    // d_i relative to row i's entry of A H^-1 A' (~ |a_i|^2 / |H|): as if every row
    // were scaled to unit norm. One d for all rows, relative to the largest, would make
    // the equalities of much shorter rows soft (a row of norm 3 beside rows of 1e6
    // held only to 0.2).
    const double hessianScale = std::max(problem.hessian.diagonal().cwiseAbs().maxCoeff(), 1e-300);
    for (int i = 0; i < me_; ++i) {
      regularization_[i] =
          settings_.kktRegularization * std::max(problem.equalityRows.row(i).squaredNorm() / hessianScale, 1e-200);
    }
    if (!kkt_.factorize(problem.hessian, problem.equalityRows, regularization_)) {
      finish(problem.hessian.allFinite() && problem.equalityRows.allFinite() ? QpStatus::NonConvex
                                                                              : QpStatus::NumericalFailure);
      return;
    }
    unconstrainedX_ = -problem.gradient;
    unconstrainedY_ = problem.equalityValues;
    kkt_.solve(unconstrainedX_, unconstrainedY_);
    if (!unconstrainedX_.allFinite() || !unconstrainedY_.allFinite()) {
      finish(QpStatus::NumericalFailure);
      return;
    }
    equalityWeights_ = unconstrainedY_;
    if (!equalitiesHold(problem, unconstrainedX_)) {
      finish(QpStatus::Infeasible);
      return;
    }
  }
  factorized_ = true;
  x_ = unconstrainedX_;

  if (warmStart) {
    for (int i = 0; i < previousActiveSize_; ++i) {
      const int c = previousActive_[i];
      if (isActive_[c] || !std::isfinite(constraintRhs(c))) continue;
      if (computeStep(c, false)) appendActive(c);
    }
    restoreFromActiveSet();
  }

  for (;;) {
    const int violated = mostViolated();
    if (violated < 0) {
      // The range-space form holds the equalities through a regularised KKT matrix: when
      // they and the active set are inconsistent it returns their least-squares
      // compromise instead of failing a step. That is no solution: the QP is infeasible.
      // The null-space form holds them, and its active constraints, by construction,
      // unless a nearly singular reduced Hessian magnified round-off past them: no
      // solution either.
      if (!equalitiesHold(problem, x_))
        finish(nullSpace_ ? QpStatus::NumericalFailure : QpStatus::Infeasible);
      else if (!activeConstraintsHold())
        finish(QpStatus::NumericalFailure);
      else
        finish(QpStatus::Solved);
      return;
    }

    // GI step 2: move along (z, -r) until p is satisfied or an active multiplier hits 0.
    double violatedMultiplier = 0.0;
    const int stepsBefore = result_.iterations;
    for (;;) {
      if (result_.iterations >= settings_.maxIterations) {
        finish(QpStatus::IterationLimit);
        return;
      }
      const bool primalStep = computeStep(violated, /*reuseBase=*/violatedMultiplier > 0.0 ||
                                                                  result_.iterations > stepsBefore);
      const int q = activeSize_;
      const double slack = normalDot(violated, x_) - constraintRhs(violated);
      const double fullStep = primalStep ? -slack / stepCurvature_ : kInfinity;
      double partialStep = kInfinity;
      int blocking = -1;
      for (int i = 0; i < q; ++i) {
        if (stepDual_[i] > 0.0) {
          const double ratio = activeMultipliers_[i] / stepDual_[i];
          if (ratio < partialStep) {
            partialStep = ratio;
            blocking = i;
          }
        }
      }
      const double step = std::min(fullStep, partialStep);
      ++result_.iterations;
      if (!std::isfinite(step)) {
        finish(QpStatus::Infeasible);  // GI step 2(c)(i)
        return;
      }
      activeMultipliers_.head(q) -= step * stepDual_.head(q);
      violatedMultiplier += step;
      if (!nullSpace_) equalityWeights_ += step * stepY_;
      if (primalStep) x_ += step * stepX_;
      if (primalStep && fullStep <= partialStep) {
        if (!appendActive(violated)) {
          finish(QpStatus::NumericalFailure);
          return;
        }
        activeMultipliers_[activeSize_ - 1] = violatedMultiplier;
        break;
      }
      activeMultipliers_[blocking] = 0.0;
      dropActive(blocking);
    }
  }
}

}  // namespace stance::sqp
