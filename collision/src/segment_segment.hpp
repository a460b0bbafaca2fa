#pragma once
// Closest points of two segments, inline: capsule-capsule is the hottest pair
// query and its cost is mostly call and copy overhead around a few dot products.
// Clamped parametric solution of Ericson, "Real-Time Collision Detection" (2005),
// sec. 5.1.9, in centred parameters.
#include <cmath>

#include "core_distance.hpp"

namespace stance::collision::detail {

inline double clamp11(double x) { return x < -1.0 ? -1.0 : (x > 1.0 ? 1.0 : x); }

// Squared separation below which two closest points count as coincident (1e-12 m):
// the direction of a rounding-error difference vector is no normal.
inline constexpr double kCoincident2 = 1e-24;

// Normal of two segments whose closest points coincide (crossing axes): the
// common normal of the axes, or any orthogonal direction when they are parallel.
Vector3 crossingNormal(const Vector3& halfP, const Vector3& halfQ);

// Segments centre +- half. Always inlined so that a caller's result stays in registers.
[[gnu::always_inline]] inline void segmentSegment(const Vector3& centreP, const Vector3& halfP, const Vector3& centreQ,
                           const Vector3& halfQ, CoreDistance& out) {
  // Minimise |r + s hP - t hQ|^2 over s, t in [-1, 1] (centred parameters).
  const Vector3 r = centreP - centreQ;
  const double a = halfP.squaredNorm(), e = halfQ.squaredNorm(), b = halfP.dot(halfQ);
  const double c = halfP.dot(r), f = halfQ.dot(r);
  constexpr double kTiny = 1e-300;
  double s = 0.0, t = 0.0;
  if (a <= kTiny) {
    if (e > kTiny) t = clamp11(f / e);
  } else if (e <= kTiny) {
    s = clamp11(-c / a);
  } else {
    // The three divisions are independent, so they overlap instead of chaining.
    const double invA = 1.0 / a, invE = 1.0 / e;
    const double denom = a * e - b * b;  // >= 0, zero when parallel
    // Parallel axes: every s on the overlap is a minimiser; s = 0 then t clamps.
    s = denom > 1e-14 * a * e ? clamp11((b * f - c * e) / denom) : 0.0;
    t = (b * s + f) * invE;
    if (t < -1.0) {
      t = -1.0;
      s = clamp11(-(b + c) * invA);
    } else if (t > 1.0) {
      t = 1.0;
      s = clamp11((b - c) * invA);
    }
  }
  const Vector3 pa = centreP + s * halfP, pb = centreQ + t * halfQ;
  const Vector3 delta = pb - pa;
  const double d2 = delta.squaredNorm();
  out.pointA = pa;
  out.pointB = pb;
  if (d2 > kCoincident2) [[likely]] {
    const double d = std::sqrt(d2);
    out.distance = d;
    out.normal = delta * (1.0 / d);
    return;
  }
  out.distance = 0.0;
  out.normal = crossingNormal(halfP, halfQ);
}

}  // namespace stance::collision::detail
