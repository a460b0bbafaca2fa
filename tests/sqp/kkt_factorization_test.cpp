// The dense and the sparse KKT paths solve the same regularised system, and the
// sparse path reuses its symbolic analysis while the pattern does not grow.
#include <gtest/gtest.h>
#include <stance/sqp/kkt.hpp>
#include <stance/sqp/test_problems.hpp>

#include <Eigen/LU>

namespace stance::sqp {
namespace {

Eigen::MatrixXd assemble(const OwnedQp& qp, double regularization) {
  const Eigen::Index n = qp.hessian.rows(), m = qp.equalityRows.rows();
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n + m, n + m);
  k.topLeftCorner(n, n) = qp.hessian;
  k.topRightCorner(n, m) = qp.equalityRows.transpose();
  k.bottomLeftCorner(m, n) = qp.equalityRows;
  k.bottomRightCorner(m, m) = -regularization * Eigen::MatrixXd::Identity(m, m);
  return k;
}

TEST(KktFactorization, DenseAndSparseAgreeWithDirectSolve) {
  const double regularization = 1e-10;
  for (bool denseHessian : {false, true}) {
    HumanoidLikeQpOptions options;
    options.denseHessian = denseHessian;
    const OwnedQp qp = makeHumanoidLikeQp(options);
    const Eigen::MatrixXd k = assemble(qp, regularization);
    Vector rhs = Vector::LinSpaced(k.rows(), -1.0, 2.0);
    const Vector reference = k.fullPivLu().solve(rhs);
    for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
      KktFactorization kkt;
      kkt.reserve(36, 30, backend);
      ASSERT_TRUE(kkt.factorize(qp.hessian, qp.equalityRows, Vector::Constant(qp.equalityRows.rows(), regularization)));
      Vector top = rhs.head(36), bottom = rhs.tail(30);
      kkt.solve(top, bottom);
      EXPECT_LT((top - reference.head(36)).cwiseAbs().maxCoeff(), 1e-9);
      EXPECT_LT((bottom - reference.tail(30)).cwiseAbs().maxCoeff(), 1e-8);
    }
  }
}

TEST(KktFactorization, SparseReusesSymbolicAnalysis) {
  OwnedQp qp = makeHumanoidLikeQp(36, 30, 0, 4);
  SparseKkt kkt;
  kkt.reserve(36, 30);
  ASSERT_TRUE(kkt.factorize(qp.hessian, qp.equalityRows, Vector::Constant(qp.equalityRows.rows(), 1e-12)));
  EXPECT_EQ(kkt.symbolicAnalyses(), 1);
  // New values, same pattern; and a pattern that shrinks: no new analysis.
  qp.hessian *= 2.0;
  qp.equalityRows *= 0.5;
  ASSERT_TRUE(kkt.factorize(qp.hessian, qp.equalityRows, Vector::Constant(qp.equalityRows.rows(), 1e-12)));
  qp.equalityRows(0, 0) = 0.0;
  ASSERT_TRUE(kkt.factorize(qp.hessian, qp.equalityRows, Vector::Constant(qp.equalityRows.rows(), 1e-12)));
  EXPECT_EQ(kkt.symbolicAnalyses(), 1);
  // A new nonzero outside the pattern forces one.
  qp.equalityRows(0, 35) = 1.0;
  qp.equalityRows(0, 6) = 0.0;
  ASSERT_TRUE(kkt.factorize(qp.hessian, qp.equalityRows, Vector::Constant(qp.equalityRows.rows(), 1e-12)));
  EXPECT_EQ(kkt.symbolicAnalyses(), 2);
  // Humanoid structure: the factor stays far from dense (66*67/2 = 2211).
  EXPECT_LT(kkt.factorNonzeros(), 1500);
}

TEST(KktFactorization, RejectsIndefiniteHessian) {
  const OwnedQp qp = makeHumanoidLikeQp(36, 30, 0, 2);
  const Eigen::MatrixXd indefinite = -qp.hessian;
  for (KktBackend backend : {KktBackend::Dense, KktBackend::Sparse}) {
    KktFactorization kkt;
    kkt.reserve(36, 30, backend);
    EXPECT_FALSE(kkt.factorize(indefinite, qp.equalityRows, Vector::Constant(qp.equalityRows.rows(), 1e-12)));
  }
}

}  // namespace
}  // namespace stance::sqp

namespace stance::sqp {
namespace {

TEST(KktFactorization, AutomaticRuleFollowsSizeAndFill) {
  KktFactorization small;
  const OwnedQp qp36 = makeHumanoidLikeQp(36, 30, 0, 1);
  small.reserve(36, 30, KktBackend::Automatic);
  ASSERT_TRUE(small.factorize(qp36.hessian, qp36.equalityRows, Vector::Constant(qp36.equalityRows.rows(), 1e-12)));
  EXPECT_FALSE(small.usesSparse());  // 66 rows: dense
  // 240 rows of humanoid rows: the free flyer fills the factor, so dense again.
  const OwnedQp big = makeHumanoidLikeQp(130, 110, 0, 1);
  KktFactorization humanoid;
  humanoid.reserve(130, 110, KktBackend::Automatic);
  ASSERT_TRUE(humanoid.factorize(big.hessian, big.equalityRows, Vector::Constant(big.equalityRows.rows(), 1e-12)));
  EXPECT_FALSE(humanoid.usesSparse());
  // A diagonal H with local (banded) rows stays sparse.
  const int n = 150, m = 100;
  Eigen::MatrixXd h = Eigen::MatrixXd::Identity(n, n);
  RowMatrix rows = RowMatrix::Zero(m, n);
  for (int i = 0; i < m; ++i) rows(i, i) = 1.0, rows(i, i + 1) = -1.0;
  KktFactorization banded;
  banded.reserve(n, m, KktBackend::Automatic);
  ASSERT_TRUE(banded.factorize(h, rows, Vector::Constant(rows.rows(), 1e-12)));
  EXPECT_TRUE(banded.usesSparse());
}

}  // namespace
}  // namespace stance::sqp
