// Pair queries: closed forms vs GJK vs a brute-force dual distance on random poses.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "shape_sampling.hpp"
#include "stance/collision/distance.hpp"

namespace stance::collision {
namespace {

using testing::bruteForceSignedDistance;
using testing::membershipViolation;
using testing::randomPose;
using testing::randomUnit;
using testing::supportValue;

std::vector<Vector3> randomHullPoints(std::mt19937_64& rng, int count, const Vector3& scale) {
  std::vector<Vector3> pts;
  for (int i = 0; i < count; ++i) pts.push_back(randomUnit(rng).cwiseProduct(scale));
  return pts;
}

struct Catalogue {
  std::unique_ptr<ConvexHull> hull;
  std::vector<std::pair<std::string, Shape>> shapes;
  explicit Catalogue(std::mt19937_64& rng) {
    hull = std::make_unique<ConvexHull>(randomHullPoints(rng, 30, Vector3(0.25, 0.15, 0.2)));
    shapes = {{"sphere", Shape::sphere(0.12)},
              {"capsule", Shape::capsule(0.08, 0.4)},
              {"box", Shape::box(Vector3(0.3, 0.2, 0.5))},
              {"roundedBox", Shape::box(Vector3(0.3, 0.2, 0.5), 0.03)},
              {"hull", Shape::convex(*hull)},
              {"roundedHull", Shape::convex(*hull, 0.02)}};
  }
};

// Checks the invariants every result must satisfy. The witness points and the
// normal certify the distance: points in the shapes bound it from above, the
// normal (as a separating direction) bounds it from below, and when apart both
// bounds equal r.distance. Penetration has only the lower bound, so it is also
// compared with the brute-force sampled dual distance.
void expectConsistent(const Shape& a, const Transform& pa, const Shape& b, const Transform& pb,
                      const DistanceResult& r, double tolerance, const std::string& what) {
  ASSERT_EQ(r.status, QueryStatus::Ok) << what;
  ASSERT_TRUE(std::isfinite(r.distance)) << what;
  EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12) << what;
  EXPECT_NEAR(r.normal.dot(r.pointB - r.pointA), r.distance, 1e-9) << what;
  if (r.distance > 0.0) {
    EXPECT_LE((r.pointB - r.pointA - r.distance * r.normal).norm(), 1e-9) << what;
  }
  EXPECT_LE(membershipViolation(a, pa, r.pointA), tolerance) << what;
  EXPECT_LE(membershipViolation(b, pb, r.pointB), tolerance) << what;
  const double lowerBound = -supportValue(a, pa, r.normal) - supportValue(b, pb, -r.normal);
  EXPECT_NEAR(lowerBound, r.distance, tolerance) << what << " method " << int(r.method);
  const double sampled = bruteForceSignedDistance(a, pa, b, pb);
  // r.distance is achieved by its normal (checked above), so it is <= the true
  // maximum; no sampled direction may do better.
  EXPECT_GE(r.distance, sampled - 1e-9) << what << " method " << int(r.method);
}

// Calls check(nameA, a, pa, nameB, b, pb, result, trial) for `trials` random pose
// pairs of every ordered pair of catalogue shapes.
template <typename Check>
void forEveryPosedPair(const Catalogue& cat, std::mt19937_64& rng, int trials, double spread, Check&& check) {
  for (const auto& [nameA, a] : cat.shapes) {
    for (const auto& [nameB, b] : cat.shapes) {
      for (int trial = 0; trial < trials; ++trial) {
        const Transform pa = randomPose(rng, spread), pb = randomPose(rng, spread);
        DistanceResult r;
        computeDistance(a, pa, b, pb, r);
        check(nameA, a, pa, nameB, b, pb, r, trial);
      }
    }
  }
}

TEST(Distance, EveryPairTypeAgreesWithBruteForceAndGjk) {
  std::mt19937_64 rng(7);
  Catalogue cat(rng);
  int separated = 0, penetrating = 0;
  forEveryPosedPair(cat, rng, 80, 0.4,
                    [&](const std::string& nameA, const Shape& a, const Transform& pa, const std::string& nameB,
                        const Shape& b, const Transform& pb, const DistanceResult& r, int trial) {
                      const std::string what = nameA + " vs " + nameB + " trial " + std::to_string(trial);
                      expectConsistent(a, pa, b, pb, r, 1e-9, what);
                      (r.distance > 0 ? separated : penetrating)++;
                      DistanceResult g;
                      computeDistanceGjk(a, pa, b, pb, g);
                      ASSERT_EQ(g.status, QueryStatus::Ok) << what;
                      EXPECT_NEAR(g.distance, r.distance, r.distance > 0 && g.distance > 0 ? 1e-8 : 2e-5) << what;
                    });
  EXPECT_GT(separated, 700);
  EXPECT_GT(penetrating, 600);
}

// With the default options no pair reaches libccd (whose EPA allocates with
// malloc): closed forms or GJK for every pair, separating axes for intersecting
// boxes, stance's EPA for intersecting pairs with a hull; and nothing allocates,
// neither operator new nor malloc. libccd's EPA, asked for, is seen to malloc.
TEST(Distance, DefaultPenetrationIsStanceEpaAndAllocatesNothing) {
  std::mt19937_64 rng(41);
  Catalogue cat(rng);
  int penetratingBoxPairs = 0, hullPenetrations = 0;
  stance::testing::AllocationScope scope;
  forEveryPosedPair(cat, rng, 60, 0.2,
                    [&](const std::string& nameA, const Shape& a, const Transform&, const std::string& nameB,
                        const Shape& b, const Transform&, const DistanceResult& r, int) {
                      const bool hull = a.core == CoreType::Hull || b.core == CoreType::Hull;
                      EXPECT_TRUE(r.method != Method::LibccdEpa && r.method != Method::Mpr)
                          << nameA << " vs " << nameB << " method " << int(r.method);
                      EXPECT_TRUE(hull || r.method != Method::Epa) << nameA << " vs " << nameB;
                      EXPECT_EQ(r.status, QueryStatus::Ok) << nameA << " vs " << nameB;
                      if (hull && r.distance < 0.0) hullPenetrations += r.method == Method::Epa;
                      penetratingBoxPairs += a.core == CoreType::Box && b.core == CoreType::Box && r.distance < 0.0;
                    });
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(scope.mallocs(), 0u);
  EXPECT_GT(penetratingBoxPairs, 100);
  EXPECT_GT(hullPenetrations, 100);  // the test does see EPA where it is used
  if (stance::testing::mallocCounted()) {
    DistanceOptions libccd;
    libccd.penetration = PenetrationMethod::LibccdEpa;
    const Shape& hull = cat.shapes[4].second;
    DistanceResult r;
    stance::testing::AllocationScope reference;
    computeDistance(hull, Transform(), hull, Transform(Matrix3::Identity(), Vector3(0.05, 0, 0)), r, nullptr, libccd);
    EXPECT_EQ(r.method, Method::LibccdEpa);
    EXPECT_GT(reference.mallocs(), 0u);  // the counter sees a C library's malloc
  }
}

// The hull support scans vertices 4 at a time where the build has AVX2: it must
// find a farthest vertex, the lowest-index one on exact ties, for every hull size
// (partial last blocks) and direction.
TEST(ConvexHull, SupportIsTheFirstFarthestVertex) {
  std::mt19937_64 rng(47);
  for (int n = 1; n <= 13; ++n) {
    const ConvexHull hull(randomHullPoints(rng, n, Vector3(0.3, 0.2, 0.1)));
    for (int trial = 0; trial < 200; ++trial) {
      const Vector3 d = randomUnit(rng);
      const int found = hull.support(d);
      ASSERT_GE(found, 0);
      ASSERT_LT(found, n);
      for (int i = 0; i < n; ++i) EXPECT_LE(hull.vertices[i].dot(d), hull.vertices[found].dot(d) + 1e-15);
    }
  }
  // A cube listed twice, with interior points: axis directions tie on 4 corners.
  std::vector<Vector3> points;
  for (int copy = 0; copy < 2; ++copy) {
    points.push_back(Vector3(0.01, 0.02, 0.0));
    for (int c = 0; c < 8; ++c) points.push_back(Vector3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1));
  }
  const ConvexHull cube(points);
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      const Vector3 d = sign * Vector3::Unit(axis);
      int first = -1;
      for (int i = 0; i < static_cast<int>(points.size()) && first < 0; ++i)
        if (points[i].dot(d) == 1.0) first = i;
      EXPECT_EQ(cube.support(d), first) << axis << " " << sign;
    }
  }
  EXPECT_EQ(ConvexHull({}).support(Vector3::UnitX()), -1);
}

TEST(Distance, TouchingShapesGiveZeroDistance) {
  std::mt19937_64 rng(11);
  Catalogue cat(rng);
  for (const auto& [nameA, a] : cat.shapes) {
    for (const auto& [nameB, b] : cat.shapes) {
      for (int trial = 0; trial < 20; ++trial) {
        const Transform pa = randomPose(rng, 0.3);
        Transform pb = randomPose(rng, 0.3);
        pb.translation = pa.translation + 1.5 * randomUnit(rng);  // apart
        DistanceResult r;
        computeDistance(a, pa, b, pb, r);
        pb.translation -= r.distance * r.normal;  // slide B onto A along the normal
        computeDistance(a, pa, b, pb, r);
        ASSERT_EQ(r.status, QueryStatus::Ok);
        EXPECT_NEAR(r.distance, 0.0, 1e-7) << nameA << " vs " << nameB;
        EXPECT_NEAR(r.normal.norm(), 1.0, 1e-12);
      }
    }
  }
}

TEST(Distance, CoincidentCentresAndDeepPenetration) {
  std::mt19937_64 rng(13);
  Catalogue cat(rng);
  for (const auto& [nameA, a] : cat.shapes) {
    for (const auto& [nameB, b] : cat.shapes) {
      for (int trial = 0; trial < 10; ++trial) {
        const Transform pa = randomPose(rng, 0.3);
        Transform pb = randomPose(rng, 0.3);
        pb.translation = pa.translation + pa.rotation * a.centre() - pb.rotation * b.centre();
        if (trial == 0) pb.rotation = pa.rotation;  // identical placement
        DistanceResult r;
        computeDistance(a, pa, b, pb, r);
        const std::string what = nameA + " vs " + nameB;
        EXPECT_LT(r.distance, 0.0) << what;
        expectConsistent(a, pa, b, pb, r, 1e-9, what);
      }
    }
  }
}

TEST(Distance, ParallelAndCrossingCapsules) {
  const Shape cap = Shape::capsule(0.05, 0.6);
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 500; ++trial) {
    const Transform pa = randomPose(rng, 0.5);
    Transform pb = pa;
    const Vector3 side = pa.rotation * Vector3(1, 0, 0);
    const Vector3 along = pa.rotation * Vector3(0, 0, 1);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    pb.translation += (0.2 * uni(rng)) * side + (0.7 * uni(rng)) * along;
    if (trial % 3 == 1) pb.rotation = pa.rotation * Eigen::AngleAxisd(M_PI, Vector3::UnitX()).matrix();  // anti-parallel
    if (trial % 3 == 2) {  // crossing through each other's axis
      pb.translation = pa.translation + (0.3 * uni(rng)) * along;
      pb.rotation = pa.rotation * Eigen::AngleAxisd(M_PI / 2, Vector3::UnitX()).matrix();
    }
    DistanceResult r;
    computeDistance(cap, pa, cap, pb, r);
    expectConsistent(cap, pa, cap, pb, r, 1e-9, "capsules " + std::to_string(trial));
  }
}

TEST(Distance, DegenerateHullsMatchTheirClosedForms) {
  std::mt19937_64 rng(19);
  const ConvexHull point({Vector3(0, 0, 0), Vector3(0, 0, 0)});
  const ConvexHull segment({Vector3(0, 0, -0.2), Vector3(0, 0, 0.2), Vector3(0, 0, 0.1)});
  const ConvexHull square({Vector3(-0.1, -0.2, 0), Vector3(0.1, -0.2, 0), Vector3(0.1, 0.2, 0),
                           Vector3(-0.1, 0.2, 0), Vector3(0, 0, 0)});
  const std::pair<Shape, Shape> equivalents[] = {
      {Shape::convex(point, 0.1), Shape::sphere(0.1)},
      {Shape::convex(segment, 0.05), Shape::capsule(0.05, 0.4)},
      {Shape::convex(square), Shape::box(Vector3(0.2, 0.4, 0.0))},
      {Shape::convex(square, 0.01), Shape::box(Vector3(0.22, 0.42, 0.02), 0.01)}};
  const Shape others[] = {Shape::sphere(0.1), Shape::capsule(0.05, 0.3), Shape::box(Vector3(0.2, 0.3, 0.1))};
  for (const auto& [hullShape, closed] : equivalents) {
    for (const Shape& other : others) {
      for (int trial = 0; trial < 200; ++trial) {
        const Transform pa = randomPose(rng, 0.3), pb = randomPose(rng, 0.3);
        DistanceResult viaHull, viaClosed;
        computeDistance(hullShape, pa, other, pb, viaHull);
        computeDistance(closed, pa, other, pb, viaClosed);
        ASSERT_EQ(viaHull.status, QueryStatus::Ok);
        const double tol = viaHull.distance > 1e-6 ? 1e-8 : 3e-5;
        EXPECT_NEAR(viaHull.distance, viaClosed.distance, tol)
            << "closed " << int(closed.core) << " other " << int(other.core) << " brute "
            << bruteForceSignedDistance(closed, pa, other, pb);
        EXPECT_NEAR(viaHull.normal.norm(), 1.0, 1e-12);
      }
    }
  }
}

TEST(Distance, HalfSpaceAgainstEveryShape) {
  std::mt19937_64 rng(23);
  Catalogue cat(rng);
  const Shape floor = Shape::halfSpace();
  for (const auto& [name, s] : cat.shapes) {
    for (int trial = 0; trial < 200; ++trial) {
      const Transform plane = randomPose(rng, 0.3), ps = randomPose(rng, 0.5);
      const Vector3 n = plane.rotation.col(2);
      const double expected = -supportValue(s, ps, -n) - n.dot(plane.translation);
      DistanceResult r, flipped;
      computeDistance(s, ps, floor, plane, r);
      computeDistance(floor, plane, s, ps, flipped);
      ASSERT_EQ(r.status, QueryStatus::Ok);
      EXPECT_NEAR(r.distance, expected, 1e-12) << name;
      EXPECT_NEAR(flipped.distance, expected, 1e-12);
      EXPECT_TRUE(r.normal.isApprox(-n, 1e-12));
      EXPECT_TRUE(flipped.normal.isApprox(n, 1e-12));
      EXPECT_NEAR(n.dot(r.pointB - plane.translation), 0.0, 1e-12);
      EXPECT_LE(membershipViolation(s, ps, r.pointA), 1e-9);
    }
  }
  DistanceResult r;
  EXPECT_EQ(computeDistance(floor, Transform(), floor, Transform(), r), QueryStatus::Unsupported);
}

TEST(Distance, WarmStartGivesTheSameAnswerInFewerIterations) {
  std::mt19937_64 rng(29);
  const ConvexHull hullA(randomHullPoints(rng, 30, Vector3(0.2, 0.2, 0.2)));
  const ConvexHull hullB(randomHullPoints(rng, 30, Vector3(0.3, 0.1, 0.2)));
  const Shape a = Shape::convex(hullA), b = Shape::convex(hullB);
  DistanceCache cache;
  int coldIterations = 0, warmIterations = 0;
  Transform pa = randomPose(rng, 0.1), pb = randomPose(rng, 0.1);
  pb.translation = pa.translation + Vector3(0.6, 0.1, 0.0);
  for (int step = 0; step < 300; ++step) {
    pb.translation += 0.002 * randomUnit(rng);
    pb.rotation = pb.rotation * Eigen::AngleAxisd(0.01, randomUnit(rng)).matrix();
    DistanceResult cold, warm;
    computeDistance(a, pa, b, pb, cold);
    computeDistance(a, pa, b, pb, warm, &cache);
    ASSERT_EQ(warm.status, QueryStatus::Ok);
    EXPECT_NEAR(cold.distance, warm.distance, 1e-9);
    EXPECT_LE((cold.pointA - warm.pointA).norm(), 1e-6);
    coldIterations += cold.iterations;
    warmIterations += warm.iterations;
  }
  EXPECT_LT(warmIterations, coldIterations);
}

TEST(Distance, QueriesDoNotAllocateAndRejectNonFiniteInput) {
  std::mt19937_64 rng(31);
  Catalogue cat(rng);
  std::vector<Transform> poses;
  for (int i = 0; i < 64; ++i) poses.push_back(randomPose(rng, 0.4));
  DistanceCache cache;
  DistanceOptions mpr;
  mpr.penetration = PenetrationMethod::Mpr;
  int penetrating = 0;
  stance::testing::AllocationScope scope;  // every pair type, apart and penetrating, EPA and MPR
  for (const DistanceOptions& options : {DistanceOptions{}, mpr})
    for (const auto& [nameA, a] : cat.shapes)
      for (const auto& [nameB, b] : cat.shapes)
        for (int i = 0; i + 1 < 64; ++i) {
          DistanceResult r;
          computeDistance(a, poses[i], b, poses[i + 1], r, &cache, options);
          computeDistance(a, poses[i], b, poses[i + 1], r, nullptr, options);
          penetrating += r.distance < 0.0;
        }
  EXPECT_EQ(scope.allocations(), 0u);
  EXPECT_EQ(scope.mallocs(), 0u);
  EXPECT_GT(penetrating, 500);
  Transform nan;
  nan.translation.x() = std::nan("");
  for (const auto& [name, s] : cat.shapes) {
    DistanceResult r;
    EXPECT_EQ(computeDistance(s, nan, cat.shapes[1].second, Transform(), r), QueryStatus::InvalidInput) << name;
    EXPECT_TRUE(std::isfinite(r.distance));
  }
}

}  // namespace
}  // namespace stance::collision

namespace stance::collision {
namespace {

// At kinks (parallel capsule axes, a box face parallel to a plane or to another
// face) the distance is a minimum over a set of witness pairs. The returned
// gradient comes from one pair of the set, so it over-estimates the distance to
// first order in every direction: d(x + h) <= d(x) + g . h + O(|h|^2), the
// inequality that makes it an element of the (Clarke) generalised gradient.
TEST(Distance, GradientAtKinksIsAValidSubgradient) {
  std::mt19937_64 rng(37);
  struct Case {
    Shape a, b;
    Transform pa, pb;
  };
  const Transform identity;
  const Case cases[] = {
      {Shape::capsule(0.05, 0.4), Shape::capsule(0.05, 0.4), identity,
       Transform(Matrix3::Identity(), Vector3(0.2, 0.0, 0.1))},  // parallel, overlapping
      {Shape::box(Vector3(0.2, 0.2, 0.2)), Shape::halfSpace(), Transform(Matrix3::Identity(), Vector3(0, 0, 0.3)),
       identity},  // face parallel to the floor
      {Shape::box(Vector3(0.2, 0.2, 0.2), 0.02), Shape::box(Vector3(0.3, 0.3, 0.1)), identity,
       Transform(Matrix3::Identity(), Vector3(0.05, 0.02, 0.3))},  // rounded box over a box, faces parallel
      {Shape::capsule(0.05, 0.4), Shape::box(Vector3(0.5, 0.5, 0.1)), identity,
       Transform(Eigen::AngleAxisd(M_PI / 2, Vector3::UnitY()).matrix(), Vector3(0.2, 0.0, 0.0))},  // capsule along a face
  };
  for (const Case& c : cases) {
    DistanceResult r;
    computeDistance(c.a, c.pa, c.b, c.pb, r);
    ASSERT_EQ(r.status, QueryStatus::Ok);
    for (int trial = 0; trial < 500; ++trial) {
      // Move B by a small twist (v, w) about its origin.
      const double size = 1e-3;
      const Vector3 v = size * testing::randomUnit(rng), w = size * testing::randomUnit(rng);
      Transform moved = c.pb;
      moved.translation += v;
      moved.rotation = Eigen::AngleAxisd(w.norm(), w.normalized()).matrix() * c.pb.rotation;
      DistanceResult after;
      computeDistance(c.a, c.pa, c.b, moved, after);
      const double predicted = r.distance + r.normal.dot(v + w.cross(r.pointB - c.pb.translation));
      EXPECT_LE(after.distance, predicted + 10.0 * size * size);  // O(|h|^2): curvature over d ~ 0.1
    }
  }
}

}  // namespace
}  // namespace stance::collision
