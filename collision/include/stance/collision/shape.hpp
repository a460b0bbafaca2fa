#pragma once
/// @file
/// Convex shapes for distance queries.
///
/// Every shape is a convex "core" swept by a ball of radius `radius` (a Minkowski
/// sum), so one representation covers spheres (point core), capsules (segment core),
/// boxes and convex hulls with an optional rounding radius. Distances between
/// rounded shapes are distances between cores minus both radii, exactly, also when
/// they penetrate; rounding is what makes gradients continuous (see README.md).
///
/// Local frames (the shape's own frame, placed by a Transform worldFromShape):
///   Point      the origin
///   Segment    from (0, 0, -halfLength) to (0, 0, +halfLength)
///   Box        centred at the origin, half extents along x, y, z
///   Hull       the convex hull of ConvexHull::vertices
///   HalfSpace  z <= 0 (the plane z = 0, outward normal +z)
#include <vector>

#include "stance/kinematics/spatial.hpp"

namespace stance::collision {

using kinematics::Matrix3;
using kinematics::Transform;
using kinematics::Vector3;

enum class CoreType : unsigned char { Point, Segment, Box, Hull, HalfSpace };

/// Vertices of a convex polytope; interior points and duplicates are allowed (the
/// support function ignores them), as are flat or collinear point sets. Fixed at
/// construction: the support function scans a copy laid out for SIMD.
struct ConvexHull {
  const std::vector<Vector3> vertices;
  Vector3 centroid = Vector3::Zero();  ///< mean of the vertices, an interior point

  explicit ConvexHull(std::vector<Vector3> points);

  /// Index of a vertex farthest along `direction` (the lowest index on ties), or -1
  /// for an empty hull.
  int support(const Vector3& direction) const;

 private:
  /// Blocks of 4 vertices: x0..x3, y0..y3, z0..z3; the last block is padded with
  /// vertex 0, which never loses a tie to its copies.
  std::vector<double> blocks_;
};

struct Shape {
  CoreType core = CoreType::Point;
  double radius = 0.0;                     ///< rounding radius (sphere/capsule radius)
  double halfLength = 0.0;                 ///< Segment
  Vector3 halfExtents = Vector3::Zero();   ///< Box
  const ConvexHull* hull = nullptr;        ///< Hull; not owned, must outlive the shape

  static Shape sphere(double radius);
  /// Capsule along the local z axis, `length` between the centres of its end caps.
  static Shape capsule(double radius, double length);
  /// `size` are full edge lengths; `rounding` > 0 rounds edges and corners while
  /// keeping the outer size.
  static Shape box(const Vector3& size, double rounding = 0.0);
  static Shape convex(const ConvexHull& hull, double rounding = 0.0);
  static Shape halfSpace();

  /// Radius of a ball around centre() that contains the shape (infinite for HalfSpace).
  double boundingRadius() const;
  /// A point inside the core, in the shape's frame.
  Vector3 centre() const;
};

/// Placement of a capsule given by the centres of its end caps (in some frame F):
/// returns fFromShape and the length to pass to Shape::capsule.
Transform capsulePlacement(const Vector3& endA, const Vector3& endB, double* length);

/// Support point of a shape's core in a direction given in the shape's frame:
/// writes the point (shape frame) and returns a vertex id that vertexOfCore maps
/// back to the same point, so GJK can rebuild a simplex after the poses change.
/// Inline: GJK calls them a dozen times per box-box query.
inline int supportOfCore(const Shape& shape, const Vector3& d, Vector3& point) {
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

inline Vector3 vertexOfCore(const Shape& shape, int id) {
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
