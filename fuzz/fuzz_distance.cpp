// libFuzzer target: distance and penetration between two shapes made from the input
// bytes: boxes, capsules, spheres and convex hulls of 1 to 24 points (duplicate,
// coplanar, collinear and coincident points arise), sizes from 1e-9 to 1e6 m, any
// pose. Every query returns a status and finite results (distance, witness points,
// a unit normal); never a crash, a hang or NaN.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "byte_stream.hpp"
#include "stance/collision/distance.hpp"

namespace {

using namespace stance::collision;
using stance::kinematics::Matrix3;
using stance::kinematics::Transform;
using stance::kinematics::Vector3;

using Bytes = stance::fuzz::ByteStream;

Shape shapeFrom(Bytes& in, std::vector<std::unique_ptr<ConvexHull>>& hulls) {
  const double size = in.scale();
  switch (in.byte() % 4) {
    case 0: return Shape::sphere(size);
    case 1: return Shape::capsule(size * in.unit(), size);
    case 2: return Shape::box(Vector3(size, size * in.unit(), size * in.unit()), size * in.unit() * 0.1);
    default: {
      const int count = 1 + in.byte() % 24;
      std::vector<Vector3> points;
      for (int i = 0; i < count; ++i) {
        // Snapped to a coarse grid half the time: duplicates and coplanar sets.
        const bool snap = in.byte() % 2;
        Vector3 p(in.signedUnit(), in.signedUnit(), in.signedUnit());
        if (snap) p = (p * 2.0).array().round().matrix() / 2.0;
        points.push_back(size * p);
      }
      hulls.push_back(std::make_unique<ConvexHull>(points));
      return Shape::convex(*hulls.back(), size * in.unit() * 0.1);
    }
  }
}

Transform poseFrom(Bytes& in) {
  const Vector3 axis(in.signedUnit(), in.signedUnit(), in.signedUnit() + 1e-3);
  const double angle = 3.2 * in.signedUnit();
  const Matrix3 rotation = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  return {rotation, in.scale() * Vector3(in.signedUnit(), in.signedUnit(), in.signedUnit())};
}

bool finite(const DistanceResult& r) {
  return std::isfinite(r.distance) && r.pointA.allFinite() && r.pointB.allFinite() && r.normal.allFinite();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Bytes in{data, size};
  std::vector<std::unique_ptr<ConvexHull>> hulls;
  const Shape a = shapeFrom(in, hulls), b = shapeFrom(in, hulls);
  const Transform pa = poseFrom(in), pb = poseFrom(in);
  DistanceResult result;
  const QueryStatus status = computeDistance(a, pa, b, pb, result);
  if (status == QueryStatus::InvalidInput || status == QueryStatus::Unsupported) return 0;
  if (!finite(result)) __builtin_trap();
  if (std::abs(result.normal.norm() - 1.0) > 1e-6) __builtin_trap();
  // Warm-started again from the first query's simplex: the same kind of answer.
  DistanceCache cache;
  computeDistance(a, pa, b, pb, result, &cache);
  computeDistance(a, pa, b, pb, result, &cache);
  if (!finite(result)) __builtin_trap();
  return 0;
}
