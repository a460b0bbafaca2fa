// Closed-form core distances: point, segment, box, half-space.
// Segment-segment is in segment_segment.hpp; segment-box minimises the convex
// piecewise-quadratic squared distance along the segment exactly, and resolves
// penetration by the separating-axis test over the 6 candidate axes of the
// Minkowski difference (3 box normals, 3 segment x box-edge directions).
#include <algorithm>
#include <utility>
#include <cmath>
#include <limits>

#include "segment_segment.hpp"

namespace stance::collision::detail {
namespace {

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

// A point (box frame) against box B when it is outside: fills `out` with the
// point as A's witness and returns true; false when the point is inside the box.
inline bool outsideBox(const Vector3& q, const Transform& worldFromBox, const Vector3& e, CoreDistance& out) {
  const Vector3 onBox = q.cwiseMax(-e).cwiseMin(e);
  const Vector3 diff = onBox - q;
  const double d2 = diff.squaredNorm();
  if (!(d2 > kCoincident2)) return false;
  const double d = std::sqrt(d2);
  out.distance = d;
  out.pointA = worldFromBox.act(q);
  out.pointB = worldFromBox.act(onBox);
  out.normal = worldFromBox.rotation * (diff / d);
  return true;
}

}  // namespace

Vector3 anyOrthogonal(const Vector3& axis) {
  const Vector3 other = std::abs(axis.x()) < 0.6 ? Vector3::UnitX() : Vector3::UnitY();
  return axis.cross(other).normalized();
}

Vector3 crossingNormal(const Vector3& halfP, const Vector3& halfQ) {
  const double a = halfP.squaredNorm(), e = halfQ.squaredNorm();
  const Vector3 n = halfP.cross(halfQ);
  if (n.squaredNorm() > 1e-24 * a * e && a * e > 0.0) return n.normalized();
  return a > 0.0 ? anyOrthogonal(halfP) : (e > 0.0 ? anyOrthogonal(halfQ) : Vector3::UnitZ());
}

void pointPoint(const Vector3& a, const Vector3& b, CoreDistance& out) {
  fromPoints(a, b, Vector3::UnitZ(), out);
}

void pointSegment(const Vector3& p, const Vector3& centre, const Vector3& half, CoreDistance& out) {
  const double hh = half.squaredNorm();
  const double t = hh > 0.0 ? clamp11((p - centre).dot(half) / hh) : 0.0;
  fromPoints(p, centre + t * half, hh > 0.0 ? anyOrthogonal(half) : Vector3::UnitZ(), out);
}

void pointBox(const Vector3& p, const Transform& worldFromBox, const Vector3& e, CoreDistance& out) {
  const Vector3 q = worldFromBox.actInverse(p);
  if (outsideBox(q, worldFromBox, e, out)) {
    out.pointA = p;  // exactly, not through the box frame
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
    segmentSegment(c + 0.5 * u, 0.5 * u, 0.5 * (edgeEnd0 + edgeEnd1), 0.5 * (edgeEnd1 - edgeEnd0), crossing);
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

void segmentBox(const Vector3& centre, const Vector3& half, const Transform& worldFromBox, const Vector3& e,
                CoreDistance& out) {
  // Box frame, segment c + t u for t in [0, 1].
  const Vector3 u = worldFromBox.rotation.transpose() * (2.0 * half);
  const Vector3 c = worldFromBox.actInverse(centre) - 0.5 * u;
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
  if (outsideBox(c + t * u, worldFromBox, e, out)) return;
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
