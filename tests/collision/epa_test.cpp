// stance's EPA (the default penetration of pairs with a hull) against references
// on thousands of intersecting pose pairs. The depth is the minimum over unit u of
// the support overlap h_A(u) + h_B(-u): over 3000 sampled directions and a local
// search (a one-sided check: no sampled direction may beat EPA), and exactly over
// every candidate facet normal of the Minkowski difference (face normals and edge
// cross products, by brute force). Also libccd's EPA (PenetrationMethod::LibccdEpa)
// and, for boxes given as hulls of their corners, the exact separating-axis test.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "shape_sampling.hpp"
#include "stance/collision/distance.hpp"

namespace stance::collision {
namespace {

using testing::bruteForceSignedDistance;
using testing::facetSignedDistance;
using testing::polytopeFeatures;
using testing::randomPose;
using testing::randomUnit;
using testing::supportValue;

// Largest disagreements seen over a set of pairs, printed for the record.
struct Agreement {
  int pairs = 0;
  double depth = 0.0;  // max |depth - reference depth|
  double angle = 0.0;  // max angle between the normals (rad) where the optimum is unique
  int ties = 0;        // pairs whose normals differ but give the same depth (several optima)
  void add(double depthError, const Vector3& n, const Vector3& reference, double tieTolerance,
           double referenceDepthAlongN) {
    ++pairs;
    depth = std::max(depth, depthError);
    const double a = std::acos(std::clamp(n.dot(reference), -1.0, 1.0));
    // A different direction that certifies the same depth is another optimum, not an error.
    if (a > 1e-3 && std::abs(referenceDepthAlongN) <= tieTolerance) {
      ++ties;
      return;
    }
    angle = std::max(angle, a);
  }
  void print(const char* what) const {
    std::printf("[ EPA      ] %-34s pairs %5d  max depth error %.2e  max angle %.2e rad  ties %d\n", what, pairs,
                depth, angle, ties);
  }
};

std::vector<Vector3> ellipsoidPoints(std::mt19937_64& rng, int count, const Vector3& scale) {
  std::vector<Vector3> pts;
  for (int i = 0; i < count; ++i) pts.push_back(randomUnit(rng).cwiseProduct(scale));
  return pts;
}

std::vector<Vector3> boxCorners(const Vector3& half) {
  std::vector<Vector3> pts;
  for (int c = 0; c < 8; ++c) pts.emplace_back(c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(),
                                               c & 4 ? half.z() : -half.z());
  return pts;
}

// Overlap of the cores along unit u (from A to B): h_A(u) + h_B(-u), i.e. minus
// the signed distance that u certifies.
double overlap(const Shape& a, const Transform& pa, const Shape& b, const Transform& pb, const Vector3& u) {
  return supportValue(a, pa, u) + supportValue(b, pb, -u);
}

// B moved so that its hull's centroid (or core centre) sits on A's.
Transform coincident(const Shape& a, const Transform& pa, const Shape& b, Transform pb) {
  auto centre = [](const Shape& s) { return s.core == CoreType::Hull ? s.hull->centroid : s.centre(); };
  pb.translation = pa.act(centre(a)) - pb.rotation * centre(b);
  return pb;
}

struct Hulls {
  std::vector<std::unique_ptr<ConvexHull>> storage;
  std::vector<std::pair<std::string, Shape>> shapes;
  std::vector<testing::PolytopeFeatures> features;
  const ConvexHull& add(std::vector<Vector3> pts) {
    storage.push_back(std::make_unique<ConvexHull>(std::move(pts)));
    return *storage.back();
  }
  explicit Hulls(std::mt19937_64& rng) {
    shapes = {{"hull30", Shape::convex(add(ellipsoidPoints(rng, 30, Vector3(0.25, 0.15, 0.2))))},
              {"hull12", Shape::convex(add(ellipsoidPoints(rng, 12, Vector3(0.1, 0.2, 0.15))))},
              {"hull60cloud", Shape::convex(add([&] {  // interior points and near-coplanar faces
                 std::vector<Vector3> pts;
                 std::uniform_real_distribution<double> uni(-0.15, 0.15);
                 for (int i = 0; i < 60; ++i) pts.emplace_back(uni(rng), uni(rng), 0.5 * uni(rng));
                 return pts;
               }()))},
              {"boxHull", Shape::convex(add(boxCorners(Vector3(0.2, 0.1, 0.05))))},
              {"flatSquare", Shape::convex(add({Vector3(-0.1, -0.2, 0), Vector3(0.1, -0.2, 0), Vector3(0.1, 0.2, 0),
                                                Vector3(-0.1, 0.2, 0), Vector3(0, 0, 0)}))},
              {"segmentHull", Shape::convex(add({Vector3(0, 0, -0.2), Vector3(0, 0, 0.2), Vector3(0, 0, 0.05)}))},
              {"box", Shape::box(Vector3(0.3, 0.2, 0.1))},
              {"capsule", Shape::capsule(0.0, 0.3)},
              {"sphere", Shape::sphere(0.0)}};
    for (const auto& named : shapes) features.push_back(polytopeFeatures(named.second));
  }
};

enum class Placement { Random, Deep, Coincident, Touching, Coplanar };

// Calls check(index of A, pa, index of B, pb, what) for `count` intersecting placements of every
// ordered pair of shapes of which at least one is a hull.
void forIntersectingPairs(const Hulls& set, std::mt19937_64& rng, int count, Placement placement,
                          const std::function<void(int, const Transform&, int, const Transform&,
                                                   const std::string&)>& check) {
  for (std::size_t ia = 0; ia < set.shapes.size(); ++ia) {
    for (std::size_t ib = 0; ib < set.shapes.size(); ++ib) {
      const auto& [nameA, a] = set.shapes[ia];
      const auto& [nameB, b] = set.shapes[ib];
      if (a.core != CoreType::Hull && b.core != CoreType::Hull) continue;
      for (int found = 0, attempt = 0; found < count && attempt < 200 * count; ++attempt) {
        Transform pa = randomPose(rng, 0.2), pb = randomPose(rng, 0.2);
        if (placement == Placement::Deep) pb = coincident(a, pa, b, pb), pb.translation += 0.03 * randomUnit(rng);
        if (placement == Placement::Coincident) pb = coincident(a, pa, b, pb);
        if (placement == Placement::Coplanar) {  // same plane: a flat Minkowski difference for flat pairs
          pb.rotation = pa.rotation * Eigen::AngleAxisd(3.0 * randomUnit(rng).x(), Vector3::UnitZ()).matrix();
          pb.translation = pa.translation + pa.rotation * Vector3(0.1 * randomUnit(rng).x(), 0.1 * randomUnit(rng).y(), 0);
        }
        DistanceResult r;
        computeDistance(a, pa, b, pb, r);
        if (!(r.distance < (placement == Placement::Coplanar ? 1e-12 : 0.0))) continue;
        if (placement == Placement::Touching) {  // slide B out along the normal onto A's surface
          pb.translation -= r.distance * r.normal;
        }
        check(static_cast<int>(ia), pa, static_cast<int>(ib), pb, nameA + " vs " + nameB + " trial " + std::to_string(attempt));
        ++found;
      }
    }
  }
}

TEST(Epa, DepthAndDirectionMatchBruteForceAndLibccd) {
  std::mt19937_64 rng(101);
  const Hulls set(rng);
  DistanceOptions libccd;
  libccd.penetration = PenetrationMethod::LibccdEpa;
  const struct {
    Placement placement;
    const char* name;
    int count;
  } cases[] = {{Placement::Random, "random", 30},
               {Placement::Deep, "deep", 15},
               {Placement::Coincident, "coincident centres", 10},
               {Placement::Touching, "touching", 15},
               {Placement::Coplanar, "coplanar", 5}};
  Agreement allExact, allLibccd;
  double sampledWorse = 0.0;  // how far the sampled optimum falls short of EPA's
  int epaPairs = 0, betterThanLibccd = 0;
  for (const auto& c : cases) {
    Agreement exact, withLibccd;
    forIntersectingPairs(set, rng, c.count, c.placement,
                         [&](int ia, const Transform& pa, int ib, const Transform& pb, const std::string& what) {
                           const Shape& a = set.shapes[ia].second;
                           const Shape& b = set.shapes[ib].second;
                           DistanceResult r, reference;
                           computeDistance(a, pa, b, pb, r);
                           computeDistance(a, pa, b, pb, reference, nullptr, libccd);
                           ASSERT_EQ(r.status, QueryStatus::Ok) << what;
                           ASSERT_TRUE(std::isfinite(r.distance)) << what;
                           ASSERT_NEAR(r.normal.norm(), 1.0, 1e-12) << what;
                           epaPairs += r.method == Method::Epa;
                           // The normal certifies the depth: the overlap along it is -distance.
                           EXPECT_NEAR(overlap(a, pa, b, pb, r.normal), -r.distance, 1e-12) << what;
                           Vector3 exactNormal;
                           const double facets =
                               facetSignedDistance(a, set.features[ia], pa, b, set.features[ib], pb, &exactNormal);
                           EXPECT_NEAR(r.distance, std::min(facets, 0.0), 1e-12) << what;
                           // All are lower bounds of the signed distance: none may beat EPA.
                           const double sampled = bruteForceSignedDistance(a, pa, b, pb);
                           EXPECT_GE(r.distance, sampled - 1e-12) << what;
                           EXPECT_GE(r.distance, reference.distance - 1e-12) << what;
                           sampledWorse = std::max(sampledWorse, r.distance - sampled);
                           betterThanLibccd += r.distance > reference.distance + 1e-9;
                           const double tie = 1e-12;
                           exact.add(std::abs(r.distance - std::min(facets, 0.0)), r.normal, exactNormal, tie,
                                     overlap(a, pa, b, pb, exactNormal) + r.distance);
                           withLibccd.add(std::abs(r.distance - reference.distance), r.normal, reference.normal,
                                          tie, overlap(a, pa, b, pb, reference.normal) + r.distance);
                         });
    exact.print((std::string(c.name) + " vs facet enumeration").c_str());
    withLibccd.print((std::string(c.name) + " vs libccd EPA").c_str());
    for (auto [total, part] : {std::pair{&allExact, &exact}, std::pair{&allLibccd, &withLibccd}}) {
      total->pairs += part->pairs;
      total->depth = std::max(total->depth, part->depth);
      total->angle = std::max(total->angle, part->angle);
      total->ties += part->ties;
    }
  }
  allExact.print("all vs facet enumeration");
  allLibccd.print("all vs libccd EPA");
  std::printf("[ EPA      ] %d pairs through EPA; libccd's EPA worse by > 1e-9 on %d; sampled directions "
              "short of EPA by up to %.2e\n",
              epaPairs, betterThanLibccd, sampledWorse);
  EXPECT_GT(allExact.pairs, 3000);
  EXPECT_GT(epaPairs, 2500);
  EXPECT_LT(allExact.depth, 1e-12);
  EXPECT_LT(allExact.angle, 1e-6);
}

// Boxes given as hulls of their corners go through EPA; as boxes, through the
// exact 15-axis separating-axis test: depths and normals must agree.
TEST(Epa, BoxHullsMatchTheSeparatingAxisTest) {
  std::mt19937_64 rng(103);
  const Vector3 halfA(0.2, 0.1, 0.05), halfB(0.15, 0.15, 0.1);
  const ConvexHull hullA(boxCorners(halfA)), hullB(boxCorners(halfB));
  const Shape boxA = Shape::box(2.0 * halfA), boxB = Shape::box(2.0 * halfB);
  const Shape asHullA = Shape::convex(hullA), asHullB = Shape::convex(hullB);
  Agreement agreement;
  for (int trial = 0; agreement.pairs < 5000; ++trial) {
    const Transform pa = randomPose(rng, 0.15);
    Transform pb = randomPose(rng, 0.15);
    if (trial % 10 == 0) pb.translation = pa.translation;  // coincident centres
    if (trial % 10 == 1) pb.rotation = pa.rotation;        // parallel faces
    DistanceResult sat, epa;
    computeDistance(boxA, pa, boxB, pb, sat);
    if (!(sat.distance < 0.0)) continue;
    computeDistance(asHullA, pa, asHullB, pb, epa);
    ASSERT_EQ(epa.status, QueryStatus::Ok) << trial;
    ASSERT_EQ(epa.method, Method::Epa) << trial;
    EXPECT_NEAR(epa.distance, sat.distance, 1e-12) << trial;
    agreement.add(std::abs(epa.distance - sat.distance), epa.normal, sat.normal, 1e-12,
                  overlap(boxA, pa, boxB, pb, sat.normal) + epa.distance);
  }
  agreement.print("box hulls vs separating axes");
  EXPECT_LT(agreement.depth, 1e-12);
  EXPECT_LT(agreement.angle, 1e-6);  // rounding of a thin face's cross product
}

// Round hulls of 20000 vertices, deeply interpenetrating: EPA needs more support
// points than its polytope holds (128; 2000-vertex balls need about 90, 8000-vertex ones 115). It stops,
// flags the result and hands back its best face (refined by GJK), which must still
// be finite, certified and close. The same with an iteration limit on small hulls.
TEST(Epa, CapacityExhaustionReturnsTheBestFaceFlagged) {
  std::mt19937_64 rng(107);
  auto ball = [](int n, double radius) {
    std::vector<Vector3> pts;
    const double golden = M_PI * (3.0 - std::sqrt(5.0));
    for (int i = 0; i < n; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / n, rr = std::sqrt(1.0 - z * z);
      pts.emplace_back(radius * rr * std::cos(golden * i), radius * rr * std::sin(golden * i), radius * z);
    }
    return pts;
  };
  const ConvexHull big(ball(20000, 0.2)), small(ball(20000, 0.15));
  const Shape a = Shape::convex(big), b = Shape::convex(small);
  int flagged = 0;
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Transform pa = randomPose(rng, 0.1);
    Transform pb = randomPose(rng, 0.1);
    pb.translation = pa.translation + 0.05 * randomUnit(rng);
    DistanceResult r;
    computeDistance(a, pa, b, pb, r);
    ASSERT_TRUE(r.status == QueryStatus::Ok || r.status == QueryStatus::MaxIterations);
    ASSERT_TRUE(std::isfinite(r.distance));
    ASSERT_NEAR(r.normal.norm(), 1.0, 1e-12);
    EXPECT_EQ(r.method, Method::Epa);
    flagged += r.status == QueryStatus::MaxIterations;
    EXPECT_NEAR(overlap(a, pa, b, pb, r.normal), -r.distance, 1e-12);
    // Two balls: the depth is r_A + r_B - |c_B - c_A| (up to the faceting, ~1e-4).
    const double exact = -(0.35 - (pb.translation - pa.translation).norm());
    worst = std::max(worst, std::abs(r.distance - exact));
    EXPECT_NEAR(r.distance, exact, 1e-3);
  }
  std::printf("[ EPA      ] capacity: %d of 20 deep 20000-vertex ball pairs flagged, max error vs the balls %.2e\n",
              flagged, worst);
  EXPECT_GE(flagged, 10);

  const Hulls set(rng);
  const Shape& hull = set.shapes[0].second;
  DistanceOptions brief;
  brief.epaMaxIterations = 2;
  int limited = 0;
  worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const Transform pa = randomPose(rng, 0.1);
    const Transform pb = coincident(hull, pa, hull, randomPose(rng, 0.1));
    DistanceResult r, full;
    computeDistance(hull, pa, hull, pb, r, nullptr, brief);
    computeDistance(hull, pa, hull, pb, full);
    ASSERT_TRUE(std::isfinite(r.distance));
    ASSERT_NEAR(r.normal.norm(), 1.0, 1e-12);
    ASSERT_EQ(full.status, QueryStatus::Ok);
    limited += r.status == QueryStatus::MaxIterations;
    // To the rounding of the support points' dot products, which differs a little
    // between platforms (arm64's libm and code generation among them).
    EXPECT_NEAR(overlap(hull, pa, hull, pb, r.normal), -r.distance, 1e-11);
    EXPECT_LE(r.distance, full.distance + 1e-12);  // never better than the converged depth
    worst = std::max(worst, full.distance - r.distance);
  }
  std::printf("[ EPA      ] 2 iterations: %d of 200 coincident hull pairs flagged, max shortfall after refinement %.2e\n",
              limited, worst);
  EXPECT_GT(limited, 150);
}

}  // namespace
}  // namespace stance::collision
