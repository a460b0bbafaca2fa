// stance's EPA from hand-made seeds: the degenerate simplices GJK can leave (a
// repeated point, a collinear triangle, a flat tetrahedron), a Minkowski
// difference that is a single point, and seeds it must refuse (none, or a
// tetrahedron that misses the origin). A box (8 corners and its centre) against a
// point at the box's centre: M is the box centred on the origin, depth its
// smallest half extent, along that axis.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "epa.hpp"

namespace stance::collision::detail {
namespace {

const Vector3 kHalf(0.2, 0.1, 0.05);

// Corner c of the box: bit k set means +kHalf[k]; id 8 is the centre.
std::vector<Vector3> boxWithCentre() {
  std::vector<Vector3> pts;
  for (int c = 0; c < 8; ++c)
    pts.push_back(kHalf.cwiseProduct(Vector3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1)));
  pts.push_back(Vector3::Zero());
  return pts;
}

DistanceCache seedOf(std::initializer_list<int> idsA) {
  DistanceCache seed;
  for (const int id : idsA) {
    seed.idA[seed.size] = id;
    seed.idB[seed.size] = 0;  // the point
    ++seed.size;
  }
  return seed;
}

struct BoxAgainstPoint : ::testing::Test {
  const ConvexHull hull{boxWithCentre()};
  const Shape box = Shape::convex(hull);
  const Shape point = Shape::sphere(0.0);
  const Transform pose{Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).matrix(), Vector3(0.3, -0.1, 0.2)};

  void expectExact(const DistanceCache& seed, const char* what) {
    EpaResult r;
    ASSERT_TRUE(epaPenetration(box, pose, point, pose, seed, DistanceOptions{}, r)) << what;
    EXPECT_TRUE(r.converged) << what;
    EXPECT_NEAR(r.depth, 0.05, 1e-12) << what;
    EXPECT_NEAR(std::abs(r.normal.dot(pose.rotation.col(2))), 1.0, 1e-12) << what;
  }
};

TEST_F(BoxAgainstPoint, DegenerateSeedsAreBlownUp) {
  expectExact(seedOf({8}), "the origin as a vertex");
  expectExact(seedOf({8, 8}), "a repeated point");
  expectExact(seedOf({0, 7}), "the main diagonal");
  expectExact(seedOf({0, 8, 7}), "a collinear triangle");
  // Corners (-,-,-), (+,+,-), (+,+,+), (-,-,+): a rectangle through the centre.
  expectExact(seedOf({0, 3, 7, 4}), "a flat tetrahedron");
  expectExact(seedOf({0, 3, 5, 6}), "a proper tetrahedron");
}

TEST_F(BoxAgainstPoint, SeedsThatCannotEncloseTheOriginAreRefused) {
  EpaResult r;
  EXPECT_FALSE(epaPenetration(box, pose, point, pose, DistanceCache{}, DistanceOptions{}, r));
  // Four corners of the +x half: a tetrahedron that misses the centre.
  EXPECT_FALSE(epaPenetration(box, pose, point, pose, seedOf({1, 3, 5, 7}), DistanceOptions{}, r));
  EXPECT_FALSE(epaPenetration(box, pose, point, pose, seedOf({1, 3, 5}), DistanceOptions{}, r));
}

TEST(Epa, APointMinkowskiDifferenceHasZeroDepth) {
  const ConvexHull single({Vector3(0.1, 0.2, 0.3)});
  const Transform pose(Matrix3::Identity(), Vector3(0.5, 0, 0));
  const Transform onIt(Matrix3::Identity(), Vector3(0.6, 0.2, 0.3));
  EpaResult r;
  DistanceCache seed;
  seed.size = 1;
  ASSERT_TRUE(epaPenetration(Shape::convex(single), pose, Shape::sphere(0.0), onIt, seed, DistanceOptions{}, r));
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.depth, 0.0, 1e-15);
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-15);
}

}  // namespace
}  // namespace stance::collision::detail
