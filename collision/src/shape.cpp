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

}  // namespace stance::collision
