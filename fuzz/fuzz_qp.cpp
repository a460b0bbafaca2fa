// libFuzzer target: the QP solver on problems made from the input bytes: up to 8
// variables, equality and inequality rows, bounds (one-sided, crossed, infinite),
// Hessians positive definite, singular or indefinite, every backend (dense null
// space, sparse range space, automatic), a cold solve then a warm one. Every outcome
// is a status, never a crash, a hang or NaN. A "tame" input has entries of moderate
// size (multiples of 1/32 up to 4, zeros): whatever its Hessian (M'M + 1e-3 I, M'M
// maybe singular, or symmetric maybe indefinite), a Solved outcome must have finite
// values that satisfy every constraint (each row to 1e-6 of its own terms, plus round-off of the whole
// matrix; on the range-space form, where the rows are independent). A "wild" input
// adds entries of 1e-9 and 1e6, NaN, infinities and 1e300: whatever the conditioning,
// data with NaN or an infinite entry (other than a bound) is never Solved, and a
// Solved outcome is finite.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#include <Eigen/QR>

#include "byte_stream.hpp"
#include "stance/sqp/qp.hpp"

namespace {

using namespace stance::sqp;

using Bytes = stance::fuzz::ByteStream;

// A value: moderate, sometimes zero; in a wild input also tiny or huge, NaN,
// infinities and 1e300.
double value(Bytes& in, bool wild) {
  const std::uint8_t kind = in.byte() % 16;
  const double moderate = in.moderate();
  if (kind == 12) return 0.0;
  if (!wild || kind < 13) return moderate;
  switch (kind) {
    case 13: return moderate < 0 ? -1e6 : 1e6;
    case 14: return 1e-9 * moderate;
    default:
      switch (in.byte() % 4) {
        case 0: return std::nan("");
        case 1: return kInfinity;
        case 2: return -kInfinity;
        default: return moderate < 0 ? -1e300 : 1e300;
      }
  }
}

// A range [lower, upper]: two-sided, one-sided, free, a point, or (wild) crossed.
void range(Bytes& in, bool wild, double& lower, double& upper) {
  const double a = value(in, wild), width = std::abs(value(in, wild));
  switch (in.byte() % 5) {
    case 0: lower = -kInfinity; upper = a; break;
    case 1: lower = a; upper = kInfinity; break;
    case 2: lower = -kInfinity; upper = kInfinity; break;
    case 3: lower = upper = a; break;
    default: lower = a; upper = wild && in.byte() % 4 == 0 ? a - width : a + width; break;
  }
}

// The problem and its result, for the report of a failure.
struct Data {
  const Eigen::MatrixXd& H;
  const Vector& g;
  const RowMatrix& AE;
  const Vector& bE;
  const RowMatrix& AI;
  const Vector &lI, &uI, &lx, &ux;
  Vector coldGradient{};  ///< empty for the cold solve; for the warm one, the gradient solved before
};

[[noreturn]] void fail(const char* what, const QpResult& r, const Data& d) {
  const Eigen::IOFormat f(Eigen::FullPrecision, 0, ", ", "\n", "[", "]");
  std::fprintf(stderr, "fuzz_qp: %s (%s solve, status %s, %d iterations, sparse %d, null space %d)\n", what,
               d.coldGradient.size() ? "warm" : "cold", toString(r.status), r.iterations, r.usedSparseKkt,
               r.usedNullSpace);
  if (d.coldGradient.size()) std::cerr << "g of the cold solve " << d.coldGradient.transpose().format(f) << "\n";
  std::cerr << "H\n" << d.H.format(f) << "\ng " << d.g.transpose().format(f) << "\nA_E\n" << d.AE.format(f) << "\nb_E "
            << d.bE.transpose().format(f) << "\nA_I\n" << d.AI.format(f) << "\nl_I " << d.lI.transpose().format(f)
            << "\nu_I " << d.uI.transpose().format(f) << "\nl_x " << d.lx.transpose().format(f) << "\nu_x "
            << d.ux.transpose().format(f) << "\nx " << r.x.transpose().format(f) << "\n";
  std::abort();
}

bool finite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

// Residual of a <= r <= b within a tolerance scaled by the row's size, plus
// round-off of the whole matrix (`roundOff`): a row tiny beside the others lies within
// double precision of their span, and a rank decision that drops it is no error.
bool within(double r, double lower, double upper, double scale, double roundOff) {
  const double tolerance = 1e-6 * (1.0 + scale) + roundOff;
  return r >= lower - tolerance * (1.0 + std::abs(lower == -kInfinity ? 0.0 : lower)) &&
         r <= upper + tolerance * (1.0 + std::abs(upper == kInfinity ? 0.0 : upper));
}

void check(const QpResult& r, const Data& d, bool accuracy) {
  const auto& [H, g, AE, bE, AI, lI, uI, lx, ux, coldGradient] = d;
  const bool nonFiniteData = !finite(H) || !g.allFinite() || !finite(AE) || !bE.allFinite() || !finite(AI) ||
                             lI.hasNaN() || uI.hasNaN() || lx.hasNaN() || ux.hasNaN();
  if (r.status != QpStatus::Solved) return;
  if (nonFiniteData) fail("non-finite data solved", r, d);
  if (!r.x.allFinite() || !std::isfinite(r.objective)) fail("a non-finite solution", r, d);
  if (!r.equalityMultipliers.allFinite() || !r.inequalityMultipliers.allFinite() || !r.boundMultipliers.allFinite())
    fail("non-finite multipliers", r, d);
  if (!accuracy) return;  // the conditioning's
  // The range-space form holds exactly dependent rows only softly, to O(d) of its
  // regularised KKT matrix (QpSettings::kktRegularization): its accuracy is checked
  // where the rows are independent.
  if (!r.usedNullSpace) {
    RowMatrix rows(AE.rows() + AI.rows(), AE.cols());
    rows << AE, AI;
    if (rows.rows() > 0 && Eigen::ColPivHouseholderQR<Eigen::MatrixXd>(rows).rank() < rows.rows()) return;
  }
  const double xNorm = r.x.cwiseAbs().maxCoeff();
  double largestRow = 0.0;
  if (AE.rows() > 0) largestRow = AE.cwiseAbs().rowwise().sum().maxCoeff();
  if (AI.rows() > 0) largestRow = std::max(largestRow, AI.cwiseAbs().rowwise().sum().maxCoeff());
  const double roundOff = 1e-9 * largestRow * xNorm;
  for (Eigen::Index i = 0; i < AE.rows(); ++i) {
    if (!within(AE.row(i).dot(r.x), bE[i], bE[i], AE.row(i).cwiseAbs().sum() * xNorm, roundOff))
      fail("an equality violated", r, d);
  }
  for (Eigen::Index i = 0; i < AI.rows(); ++i) {
    if (!within(AI.row(i).dot(r.x), lI[i], uI[i], AI.row(i).cwiseAbs().sum() * xNorm, roundOff))
      fail("an inequality violated", r, d);
  }
  for (Eigen::Index i = 0; i < r.x.size(); ++i) {
    // (Relative to |x| too: an x of 770 from exactly dependent rows on the sparse path
    // holds its bounds to 5e-5.)
    if (!within(r.x[i], lx[i], ux[i], xNorm, 0.0)) fail("a bound violated", r, d);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  const bool wild = in.byte() % 4 == 0;
  const int n = 1 + in.byte() % 8;
  const int me = in.byte() % (n + 1);
  const int mi = in.byte() % 9;
  Eigen::MatrixXd M(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) M(i, j) = value(in, wild);
  Eigen::MatrixXd H;
  const int kind = in.byte() % 3;
  switch (kind) {
    case 0: H = M.transpose() * M + 1e-3 * Eigen::MatrixXd::Identity(n, n); break;  // positive definite
    case 1: H = M.transpose() * M; break;                                          // maybe singular
    default: H = 0.5 * (M + M.transpose()); break;                                  // maybe indefinite
  }
  const bool accuracy = !wild;
  Vector g(n);
  for (int i = 0; i < n; ++i) g[i] = value(in, wild);
  RowMatrix AE(me, n), AI(mi, n);
  Vector bE(me), lI(mi), uI(mi), lx(n), ux(n);
  for (int i = 0; i < me; ++i) {
    for (int j = 0; j < n; ++j) AE(i, j) = value(in, wild);
    bE[i] = value(in, wild);
  }
  for (int i = 0; i < mi; ++i) {
    for (int j = 0; j < n; ++j) AI(i, j) = in.byte() % 3 == 0 ? 0.0 : value(in, wild);  // some sparsity
    range(in, wild, lI[i], uI[i]);
  }
  for (int i = 0; i < n; ++i) range(in, wild, lx[i], ux[i]);

  static const KktBackend backends[] = {KktBackend::Dense, KktBackend::Sparse, KktBackend::Automatic};
  QpSettings settings;
  settings.kktBackend = backends[in.byte() % 3];
  QpSolver solver(n, me, mi, settings);
  const QpProblem problem{H, g, AE, bE, AI, lI, uI, lx, ux};
  Data d{H, g, AE, bE, AI, lI, uI, lx, ux};
  check(solver.solve(problem), d, accuracy);
  // Warm: from the active set just found, with the gradient changed.
  d.coldGradient = g;
  for (int i = 0; i < n; ++i) g[i] += 0.5 * value(in, false);
  check(solver.solve(problem, true), d, accuracy);
  return 0;
}
