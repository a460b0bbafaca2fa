// Closed-form core distances: point, segment, box, half-space.
// Segment-segment follows the clamped parametric solution of Ericson, "Real-Time
// Collision Detection" (2005), sec. 5.1.9; segment-box minimises the convex
// piecewise-quadratic squared distance along the segment exactly, and resolves
// penetration by the separating-axis test over the 6 candidate axes of the
// Minkowski difference (3 box normals, 3 segment x box-edge directions).
#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>

#include "core_distance.hpp"

namespace stance::collision::detail {
namespace {

// Squared separation below which two closest points count as coincident (1e-12 m):
// the direction of a rounding-error difference vector is no normal.
constexpr double kCoincident2 = 1e-24;

inline double clamp01(double x) { return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x); }

// Fills `out` from two points, using `fallback` as the normal when they coincide.
inline void fromPoints(const Vector3& a, const Vector3& b, const Vector3& fallback, CoreDistance& out) {
  const Vector3 delta = b - a;
  const double d2 = delta.squaredNorm();
  out.pointA = a;
  out.pointB = b;
  if (d2 > kCoincident2) {
    const double d = std::sqrt(d2);
    out.distance = d;
    out.normal = delta / d;
  } else {
    out.distance = 0.0;
    out.normal = fallback;
  }
}

}  // namespace

Vector3 anyOrthogonal(const Vector3& axis) {
  const Vector3 other = std::abs(axis.x()) < 0.6 ? Vector3::UnitX() : Vector3::UnitY();
  return axis.cross(other).normalized();
}

void pointPoint(const Vector3& a, const Vector3& b, CoreDistance& out) {
  fromPoints(a, b, Vector3::UnitZ(), out);
}

void pointSegment(const Vector3& p, const Vector3& s0, const Vector3& s1, CoreDistance& out) {
  const Vector3 u = s1 - s0;
  const double uu = u.squaredNorm();
  const double t = uu > 0.0 ? clamp01((p - s0).dot(u) / uu) : 0.0;
  fromPoints(p, s0 + t * u, uu > 0.0 ? anyOrthogonal(u) : Vector3::UnitZ(), out);
}

void segmentSegment(const Vector3& p0, const Vector3& p1, const Vector3& q0, const Vector3& q1,
                    CoreDistance& out) {
  const Vector3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kTiny = 1e-300;
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    // both degenerate to points
  } else if (a <= kTiny) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;  // >= 0, zero when parallel
      // Parallel axes: every s on the overlap is a minimiser; s = 0 then t clamps.
      s = denom > 1e-14 * a * e ? clamp01((b * f - c * e) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  const Vector3 pa = p0 + s * d1, pb = q0 + t * d2;
  if ((pb - pa).squaredNorm() > kCoincident2) {
    fromPoints(pa, pb, Vector3::UnitZ(), out);
    return;
  }
  // Crossing axes: the common normal is the cross product (or any orthogonal when parallel).
  Vector3 n = d1.cross(d2);
  if (n.squaredNorm() > 1e-24 * a * e) {
    n.normalize();
  } else {
    n = a > kTiny ? anyOrthogonal(d1) : (e > kTiny ? anyOrthogonal(d2) : Vector3::UnitZ());
  }
  fromPoints(pa, pb, n, out);
}

void pointBox(const Vector3& p, const Transform& worldFromBox, const Vector3& e, CoreDistance& out) {
  const Vector3 q = worldFromBox.actInverse(p);
  const Vector3 c = q.cwiseMax(-e).cwiseMin(e);
  const Vector3 diff = q - c;
  const double d2 = diff.squaredNorm();
  if (d2 > kCoincident2) {
    const double d = std::sqrt(d2);
    out.distance = d;
    out.pointA = p;
    out.pointB = worldFromBox.act(c);
    out.normal = worldFromBox.rotation * (-diff / d);
    return;
  }
  // Inside: the nearest face gives the minimum translation.
  const Vector3 slack = e - q.cwiseAbs();
  int axis = 0;
  slack.minCoeff(&axis);
  const double sign = q[axis] >= 0.0 ? 1.0 : -1.0;
  Vector3 onFace = q;
  onFace[axis] = sign * e[axis];
  out.distance = -slack[axis];
  out.pointA = p;
  out.pointB = worldFromBox.act(onFace);
  // The box must move along -outward to free the point: the normal from A to B.
  out.normal = worldFromBox.rotation.col(axis) * (-sign);
}

namespace {

// Half the derivative of the squared distance from c + t u to the box, at t.
inline double slope(const Vector3& c, const Vector3& u, const Vector3& e, double t) {
  double g = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double x = c[i] + t * u[i];
    if (x > e[i]) g += u[i] * (x - e[i]);
    else if (x < -e[i]) g += u[i] * (x + e[i]);
  }
  return g;
}

// Separating-axis penetration of segment c + t u (t in [0,1], A) into the box (B),
// box frame. `inside` is a point of the segment inside the box (parameter tInside).
void segmentBoxPenetration(const Vector3& c, const Vector3& u, const Vector3& e, double tInside,
                           Vector3& normal, double& depth, Vector3& pointA, Vector3& pointB) {
  depth = std::numeric_limits<double>::infinity();
  int bestEdge = -1;  // box edge direction of a cross-product axis; -1 for a face axis
  const double uu = u.squaredNorm();
  auto consider = [&](const Vector3& axis, int edge) {
    const double s0 = c.dot(axis), s1 = s0 + u.dot(axis);
    const double smin = std::min(s0, s1), smax = std::max(s0, s1);
    const double rBox = e.dot(axis.cwiseAbs());
    const double up = rBox - smin;    // segment moves +axis: normal -axis
    const double down = smax + rBox;  // segment moves -axis: normal +axis
    if (up < depth) {
      depth = up;
      normal = -axis;
      bestEdge = edge;
    }
    if (down < depth) {
      depth = down;
      normal = axis;
      bestEdge = edge;
    }
  };
  consider(Vector3::UnitX(), -1);
  consider(Vector3::UnitY(), -1);
  consider(Vector3::UnitZ(), -1);
  for (int i = 0; i < 3; ++i) {
    const Vector3 axis = u.cross(Vector3::Unit(i));
    const double n2 = axis.squaredNorm();
    if (n2 > 1e-12 * uu) consider(axis / std::sqrt(n2), i);
  }
  // Box corner deepest along -normal.
  const Vector3 corner((normal.x() <= 0.0 ? e.x() : -e.x()), (normal.y() <= 0.0 ? e.y() : -e.y()),
                       (normal.z() <= 0.0 ? e.z() : -e.z()));
  if (bestEdge >= 0) {
    // Edge against edge: the witnesses are where the two edges cross (seen along the
    // normal), the points whose motion gives the depth's derivative under rotation.
    Vector3 edgeEnd0 = corner, edgeEnd1 = corner;
    edgeEnd0[bestEdge] = -e[bestEdge];
    edgeEnd1[bestEdge] = e[bestEdge];
    CoreDistance crossing;
    segmentSegment(c, c + u, edgeEnd0, edgeEnd1, crossing);
    pointA = crossing.pointA;
    pointB = crossing.pointB;
    return;
  }
  // Face of the box: the segment's deepest point (its middle region when parallel)
  // and its projection on the face.
  const double un = u.dot(normal);
  const double t = std::abs(un) <= 1e-9 * std::sqrt(uu) ? tInside : (un > 0.0 ? 1.0 : 0.0);
  pointA = c + t * u;
  pointB = pointA - depth * normal;
}

}  // namespace

void segmentBox(const Vector3& s0, const Vector3& s1, const Transform& worldFromBox,
                const Vector3& e, CoreDistance& out) {
  const Vector3 c = worldFromBox.actInverse(s0);
  const Vector3 u = worldFromBox.rotation.transpose() * (s1 - s0);
  // Minimise the convex piecewise quadratic f(t) = dist^2(c + t u, box) on [0, 1]:
  // its slope is piecewise linear and non-decreasing, with kinks where a coordinate
  // crosses a slab boundary.
  double t = 0.0;
  const double g0 = slope(c, u, e, 0.0);
  if (g0 < 0.0) {
    const double g1 = slope(c, u, e, 1.0);
    if (g1 <= 0.0) {
      t = 1.0;
    } else {
      double kinks[6];
      int count = 0;
      for (int i = 0; i < 3; ++i) {
        if (u[i] == 0.0) continue;
        const double inv = 1.0 / u[i];
        const double ta = (e[i] - c[i]) * inv, tb = (-e[i] - c[i]) * inv;
        if (ta > 0.0 && ta < 1.0) kinks[count++] = ta;
        if (tb > 0.0 && tb < 1.0) kinks[count++] = tb;
      }
      for (int i = 1; i < count; ++i)  // insertion sort: at most 6 values
        for (int j = i; j > 0 && kinks[j] < kinks[j - 1]; --j) std::swap(kinks[j], kinks[j - 1]);
      double lo = 0.0, glo = g0, hi = 1.0, ghi = g1;
      for (int k = 0; k < count; ++k) {
        const double gk = slope(c, u, e, kinks[k]);
        if (gk >= 0.0) {
          hi = kinks[k];
          ghi = gk;
          break;
        }
        lo = kinks[k];
        glo = gk;
      }
      t = lo + (hi - lo) * (-glo / (ghi - glo));
    }
  }
  const Vector3 onSegment = c + t * u;
  const Vector3 onBox = onSegment.cwiseMax(-e).cwiseMin(e);
  const Vector3 diff = onBox - onSegment;
  const double d2 = diff.squaredNorm();
  if (d2 > kCoincident2) {
    const double d = std::sqrt(d2);
    out.distance = d;
    out.pointA = worldFromBox.act(onSegment);
    out.pointB = worldFromBox.act(onBox);
    out.normal = worldFromBox.rotation * (diff / d);
    return;
  }
  Vector3 normal, pointA, pointB;
  double depth;
  segmentBoxPenetration(c, u, e, t, normal, depth, pointA, pointB);
  out.normal = worldFromBox.rotation * normal;
  out.pointA = worldFromBox.act(pointA);
  out.pointB = worldFromBox.act(pointB);
  out.distance = -depth;
}

void coreHalfSpace(const Shape& a, const Transform& worldFromA, const Transform& worldFromPlane,
                   CoreDistance& out) {
  const Vector3 planeNormal = worldFromPlane.rotation.col(2);
  Vector3 local;
  supportOfCore(a, worldFromA.rotation.transpose() * (-planeNormal), local);
  const Vector3 lowest = worldFromA.act(local);
  const double d = planeNormal.dot(lowest - worldFromPlane.translation);
  out.distance = d;
  out.pointA = lowest;
  out.pointB = lowest - d * planeNormal;
  out.normal = -planeNormal;
}

}  // namespace stance::collision::detail
