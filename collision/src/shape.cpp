#include "stance/collision/shape.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stance::collision {

Shape Shape::sphere(double radius) {
  Shape s;
  s.core = CoreType::Point;
  s.radius = radius;
  return s;
}

Shape Shape::capsule(double radius, double length) {
  Shape s;
  s.core = CoreType::Segment;
  s.radius = radius;
  s.halfLength = 0.5 * length;
  return s;
}

Shape Shape::box(const Vector3& size, double rounding) {
  Shape s;
  s.core = CoreType::Box;
  s.radius = rounding;
  s.halfExtents = (0.5 * size.array() - rounding).max(0.0).matrix();
  return s;
}

Shape Shape::convex(const ConvexHull& hull, double rounding) {
  Shape s;
  s.core = CoreType::Hull;
  s.radius = rounding;
  s.hull = &hull;
  return s;
}

Shape Shape::halfSpace() {
  Shape s;
  s.core = CoreType::HalfSpace;
  return s;
}

double Shape::boundingRadius() const {
  switch (core) {
    case CoreType::Point: return radius;
    case CoreType::Segment: return halfLength + radius;
    case CoreType::Box: return halfExtents.norm() + radius;
    case CoreType::Hull: {
      double r2 = 0.0;
      if (hull != nullptr)
        for (const Vector3& v : hull->vertices) r2 = std::max(r2, (v - hull->centroid).squaredNorm());
      return std::sqrt(r2) + radius;
    }
    case CoreType::HalfSpace: return std::numeric_limits<double>::infinity();
  }
  return 0.0;
}

Vector3 Shape::centre() const {
  return core == CoreType::Hull && hull != nullptr ? hull->centroid : Vector3::Zero();
}

Transform capsulePlacement(const Vector3& endA, const Vector3& endB, double* length) {
  const Vector3 axis = endB - endA;
  const double l = axis.norm();
  if (length != nullptr) *length = l;
  Transform t;
  t.translation = 0.5 * (endA + endB);
  if (l > 0.0) t.rotation = Eigen::Quaterniond::FromTwoVectors(Vector3::UnitZ(), axis / l).toRotationMatrix();
  return t;
}

int supportOfCore(const Shape& shape, const Vector3& d, Vector3& point) {
  switch (shape.core) {
    case CoreType::Point: point.setZero(); return 0;
    case CoreType::Segment: {
      const bool top = d.z() >= 0.0;
      point = Vector3(0.0, 0.0, top ? shape.halfLength : -shape.halfLength);
      return top ? 1 : 0;
    }
    case CoreType::Box: {
      const Vector3& e = shape.halfExtents;
      const int sx = d.x() >= 0.0, sy = d.y() >= 0.0, sz = d.z() >= 0.0;
      point = Vector3(sx ? e.x() : -e.x(), sy ? e.y() : -e.y(), sz ? e.z() : -e.z());
      return sx | (sy << 1) | (sz << 2);
    }
    case CoreType::Hull: {
      const int best = shape.hull->support(d);
      point = shape.hull->vertices[best];
      return best;
    }
    case CoreType::HalfSpace: point.setZero(); return 0;  // unbounded: not used by GJK
  }
  point.setZero();
  return 0;
}

Vector3 vertexOfCore(const Shape& shape, int id) {
  switch (shape.core) {
    case CoreType::Point: return Vector3::Zero();
    case CoreType::Segment: return Vector3(0.0, 0.0, id ? shape.halfLength : -shape.halfLength);
    case CoreType::Box: {
      const Vector3& e = shape.halfExtents;
      return Vector3(id & 1 ? e.x() : -e.x(), id & 2 ? e.y() : -e.y(), id & 4 ? e.z() : -e.z());
    }
    case CoreType::Hull: return shape.hull->vertices[id];
    case CoreType::HalfSpace: return Vector3::Zero();
  }
  return Vector3::Zero();
}

}  // namespace stance::collision
