#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "../../kinematics/src/batch_sincos.hpp"

namespace stance::kinematics::detail {
namespace {

TEST(BatchSinCos, MatchesTheStandardLibrary) {
  std::mt19937_64 random(9);
  for (double range : {1e-8, 0.5, 3.2, 10.0, 1e3, 9e4, 1e7}) {
    std::uniform_real_distribution<double> angle(-range, range);
    std::vector<double> x(1001), s(x.size()), c(x.size());
    for (double& v : x) v = angle(random);
    x[0] = 0.0;
    x[1] = -0.0;
    x[2] = M_PI / 4;
    x[3] = -M_PI / 2;
    batchSinCos(x.data(), static_cast<int>(x.size()), s.data(), c.data());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double tolerance = 4 * std::numeric_limits<double>::epsilon();
      ASSERT_NEAR(s[i], std::sin(x[i]), tolerance) << x[i];
      ASSERT_NEAR(c[i], std::cos(x[i]), tolerance) << x[i];
    }
  }
}

TEST(BatchSinCos, NonFiniteAnglesGiveNaN) {
  const double x[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  double s[2], c[2];
  batchSinCos(x, 2, s, c);
  for (int i = 0; i < 2; ++i) {
    EXPECT_TRUE(std::isnan(s[i]));
    EXPECT_TRUE(std::isnan(c[i]));
  }
}

}  // namespace
}  // namespace stance::kinematics::detail
