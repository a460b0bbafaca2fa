// QP solver against dense references: brute force on small QPs, KKT conditions on
// QP36, special structures, infeasibility, warm starts, and both KKT paths.
#include "qp_reference.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stance/sqp/qp.hpp>
#include <stance/sqp/test_problems.hpp>

namespace stance::sqp {
namespace {

using testing::bruteForce;
using testing::kktErrors;
using testing::randomSmallQp;

QpSolver solverFor(const OwnedQp& qp, KktBackend backend = KktBackend::Automatic) {
  QpSettings settings;
  settings.kktBackend = backend;
  return QpSolver(static_cast<int>(qp.gradient.size()), static_cast<int>(qp.equalityRows.rows()),
                  static_cast<int>(qp.inequalityRows.rows()), settings);
}

TEST(QpSolver, MatchesBruteForceOnRandomSmallQps) {
  int solved = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const OwnedQp qp = randomSmallQp(4, static_cast<int>(seed % 2), 4, seed);
    QpSolver solver = solverFor(qp);
    const QpResult& r = solver.solve(qp.view());
    const auto reference = bruteForce(qp);
    ASSERT_EQ(reference.feasible, r.status == QpStatus::Solved) << "seed " << seed;
    if (!reference.feasible) continue;
    ++solved;
    EXPECT_NEAR(r.objective, reference.objective, 1e-8 * (1 + std::abs(reference.objective)))
        << "seed " << seed;
    EXPECT_LT((r.x - reference.x).cwiseAbs().maxCoeff(), 1e-6) << "seed " << seed;
    EXPECT_LT(kktErrors(qp, r).worst(), 1e-8) << "seed " << seed;
  }
  EXPECT_GT(solved, 40);
}

TEST(QpSolver, ReportsInfeasibilityLikeBruteForce) {
  int infeasible = 0;
  for (std::uint64_t seed = 100; seed < 160; ++seed) {
    const OwnedQp qp = randomSmallQp(3, 0, 5, seed, /*allowInfeasible=*/true);
    QpSolver solver = solverFor(qp);
    const QpResult& r = solver.solve(qp.view());
    const auto reference = bruteForce(qp);
    infeasible += !reference.feasible;
    if (reference.feasible) {
      ASSERT_EQ(r.status, QpStatus::Solved) << "seed " << seed;
      EXPECT_NEAR(r.objective, reference.objective, 1e-8 * (1 + std::abs(reference.objective)));
    } else {
      EXPECT_EQ(r.status, QpStatus::Infeasible) << "seed " << seed;
    }
    EXPECT_TRUE(r.x.allFinite());
  }
  EXPECT_GT(infeasible, 5);
}

TEST(QpSolver, SatisfiesKktOnHumanoidLikeQpsWithBothKktPaths) {
  for (int inequalities : {100, 300}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const OwnedQp qp = makeHumanoidLikeQp(36, 30, inequalities, seed);
      QpSolver dense = solverFor(qp, KktBackend::Dense);
      QpSolver sparse = solverFor(qp, KktBackend::Sparse);
      const QpResult& a = dense.solve(qp.view());
      const QpResult& b = sparse.solve(qp.view());
      ASSERT_EQ(a.status, QpStatus::Solved);
      ASSERT_EQ(b.status, QpStatus::Solved);
      EXPECT_FALSE(a.usedSparseKkt);
      EXPECT_TRUE(a.usedNullSpace);
      EXPECT_TRUE(b.usedSparseKkt);
      EXPECT_FALSE(b.usedNullSpace);
      EXPECT_GT(a.activeCount, 0);
      EXPECT_LT(kktErrors(qp, a).worst(), 1e-7);
      EXPECT_LT(kktErrors(qp, b).worst(), 1e-7);
      // The null-space form satisfies the equalities to round-off; the range-space
      // form's -dI block leaves residuals of O(d |y_E|) (~1e-10 here).
      EXPECT_LT(kktErrors(qp, a).primal, 1e-12);
      EXPECT_LT((a.x - b.x).cwiseAbs().maxCoeff(), 1e-8);
      EXPECT_NEAR(a.objective, b.objective, 1e-8 * (1 + std::abs(a.objective)));
    }
  }
}

// A solver that forgot its analysis answers a problem exactly as a fresh one does,
// whatever it solved before: the sparse ordering (and so the rounding) comes from the
// problem itself. Without forgetting, a pattern that covers the new one is reused.
TEST(QpSolver, AfterForgettingItsAnalysisASolverAnswersAsAFreshOne) {
  HumanoidLikeQpOptions options;
  options.variables = 120;
  options.equalities = 30;
  options.inequalities = 100;
  const OwnedQp first = makeHumanoidLikeQp(options);
  // The same problem with a sparser pattern: every other equality row loses its
  // free-flyer columns.
  OwnedQp second = first;
  for (Eigen::Index r = 0; r < second.equalityRows.rows(); r += 2) second.equalityRows.row(r).head(6).setZero();
  QpSolver fresh = solverFor(second);
  const QpResult expected = fresh.solve(second.view());
  ASSERT_EQ(expected.status, QpStatus::Solved);
  ASSERT_TRUE(expected.usedSparseKkt);
  QpSolver used = solverFor(second);
  ASSERT_EQ(used.solve(first.view()).status, QpStatus::Solved);
  const int analyses = used.kkt().sparse().symbolicAnalyses();
  ASSERT_EQ(used.solve(second.view()).status, QpStatus::Solved);
  EXPECT_EQ(used.kkt().sparse().symbolicAnalyses(), analyses);  // the first one's pattern, reused
  used.forgetAnalysis();
  const QpResult& again = used.solve(second.view());
  ASSERT_EQ(again.status, QpStatus::Solved);
  EXPECT_EQ(used.kkt().sparse().symbolicAnalyses(), analyses + 1);
  EXPECT_EQ((again.x - expected.x).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(again.iterations, expected.iterations);
}

TEST(QpSolver, DenseHessianHumanoidLikeQp) {
  HumanoidLikeQpOptions options;
  options.denseHessian = true;
  options.inequalities = 200;
  const OwnedQp qp = makeHumanoidLikeQp(options);
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    QpSolver solver = solverFor(qp, backend);
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status, QpStatus::Solved);
    EXPECT_LT(kktErrors(qp, r).worst(), 1e-7);
  }
}

TEST(QpSolver, EqualityOnlyMatchesDirectKktSolve) {
  OwnedQp qp = randomSmallQp(6, 3, 0, 7);
  qp.lowerBounds.setConstant(-kInfinity);
  qp.upperBounds.setConstant(kInfinity);
  Eigen::MatrixXd kkt = Eigen::MatrixXd::Zero(9, 9);
  kkt.topLeftCorner(6, 6) = qp.hessian;
  kkt.topRightCorner(6, 3) = qp.equalityRows.transpose();
  kkt.bottomLeftCorner(3, 6) = qp.equalityRows;
  Vector rhs(9);
  rhs << -qp.gradient, qp.equalityValues;
  const Vector reference = kkt.fullPivLu().solve(rhs);
  QpSolver solver = solverFor(qp);
  const QpResult& r = solver.solve(qp.view());
  ASSERT_EQ(r.status, QpStatus::Solved);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_LT((r.x - reference.head(6)).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((r.equalityMultipliers - reference.tail(3)).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(QpSolver, BoundsOnlyWithDiagonalHessianIsAClamp) {
  const int n = 8;
  OwnedQp qp;
  qp.hessian = Eigen::MatrixXd::Zero(n, n);
  qp.gradient.resize(n);
  qp.lowerBounds.setConstant(n, -1.0);
  qp.upperBounds.setConstant(n, 2.0);
  for (int j = 0; j < n; ++j) {
    qp.hessian(j, j) = 1.0 + j;
    qp.gradient[j] = 4.0 * (j % 3 - 1) * (1.0 + j);  // unconstrained minimiser -4, 0, 4
  }
  qp.equalityRows.resize(0, n);
  qp.equalityValues.resize(0);
  qp.inequalityRows.resize(0, n);
  qp.inequalityLower.resize(0);
  qp.inequalityUpper.resize(0);
  QpSolver solver = solverFor(qp);
  const QpResult& r = solver.solve(qp.view());
  ASSERT_EQ(r.status, QpStatus::Solved);
  for (int j = 0; j < n; ++j) {
    const double unconstrained = -qp.gradient[j] / qp.hessian(j, j);
    EXPECT_NEAR(r.x[j], std::clamp(unconstrained, -1.0, 2.0), 1e-12);
  }
  EXPECT_LT(kktErrors(qp, r).worst(), 1e-10);
}

TEST(QpSolver, DegenerateAndRedundantConstraints) {
  OwnedQp qp = randomSmallQp(5, 2, 3, 11);
  // A duplicated equality row, a duplicated inequality row, an equality row also
  // written as a two-sided inequality with l = u, and a zero row.
  const int me = 3, mi = 6;
  RowMatrix equalityRows(me, 5);
  equalityRows << qp.equalityRows, qp.equalityRows.row(0);
  Vector equalityValues(me);
  equalityValues << qp.equalityValues, qp.equalityValues[0];
  RowMatrix inequalityRows(mi, 5);
  inequalityRows << qp.inequalityRows, qp.inequalityRows.row(0), qp.equalityRows.row(1),
      RowMatrix::Zero(1, 5);
  Vector lower(mi), upper(mi);
  lower << qp.inequalityLower, qp.inequalityLower[0], qp.equalityValues[1], -1.0;
  upper << qp.inequalityUpper, qp.inequalityUpper[0], qp.equalityValues[1], 1.0;
  OwnedQp reduced = qp;
  OwnedQp degenerate = qp;
  degenerate.equalityRows = equalityRows;
  degenerate.equalityValues = equalityValues;
  degenerate.inequalityRows = inequalityRows;
  degenerate.inequalityLower = lower;
  degenerate.inequalityUpper = upper;
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    QpSolver a = solverFor(reduced, backend);
    QpSolver b = solverFor(degenerate, backend);
    const QpResult& ra = a.solve(reduced.view());
    const QpResult& rb = b.solve(degenerate.view());
    ASSERT_EQ(ra.status, QpStatus::Solved);
    ASSERT_EQ(rb.status, QpStatus::Solved);
    EXPECT_LT((ra.x - rb.x).cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT(kktErrors(degenerate, rb).worst(), 1e-6);
  }
}

TEST(QpSolver, InfeasibleConstraintSetsAreReported) {
  const int n = 3;
  auto base = [&] {
    OwnedQp qp;
    qp.hessian = Eigen::MatrixXd::Identity(n, n);
    qp.gradient = Vector::Ones(n);
    qp.equalityRows.resize(0, n);
    qp.equalityValues.resize(0);
    qp.inequalityRows.resize(0, n);
    qp.inequalityLower.resize(0);
    qp.inequalityUpper.resize(0);
    qp.lowerBounds.setConstant(n, -kInfinity);
    qp.upperBounds.setConstant(n, kInfinity);
    return qp;
  };
  OwnedQp crossingBounds = base();
  crossingBounds.lowerBounds[1] = 1.0;
  crossingBounds.upperBounds[1] = 0.0;
  OwnedQp inconsistentEqualities = base();
  inconsistentEqualities.equalityRows = RowMatrix::Ones(2, n);
  inconsistentEqualities.equalityValues = Vector::LinSpaced(2, 1.0, 2.0);
  OwnedQp conflictingRows = base();
  conflictingRows.inequalityRows = RowMatrix::Ones(2, n);
  conflictingRows.inequalityLower = Vector::Constant(2, -kInfinity);
  conflictingRows.inequalityUpper = Vector::Constant(2, kInfinity);
  conflictingRows.inequalityLower[0] = 2.0;
  conflictingRows.inequalityUpper[1] = 1.0;
  OwnedQp equalityAgainstBounds = base();
  equalityAgainstBounds.equalityRows = RowMatrix::Ones(1, n);
  equalityAgainstBounds.equalityValues = Vector::Constant(1, 5.0);
  equalityAgainstBounds.upperBounds.setConstant(1.0);
  for (const OwnedQp* qp : {&crossingBounds, &inconsistentEqualities, &conflictingRows,
                            &equalityAgainstBounds}) {
    for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
      QpSolver solver = solverFor(*qp, backend);
      const QpResult& r = solver.solve(qp->view());
      EXPECT_EQ(r.status, QpStatus::Infeasible);
      EXPECT_TRUE(r.x.allFinite());
    }
  }
}

// Equalities that non-negative variables cannot meet, with more variables than
// equalities and more active bounds than the space leaves (a balance test: is a
// point inside the cone of many force generators?). The range-space form used to
// return its regularised KKT's least-squares compromise as "solved".
TEST(QpSolver, EqualitiesOutsideTheConeOfNonNegativeVariablesAreInfeasible) {
  const int n = 128, me = 6;
  std::mt19937_64 random(17);
  std::normal_distribution<double> normal(0.0, 1.0);
  OwnedQp qp;
  qp.hessian = Eigen::MatrixXd::Identity(n, n);
  qp.gradient = Vector::Zero(n);
  qp.equalityRows.resize(me, n);
  for (int i = 0; i < me; ++i)
    for (int j = 0; j < n; ++j) qp.equalityRows(i, j) = normal(random);
  // Every column has a positive first entry: b with a negative one is out of reach.
  qp.equalityRows.row(0) = qp.equalityRows.row(0).cwiseAbs().array() + 0.1;
  qp.equalityValues = Vector::Constant(me, 0.5);
  qp.equalityValues[0] = -0.01;
  qp.inequalityRows.resize(0, n);
  qp.inequalityLower.resize(0);
  qp.inequalityUpper.resize(0);
  qp.lowerBounds.setZero(n);
  qp.upperBounds.setConstant(n, kInfinity);
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    QpSolver solver = solverFor(qp, backend);
    EXPECT_EQ(solver.solve(qp.view()).status, QpStatus::Infeasible) << static_cast<int>(backend);
  }
  // The same rows with b inside the cone: solved, the equalities met.
  qp.equalityValues = qp.equalityRows * Vector::Constant(n, 0.01);
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    QpSolver solver = solverFor(qp, backend);
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status, QpStatus::Solved) << static_cast<int>(backend);
    EXPECT_LE((qp.equalityRows * r.x - qp.equalityValues).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_GE(r.x.minCoeff(), -1e-9);
  }
}

TEST(QpSolver, WarmStartGivesTheColdSolution) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const OwnedQp qp = makeHumanoidLikeQp(36, 30, 100, seed);
    QpSolver solver = solverFor(qp);
    const QpResult cold = solver.solve(qp.view());
    ASSERT_EQ(cold.status, QpStatus::Solved);
    const QpResult& warm = solver.solve(qp.view(), /*warmStart=*/true);
    ASSERT_EQ(warm.status, QpStatus::Solved);
    EXPECT_EQ(warm.iterations, 0);  // the active set is already optimal
    EXPECT_LT((warm.x - cold.x).cwiseAbs().maxCoeff(), 1e-9);

    // A perturbed problem: warm from the old active set = cold on the new problem.
    OwnedQp moved = qp;
    moved.gradient += 0.3 * Vector::Ones(36);
    moved.inequalityUpper.array() += 0.05;
    QpSolver reference = solverFor(moved);
    const QpResult coldMoved = reference.solve(moved.view());
    const QpResult& warmMoved = solver.solve(moved.view(), true);
    ASSERT_EQ(warmMoved.status, QpStatus::Solved);
    EXPECT_LT((warmMoved.x - coldMoved.x).cwiseAbs().maxCoeff(), 1e-8);
    EXPECT_LT(kktErrors(moved, warmMoved).worst(), 1e-7);
  }
}

// A second-order correction changes only the right-hand sides and the gradient:

// The solver's restoration shortcut solves a relaxed QP whose outcome it may not
// use, then puts the warm start back: the next warm solve must be the one it would
// have been, iteration for iteration.
TEST(QpSolver, RestoredWarmStartIsTheOneSavedBeforeAnotherSolve) {
  const OwnedQp first = makeHumanoidLikeQp(36, 30, 100, 7);
  OwnedQp other = first;
  other.gradient -= 0.5 * Vector::Ones(36);
  other.inequalityUpper.array() -= 0.02;
  OwnedQp next = first;
  next.gradient += 0.2 * Vector::Ones(36);

  QpSolver reference = solverFor(first);
  ASSERT_EQ(reference.solve(first.view()).status, QpStatus::Solved);
  const QpResult expected = reference.solve(next.view(), /*warmStart=*/true);
  ASSERT_EQ(expected.status, QpStatus::Solved);

  QpSolver solver = solverFor(first);
  ASSERT_EQ(solver.solve(first.view()).status, QpStatus::Solved);
  std::vector<int> saved;
  solver.saveWarmStart(saved);
  EXPECT_FALSE(saved.empty());
  ASSERT_EQ(solver.solve(other.view(), true).status, QpStatus::Solved);
  std::vector<int> changed;
  solver.saveWarmStart(changed);
  EXPECT_NE(changed, saved);  // else the test would prove nothing
  solver.restoreWarmStart(saved);
  const QpResult& restored = solver.solve(next.view(), true);
  ASSERT_EQ(restored.status, QpStatus::Solved);
  EXPECT_EQ(restored.iterations, expected.iterations);
  EXPECT_EQ(restored.x, expected.x);  // bit for bit
}
// resolve() reuses the factors (which the previous solve's active set rotated) and
// must give what a fresh solver gives; on the range-space path it refactorises.
TEST(QpSolver, ResolveWithNewRightHandSidesGivesTheFreshSolution) {
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      HumanoidLikeQpOptions options;
      options.variables = 48;
      options.equalities = 18;
      options.inequalities = 150;
      options.denseHessian = true;
      options.seed = seed;
      const OwnedQp qp = makeHumanoidLikeQp(options);
      QpSolver solver = solverFor(qp, backend);
      const QpResult first = solver.solve(qp.view());
      ASSERT_EQ(first.status, QpStatus::Solved);
      ASSERT_GT(first.activeCount, 0);  // J was rotated
      OwnedQp corrected = qp;
      corrected.gradient += 0.2 * Vector::Ones(qp.gradient.size());
      corrected.equalityValues.array() += 0.01;
      corrected.inequalityUpper.array() -= 0.02;
      corrected.upperBounds.array() -= 0.01;
      for (bool warm : {false, true}) {
        QpSolver fresh = solverFor(corrected, backend);
        const QpResult expected = fresh.solve(corrected.view());
        ASSERT_EQ(expected.status, QpStatus::Solved);
        solver.solve(qp.view());  // the factors of qp again, rotated by its active set
        const QpResult& again = solver.resolve(corrected.view(), warm);
        ASSERT_EQ(again.status, QpStatus::Solved) << seed;
        // Cold, the reused factors are the fresh ones bit for bit (J J' is the same for
        // any rotation of J, so only the rounding would tell a stale J).
        if (!warm) {
          EXPECT_EQ((again.x - expected.x).cwiseAbs().maxCoeff(), 0.0) << seed;
        }
        EXPECT_LT((again.x - expected.x).cwiseAbs().maxCoeff(), 1e-9) << seed;
        EXPECT_LT((again.equalityMultipliers - expected.equalityMultipliers).cwiseAbs().maxCoeff(),
                  1e-7 * (1.0 + expected.equalityMultipliers.cwiseAbs().maxCoeff()))
            << seed;
        EXPECT_LT(kktErrors(corrected, again).worst(), 1e-7) << seed;
      }
    }
  }
  // Nothing to reuse after a failed factorisation: resolve() is a solve().
  const OwnedQp qp = makeHumanoidLikeQp(36, 30, 100, 3);
  QpSolver solver = solverFor(qp, KktBackend::Dense);
  OwnedQp broken = qp;
  broken.hessian(0, 0) = std::nan("");
  EXPECT_EQ(solver.solve(broken.view()).status, QpStatus::NumericalFailure);
  QpSolver fresh = solverFor(qp, KktBackend::Dense);
  const QpResult expected = fresh.solve(qp.view());
  const QpResult& again = solver.resolve(qp.view());
  ASSERT_EQ(again.status, QpStatus::Solved);
  EXPECT_LT((again.x - expected.x).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(QpSolver, NullSpaceFormNeedsConvexityOnTheEqualitiesOnly) {
  // H = diag(1, -1, 2) is indefinite, but x2 = 1 leaves a convex QP in (x1, x3).
  OwnedQp qp;
  qp.hessian = Eigen::MatrixXd::Zero(3, 3);
  qp.hessian.diagonal() << 1.0, -1.0, 2.0;
  qp.gradient.resize(3);
  qp.gradient << -1.0, 5.0, 2.0;
  qp.equalityRows = RowMatrix::Zero(1, 3);
  qp.equalityRows(0, 1) = 1.0;
  qp.equalityValues = Vector::Ones(1);
  qp.inequalityRows = RowMatrix::Ones(1, 3);
  qp.inequalityLower = Vector::Constant(1, -kInfinity);
  qp.inequalityUpper = Vector::Constant(1, 1.5);
  qp.lowerBounds = Vector::Constant(3, -kInfinity);
  qp.upperBounds = Vector::Constant(3, kInfinity);
  QpSolver solver = solverFor(qp, KktBackend::Dense);
  const QpResult& r = solver.solve(qp.view());
  ASSERT_EQ(r.status, QpStatus::Solved);
  EXPECT_TRUE(r.usedNullSpace);
  // Unconstrained in (x1, x3): (1, -1), x1 + x2 + x3 = 1 <= 1.5 holds.
  EXPECT_NEAR(r.x[0], 1.0, 1e-12);
  EXPECT_NEAR(r.x[1], 1.0, 1e-12);
  EXPECT_NEAR(r.x[2], -1.0, 1e-12);
  EXPECT_LT(kktErrors(qp, r).worst(), 1e-12);
  // Tightening the row to <= 0.5 makes it active: x1 + x3 = -0.5 on the null space.
  qp.inequalityUpper[0] = 0.5;
  const QpResult& tight = solver.solve(qp.view());
  ASSERT_EQ(tight.status, QpStatus::Solved);
  EXPECT_NEAR(tight.x[0] + tight.x[1] + tight.x[2], 0.5, 1e-12);
  EXPECT_LT(kktErrors(qp, tight).worst(), 1e-12);
}

// (The range-space form's soft equalities instead trade an equality residual for
// the violated row; only the null-space form is held to the exact answer here.)
TEST(QpSolver, InequalityInTheSpanOfTheEqualitiesIsDependentNotAHugeStep) {
  // Row 0 = equality row 0 + 2 equality row 1: fixed at b0 + 2 b1 = 3 on the manifold.
  OwnedQp qp = randomSmallQp(5, 2, 2, 21);
  qp.equalityValues << 1.0, 1.0;
  qp.inequalityRows.row(0) = qp.equalityRows.row(0) + 2.0 * qp.equalityRows.row(1);
  qp.inequalityLower[0] = -kInfinity;
  qp.lowerBounds.setConstant(-kInfinity);
  qp.upperBounds.setConstant(kInfinity);
  qp.inequalityLower[1] = -kInfinity;
  qp.inequalityUpper[1] = kInfinity;
  for (double upper : {4.0, 2.0}) {  // satisfied (3 <= 4), then violated (3 > 2)
    qp.inequalityUpper[0] = upper;
    QpSolver solver = solverFor(qp, KktBackend::Dense);
    const QpResult& r = solver.solve(qp.view());
    EXPECT_EQ(r.status, upper > 3.0 ? QpStatus::Solved : QpStatus::Infeasible) << "upper " << upper;
    EXPECT_TRUE(r.x.allFinite());
    EXPECT_LT(r.x.cwiseAbs().maxCoeff(), 1e6);
    if (upper > 3.0) {
      EXPECT_LT(kktErrors(qp, r).worst(), 1e-8);
    }
  }
}

// A bound whose direction is almost, not exactly, in the span of the equalities,
// among variables of very different curvature (as in Powell's relaxed QP, whose
// theta carries 1e6 x the largest curvature): n'Mn is small next to the mean, yet
// the bound is independent and the QP feasible.
TEST(QpSolver, BoundNearlyInTheSpanOfTheEqualitiesIsNotTakenForDependent) {
  OwnedQp qp;
  qp.hessian = Eigen::Vector3d(1.0, 1.0, 1e-6).asDiagonal();
  qp.gradient.setZero(3);
  qp.equalityRows.resize(1, 3);
  qp.equalityRows << 1.0, 0.01, 0.0;  // x0 + 0.01 x1 = 1
  qp.equalityValues.setConstant(1, 1.0);
  qp.inequalityRows.resize(0, 3);
  qp.inequalityLower.resize(0);
  qp.inequalityUpper.resize(0);
  qp.lowerBounds.setConstant(3, -kInfinity);
  qp.upperBounds.setConstant(3, kInfinity);
  qp.upperBounds[0] = 0.5;  // forces x1 = 50
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    QpSolver solver = solverFor(qp, backend);
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status, QpStatus::Solved) << (backend == KktBackend::Dense ? "dense" : "sparse");
    EXPECT_NEAR(r.x[0], 0.5, 1e-9);
    EXPECT_NEAR(r.x[1], 50.0, 1e-6);
    EXPECT_LT(kktErrors(qp, r).worst(), 1e-8);
  }
}

TEST(QpSolver, FarRowsSkippedByTheSlackBoundGiveTheSameSolution) {
  // Many rows far from active (wide bounds) around a few tight ones: the skipping
  // scan must pick exactly the violated rows a full scan would.
  OwnedQp qp = makeHumanoidLikeQp(36, 30, 300, 4);
  for (int i = 0; i < 300; i += 3) {
    qp.inequalityLower[i] -= 50.0;
    qp.inequalityUpper[i] += 50.0;
  }
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    QpSolver solver = solverFor(qp, backend);
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status, QpStatus::Solved);
    EXPECT_LT(kktErrors(qp, r).worst(), 1e-7);
  }
}

TEST(QpSolver, NonConvexAndNonFiniteDataGiveAStatus) {
  OwnedQp qp = randomSmallQp(4, 1, 2, 3);
  OwnedQp indefinite = qp;
  indefinite.hessian = -Eigen::MatrixXd::Identity(4, 4);
  QpSolver solver = solverFor(qp);
  EXPECT_EQ(solver.solve(indefinite.view()).status, QpStatus::NonConvex);
  OwnedQp nan = qp;
  nan.gradient[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(nan.view()).status, QpStatus::NumericalFailure);
  EXPECT_TRUE(solver.result().x.allFinite());
  OwnedQp nanRow = qp;
  nanRow.inequalityRows(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(solver.solve(nanRow.view()).status, QpStatus::NumericalFailure);
  EXPECT_EQ(solver.solve(qp.view()).status, QpStatus::Solved);
}


// Found by fuzz_qp (fuzz/corpus/qp/regression_*), each a regression test here too.

OwnedQp unconstrained(int n) {
  OwnedQp qp;
  qp.hessian = Eigen::MatrixXd::Identity(n, n);
  qp.gradient = Vector::Zero(n);
  qp.equalityRows.resize(0, n);
  qp.equalityValues.resize(0);
  qp.inequalityRows.resize(0, n);
  qp.inequalityLower.resize(0);
  qp.inequalityUpper.resize(0);
  qp.lowerBounds = Vector::Constant(n, -kInfinity);
  qp.upperBounds = Vector::Constant(n, kInfinity);
  return qp;
}

// The range-space form regularised every equality by one d relative to the longest
// row: a row of norm 3 beside rows of 1e6 was held only to 0.2.
TEST(QpSolver, AShortEqualityRowBesideLongOnesIsHeldOnBothKktPaths) {
  OwnedQp qp = unconstrained(5);
  Eigen::MatrixXd m(5, 5);
  m << 2, 1, 0, 0, 1, 1, 3, 1, 0, 0, 0, 1, 4, 1, 0, 0, 0, 1, 5, 1, 1, 0, 0, 1, 6;
  qp.hessian = m.transpose() * m;
  qp.gradient << -3.25, -3.25, -1.15625, 3.65625, -3.15625;
  qp.equalityRows.resize(3, 5);
  qp.equalityRows << 0.9375, -2.15625, 0.75, 1.5, 0, -1e6, -1e6, 3.15625, -0.5625, -3.0625, 1e6, 1e6, 1e6, 1e6, 1e6;
  qp.equalityValues.resize(3);
  qp.equalityValues << -1.3125, 0, 1e6;
  for (KktBackend backend : {KktBackend::Sparse, KktBackend::Dense}) {
    QpSolver solver = solverFor(qp, backend);
    const QpResult& r = solver.solve(qp.view());
    ASSERT_EQ(r.status, QpStatus::Solved);
    const Vector residual = qp.equalityRows * r.x - qp.equalityValues;
    EXPECT_LT(std::abs(residual[0]), 1e-8);
    EXPECT_LT(std::abs(residual[1]), 1e-8 * 1e6);
    EXPECT_LT(std::abs(residual[2]), 1e-8 * 1e6);
  }
}

// H = c 11' is positive semi-definite and has no curvature at all across rows that
// span 1: the reduced Hessian is round-off, which the null-space form took for a
// positive definite matrix (and "solved" with the equalities off by 12).
TEST(QpSolver, AReducedHessianOfRoundOffIsNotConvex) {
  OwnedQp qp = unconstrained(5);
  qp.hessian = Eigen::MatrixXd::Constant(5, 5, 2.8125);
  qp.gradient = Vector::Constant(5, 2.8125);
  qp.equalityRows.resize(3, 5);
  qp.equalityRows << 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 2.8125, 1.5625,
      -1.1875, -1.78125, 0.71875;
  qp.equalityValues.resize(3);
  qp.equalityValues << 2.8125, 2.8125, -2.625;
  QpSolver solver = solverFor(qp, KktBackend::Dense);
  EXPECT_EQ(solver.solve(qp.view()).status, QpStatus::NonConvex);
}

// H = M'M singular, three equalities, a warm solve: the null-space form's reduced
// Hessian passed its pivot test, the inequality row it made active was missed by 4e-3 (round-off
// magnified by a nearly singular factor), and the result was "solved". An active
// constraint that does not hold is no solution.
TEST(QpSolver, AnActiveRowMissedThroughANearlySingularFactorIsNoSolution) {
  OwnedQp qp = unconstrained(8);
  qp.hessian << 94.974609375, 93.8173828125, 95.033203125, 93.919921875, 96.146484375, 94.7548828125, 96.205078125,
      91.3046875, 93.8173828125, 105.0048828125, 83.6455078125, 88.3955078125, 78.8955078125, 84.8330078125,
      78.6455078125, 89.0205078125, 95.033203125, 83.6455078125, 110.8583984375, 109.4482421875, 112.2685546875,
      110.505859375, 112.3427734375, 106.6689453125, 93.919921875, 88.3955078125, 109.4482421875, 113.6787109375,
      105.2177734375, 110.505859375, 104.9951171875, 114.0166015625, 96.146484375, 78.8955078125, 112.2685546875,
      105.2177734375, 119.3193359375, 110.505859375, 119.6904296875, 99.3212890625, 94.7548828125, 84.8330078125,
      110.505859375, 110.505859375, 110.505859375, 110.505859375, 110.505859375, 108.505859375, 96.205078125,
      78.6455078125, 112.3427734375, 104.9951171875, 119.6904296875, 110.505859375, 120.0771484375, 98.9345703125,
      91.3046875, 89.0205078125, 106.6689453125, 114.0166015625, 99.3212890625, 108.505859375, 98.9345703125,
      116.3271484375;
  qp.gradient << 3.96875, 3.96875, 3.96875, 0, 3.96875, 3.96875, 3.96875, 3.96875;
  qp.equalityRows.resize(3, 8);
  qp.equalityRows << 3.96875, -2.1875, 3.96875, 3.96875, 3.96875, 3.8125, 3.96875, 3.96875, 3.96875, 3.96875,
      3.96875, -1.65625, -3.125, -2.8125, -3.5, 3.65625, -3.96875, -4, -4, -4, -4, -4, -4, -4;
  qp.equalityValues.resize(3);
  qp.equalityValues << 3.96875, 1.90625, -3.5;
  qp.inequalityRows = RowMatrix::Zero(3, 8);
  qp.inequalityRows.row(0) << -0.34375, 0, 0, 1.78125, 0.375, -3.09375, -1.625, 0;
  qp.inequalityLower = Vector::Constant(3, -kInfinity);
  qp.inequalityUpper.resize(3);
  qp.inequalityUpper << -2.5, 3.96875, 3.96875;
  qp.upperBounds = Vector::Constant(8, 3.96875);
  QpSolver solver = solverFor(qp, KktBackend::Dense);
  solver.solve(qp.view());
  // Warm, from the active set found, with the gradient changed.
  qp.gradient << 5.953125, 5.953125, 5.953125, 1.984375, 5.953125, 5.953125, 5.953125, 3.78125;
  const QpResult& r = solver.solve(qp.view(), true);
  // Solved, then held; or any other status (which one depends on the platform's
  // rounding: a numerical failure on x86-64, another on arm64).
  if (r.status == QpStatus::Solved) {
    EXPECT_LE(qp.inequalityRows.row(0).dot(r.x), -2.5 + 1e-6);
    EXPECT_LE(r.x.maxCoeff(), 3.96875 + 1e-6);
  }
}

// Right-hand sides near the largest double: x is finite, its objective overflows.
TEST(QpSolver, AnObjectiveThatOverflowsIsANumericalFailure) {
  OwnedQp qp = unconstrained(2);
  qp.hessian << 2.84375, -0.96875, -0.96875, 1.0;
  qp.equalityRows.resize(2, 2);
  qp.equalityRows << -0.96875, 3.84375, -2.90625, -3.34375;
  qp.equalityValues.resize(2);
  qp.equalityValues << -1e300, -1.53125;
  QpSolver solver = solverFor(qp, KktBackend::Dense);
  const QpResult& r = solver.solve(qp.view());
  EXPECT_EQ(r.status, QpStatus::NumericalFailure);
  EXPECT_TRUE(r.x.allFinite());
}

}  // namespace
}  // namespace stance::sqp
