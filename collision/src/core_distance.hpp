#pragma once
// Signed distances between shape cores (no rounding radius), in world coordinates.
// Internal to the collision module; distance.cpp adds radii and dispatches.
#include "stance/collision/distance.hpp"

namespace stance::collision::detail {

// Same conventions as DistanceResult, for the cores.
struct CoreDistance {
  double distance = 0.0;
  Vector3 pointA = Vector3::Zero();
  Vector3 pointB = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
};

// A unit vector orthogonal to `axis` (|axis| > 0), used when a normal is undefined.
Vector3 anyOrthogonal(const Vector3& axis);

void pointPoint(const Vector3& a, const Vector3& b, CoreDistance& out);
// Segments are given by their centre and half axis: centre +- half.
void pointSegment(const Vector3& p, const Vector3& centre, const Vector3& half, CoreDistance& out);
// segmentSegment: segment_segment.hpp (inline).
// Point A against box B (half extents e, placed by worldFromBox).
void pointBox(const Vector3& p, const Transform& worldFromBox, const Vector3& e, CoreDistance& out);
// Segment A against box B.
void segmentBox(const Vector3& centre, const Vector3& half, const Transform& worldFromBox, const Vector3& e,
                CoreDistance& out);
// Bounded core A against half-space B.
void coreHalfSpace(const Shape& a, const Transform& worldFromA, const Transform& worldFromPlane,
                   CoreDistance& out);

// GJK on the cores; returns false when they intersect (then only out.normal is set:
// a guess of the penetration normal, or zero).
// iterations/status are reported through the last two arguments.
bool gjkCores(const Shape& a, const Transform& worldFromA, const Shape& b,
              const Transform& worldFromB, DistanceCache* cache, const DistanceOptions& options,
              CoreDistance& out, int& iterations, QueryStatus& status);

// Penetration of intersecting cores: exact separating axes for box pairs
// (returns ClosedForm), stance's EPA (Epa) or libccd (LibccdEpa, Mpr) otherwise,
// whichever gave the direction; if all fail, `out` holds the best of the guessed
// directions. `guess` (unit or zero) is a candidate normal, e.g. GJK's last
// direction. `cache` holds GJK's terminating simplex (EPA's seed) on entry; it
// warm-starts the GJK that finds the touching witnesses and then holds the
// touching simplex, a good start for the pair's next query. `status` is
// MaxIterations when EPA ran out of room (the result is its best direction, refined).
Method penetrationCores(const Shape& a, const Transform& worldFromA, const Shape& b,
                        const Transform& worldFromB, const DistanceOptions& options, const Vector3& guess,
                        DistanceCache& cache, CoreDistance& out, QueryStatus& status);

}  // namespace stance::collision::detail
