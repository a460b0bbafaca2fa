#pragma once
/// @file
/// Signed distance between two placed convex shapes, with witness points and normal.
///
/// Result convention (all in world coordinates):
///   normal   unit vector from shape A towards shape B
///   distance signed: > 0 apart, < 0 penetrating; always distance == normal . (pointB - pointA)
///   pointA   on A's surface, pointB on B's surface. When apart they are the closest
///            points and pointB - pointA == distance * normal. When penetrating,
///            translating B by -distance * normal makes the shapes touch; pointA is A's
///            extreme point along +normal and pointB is B's extreme point along -normal
///            (the support points: their motion gives the depth's derivative), so only
///            normal . (pointB - pointA) == distance holds.
/// The first-order change of the distance is  normal . (velocity of pointB - velocity of
/// pointA), which is what the distance Jacobian uses.
///
/// Queries never throw, never allocate and never return NaN; a status tells how the
/// result was obtained.
#include <array>

#include "stance/collision/shape.hpp"

namespace stance::collision {

enum class QueryStatus : unsigned char {
  Ok,             ///< exact (closed form, or iterative method converged)
  MaxIterations,  ///< iterative method stopped early: apart, the distance is an upper bound;
                  ///< penetrating (EPA out of room), a lower bound (the depth an upper bound),
                  ///< certified by the normal
  Unsupported,    ///< pair has no distance (half-space vs half-space); result is +inf-free zeros
  InvalidInput,   ///< a non-finite pose or a null hull; result is zeros
};

/// Epa is stance's own (epa.cpp); LibccdEpa and Mpr are libccd's.
enum class Method : unsigned char { ClosedForm, Gjk, GjkWarm, Epa, LibccdEpa, Mpr, None };

struct DistanceResult {
  double distance = 0.0;
  Vector3 pointA = Vector3::Zero();
  Vector3 pointB = Vector3::Zero();
  Vector3 normal = Vector3::UnitZ();
  QueryStatus status = QueryStatus::Ok;
  Method method = Method::None;
  int iterations = 0;
};

/// What GJK keeps between queries of the same pair: the vertex ids of the last simplex.
/// Zero-initialised means cold.
struct DistanceCache {
  int size = 0;
  std::array<int, 4> idA{};
  std::array<int, 4> idB{};
  void reset() { size = 0; }
};

/// How penetration depth is found for pairs without a closed form (hulls).
enum class PenetrationMethod : unsigned char {
  Epa,        ///< stance's EPA on GJK's simplex: exact to epaTolerance, no allocation
  Mpr,        ///< libccd MPR: no allocation, depth along the centre-to-centre portal (approximate)
  LibccdEpa,  ///< libccd GJK+EPA: the reference stance's EPA is tested and benchmarked against
              ///< (allocates internally with malloc)
};

struct DistanceOptions {
  double gjkTolerance = 1e-10;  ///< relative duality gap at which GJK stops
  int gjkMaxIterations = 64;
  PenetrationMethod penetration = PenetrationMethod::Epa;
  /// Gap between EPA's upper and lower bounds on the depth at which it stops,
  /// relative to the size of the Minkowski difference of the cores.
  double epaTolerance = 1e-10;
  /// EPA stops unconverged (status MaxIterations) after this many support points,
  /// or when its polytope (128 vertices, fixed) is full.
  int epaMaxIterations = 128;
};

/// The one entry point: picks the fastest exact method for the pair's core types
/// (closed forms for point/segment/box/half-space pairs, GJK otherwise, EPA for
/// penetrating GJK pairs). `cache` may be null; when given it warm-starts GJK.
QueryStatus computeDistance(const Shape& a, const Transform& worldFromA, const Shape& b,
                            const Transform& worldFromB, DistanceResult& result,
                            DistanceCache* cache = nullptr, const DistanceOptions& options = {});

/// GJK (with EPA or libccd penetration when the cores intersect) for any pair of bounded
/// shapes, bypassing the closed forms; used by tests and benchmarks to compare.
QueryStatus computeDistanceGjk(const Shape& a, const Transform& worldFromA, const Shape& b,
                               const Transform& worldFromB, DistanceResult& result,
                               DistanceCache* cache = nullptr, const DistanceOptions& options = {});

}  // namespace stance::collision
