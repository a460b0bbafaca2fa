// The distance entry point: dispatch on core types, rounding radii, status.
#include "stance/collision/distance.hpp"

#include <cmath>
#include <utility>

#include "segment_segment.hpp"

namespace stance::collision {
namespace {

using detail::CoreDistance;

inline Vector3 halfAxis(const Shape& segment, const Transform& pose) {
  return segment.halfLength * pose.rotation.col(2);
}

// Closed form for a pair with core(a) <= core(b) in CoreType order; false if none.
inline bool closedForm(const Shape& a, const Transform& pa, const Shape& b, const Transform& pb,
                       CoreDistance& out) {
  switch (a.core) {
    case CoreType::Point:
      switch (b.core) {
        case CoreType::Point: detail::pointPoint(pa.translation, pb.translation, out); return true;
        case CoreType::Segment:
          detail::pointSegment(pa.translation, pb.translation, halfAxis(b, pb), out);
          return true;
        case CoreType::Box: detail::pointBox(pa.translation, pb, b.halfExtents, out); return true;
        default: return false;
      }
    case CoreType::Segment:  // segment-segment is computeDistance's fast path
      switch (b.core) {
        case CoreType::Box:
          detail::segmentBox(pa.translation, halfAxis(a, pa), pb, b.halfExtents, out);
          return true;
        default: return false;
      }
    default: return false;
  }
}

inline void flip(CoreDistance& c) {
  std::swap(c.pointA, c.pointB);
  c.normal = -c.normal;
}

[[gnu::always_inline]] inline QueryStatus finish(const Shape& a, const Shape& b, const CoreDistance& core,
                                                 Method method, int iterations, QueryStatus status,
                                                 DistanceResult& r) {
  r.distance = core.distance - a.radius - b.radius;
  r.normal = core.normal;
  r.pointA = core.pointA + a.radius * core.normal;
  r.pointB = core.pointB - b.radius * core.normal;
  r.method = method;
  r.iterations = iterations;
  r.status = status;
  // One test catches NaN or infinity anywhere in the result (they propagate through +).
  if (!std::isfinite(r.distance + r.normal.sum() + r.pointA.sum() + r.pointB.sum())) {
    r = DistanceResult{};
    r.status = QueryStatus::InvalidInput;
  }
  return r.status;
}

inline bool bad(const Shape& s) {
  return s.core == CoreType::Hull && (s.hull == nullptr || s.hull->vertices.empty());
}

QueryStatus gjkWithPenetration(const Shape& a, const Transform& pa, const Shape& b,
                               const Transform& pb, DistanceResult& result, DistanceCache* cache,
                               const DistanceOptions& options) {
  CoreDistance core;
  int iterations = 0;
  QueryStatus status = QueryStatus::Ok;
  const bool warm = cache != nullptr && cache->size > 0;
  DistanceCache local;  // GJK leaves its simplex here for EPA when the caller keeps none
  DistanceCache& simplex = cache != nullptr ? *cache : local;
  if (detail::gjkCores(a, pa, b, pb, &simplex, options, core, iterations, status))
    return finish(a, b, core, warm ? Method::GjkWarm : Method::Gjk, iterations, status, result);
  const Vector3 guess = core.normal;
  const Method method = detail::penetrationCores(a, pa, b, pb, options, guess, simplex, core, status);
  return finish(a, b, core, method, iterations, status, result);
}

// Every pair but capsule-capsule; out of line so the capsule path stays a leaf.
[[gnu::noinline]] QueryStatus otherPairs(const Shape& a, const Transform& worldFromA, const Shape& b,
                                         const Transform& worldFromB, DistanceResult& result,
                                         DistanceCache* cache, const DistanceOptions& options) {
  CoreDistance core;
  if (bad(a) || bad(b)) {
    result = DistanceResult{};
    return result.status = QueryStatus::InvalidInput;
  }
  if (a.core == CoreType::HalfSpace || b.core == CoreType::HalfSpace) {
    if (a.core == b.core) {
      result = DistanceResult{};
      return result.status = QueryStatus::Unsupported;
    }
    if (b.core == CoreType::HalfSpace) {
      detail::coreHalfSpace(a, worldFromA, worldFromB, core);
    } else {
      detail::coreHalfSpace(b, worldFromB, worldFromA, core);
      flip(core);
    }
    return finish(a, b, core, Method::ClosedForm, 0, QueryStatus::Ok, result);
  }
  if (a.core <= b.core) {
    if (closedForm(a, worldFromA, b, worldFromB, core))
      return finish(a, b, core, Method::ClosedForm, 0, QueryStatus::Ok, result);
  } else if (closedForm(b, worldFromB, a, worldFromA, core)) {
    flip(core);
    return finish(a, b, core, Method::ClosedForm, 0, QueryStatus::Ok, result);
  }
  return gjkWithPenetration(a, worldFromA, b, worldFromB, result, cache, options);
}

}  // namespace

QueryStatus computeDistance(const Shape& a, const Transform& worldFromA, const Shape& b,
                            const Transform& worldFromB, DistanceResult& result,
                            DistanceCache* cache, const DistanceOptions& options) {
  if (a.core == CoreType::Segment && b.core == CoreType::Segment) {  // the most frequent robot pair
    CoreDistance core;
    detail::segmentSegment(worldFromA.translation, halfAxis(a, worldFromA), worldFromB.translation,
                           halfAxis(b, worldFromB), core);
    return finish(a, b, core, Method::ClosedForm, 0, QueryStatus::Ok, result);
  }
  return otherPairs(a, worldFromA, b, worldFromB, result, cache, options);
}

QueryStatus computeDistanceGjk(const Shape& a, const Transform& worldFromA, const Shape& b,
                               const Transform& worldFromB, DistanceResult& result,
                               DistanceCache* cache, const DistanceOptions& options) {
  if (bad(a) || bad(b) || a.core == CoreType::HalfSpace || b.core == CoreType::HalfSpace) {
    result = DistanceResult{};
    return result.status = QueryStatus::Unsupported;
  }
  return gjkWithPenetration(a, worldFromA, b, worldFromB, result, cache, options);
}

}  // namespace stance::collision
