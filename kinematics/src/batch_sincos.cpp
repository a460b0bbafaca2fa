#include "batch_sincos.hpp"

#include <cmath>

namespace stance::kinematics::detail {
namespace {

// pi/2 split in three parts whose products with small integers are exact
// (Cody & Waite range reduction).
constexpr double kTwoOverPi = 0.63661977236758134308;
constexpr double kHalfPi1 = 1.5707963267341256e+00;
constexpr double kHalfPi2 = 6.07710050630396597660e-11;
constexpr double kHalfPi3 = 2.02226624871116645580e-21;
constexpr double kRoundingShift = 6755399441055744.0;  // 1.5 * 2^52: x + shift - shift rounds x
constexpr double kReducedRangeLimit = 1e5;

// Taylor coefficients (-1)^k / (2k+1)! and (-1)^k / (2k)!: on |r| <= pi/4 the
// truncation error of nine terms is below 3e-18.
constexpr double kSin[] = {1.0, -1.0 / 6, 1.0 / 120, -1.0 / 5040, 1.0 / 362880, -1.0 / 39916800,
                           1.0 / 6227020800.0, -1.0 / 1307674368000.0, 1.0 / 355687428096000.0};
constexpr double kCos[] = {1.0, -1.0 / 2, 1.0 / 24, -1.0 / 720, 1.0 / 40320, -1.0 / 3628800,
                           1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0};

}  // namespace

void batchSinCos(const double* angles, int count, double* sines, double* cosines) {
  for (int i = 0; i < count; ++i) {
    const double x = angles[i];
    const double k = (x * kTwoOverPi + kRoundingShift) - kRoundingShift;  // nearest quadrant
    const double r = ((x - k * kHalfPi1) - k * kHalfPi2) - k * kHalfPi3;  // |r| <= pi/4
    const double r2 = r * r;
    double s = kSin[8];
    double c = kCos[8];
    for (int j = 7; j >= 0; --j) {
      s = s * r2 + kSin[j];
      c = c * r2 + kCos[j];
    }
    s *= r;
    // Quadrant n = k mod 4 maps (sin r, cos r) to: 0 (s, c), 1 (c, -s), 2 (-s, -c), 3 (-c, s).
    const double half = k * 0.5;
    const bool odd = half != std::floor(half);
    const double quarter = std::floor(half) * 0.5;
    const bool negate = quarter != std::floor(quarter);
    const double a = odd ? c : s;
    const double b = odd ? -s : c;
    sines[i] = negate ? -a : a;
    cosines[i] = negate ? -b : b;
  }
  // Rare large angles: the three-part reduction loses accuracy there.
  for (int i = 0; i < count; ++i) {
    if (std::abs(angles[i]) >= kReducedRangeLimit) {
      sines[i] = std::sin(angles[i]);
      cosines[i] = std::cos(angles[i]);
    }
  }
}

}  // namespace stance::kinematics::detail
