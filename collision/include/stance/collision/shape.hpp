#pragma once
// Convex shapes for distance queries.
//
// Every shape is a convex "core" swept by a ball of radius `radius` (a Minkowski
// sum), so one representation covers spheres (point core), capsules (segment core),
// boxes and convex hulls with an optional rounding radius. Distances between
// rounded shapes are distances between cores minus both radii, exactly, also when
// they penetrate; rounding is what makes gradients continuous (see README.md).
//
// Local frames (the shape's own frame, placed by a Transform worldFromShape):
//   Point      the origin
//   Segment    from (0, 0, -halfLength) to (0, 0, +halfLength)
//   Box        centred at the origin, half extents along x, y, z
//   Hull       the convex hull of ConvexHull::vertices
//   HalfSpace  z <= 0 (the plane z = 0, outward normal +z)
#include <vector>

#include "stance/kinematics/spatial.hpp"

namespace stance::collision {

using kinematics::Matrix3;
using kinematics::Transform;
using kinematics::Vector3;

enum class CoreType : unsigned char { Point, Segment, Box, Hull, HalfSpace };

// Vertices of a convex polytope; interior points and duplicates are allowed (the
// support function ignores them), as are flat or collinear point sets. Fixed at
// construction: the support function scans a copy laid out for SIMD.
struct ConvexHull {
  const std::vector<Vector3> vertices;
  Vector3 centroid = Vector3::Zero();  // mean of the vertices, an interior point

  explicit ConvexHull(std::vector<Vector3> points);

  // Index of a vertex farthest along `direction` (the lowest index on ties), or -1
  // for an empty hull.
  int support(const Vector3& direction) const;

 private:
  // Blocks of 4 vertices: x0..x3, y0..y3, z0..z3; the last block is padded with
  // vertex 0, which never loses a tie to its copies.
  std::vector<double> blocks_;
};

struct Shape {
  CoreType core = CoreType::Point;
  double radius = 0.0;                     // rounding radius (sphere/capsule radius)
  double halfLength = 0.0;                 // Segment
  Vector3 halfExtents = Vector3::Zero();   // Box
  const ConvexHull* hull = nullptr;        // Hull; not owned, must outlive the shape

  static Shape sphere(double radius);
  // Capsule along the local z axis, `length` between the centres of its end caps.
  static Shape capsule(double radius, double length);
  // `size` are full edge lengths; `rounding` > 0 rounds edges and corners while
  // keeping the outer size.
  static Shape box(const Vector3& size, double rounding = 0.0);
  static Shape convex(const ConvexHull& hull, double rounding = 0.0);
  static Shape halfSpace();

  // Radius of a ball around centre() that contains the shape (infinite for HalfSpace).
  double boundingRadius() const;
  // A point inside the core, in the shape's frame.
  Vector3 centre() const;
};

// Placement of a capsule given by the centres of its end caps (in some frame F):
// returns fFromShape and the length to pass to Shape::capsule.
Transform capsulePlacement(const Vector3& endA, const Vector3& endB, double* length);

// Support point of a shape's core in a direction given in the shape's frame:
// writes the point (shape frame) and returns a vertex id that vertexOfCore maps
// back to the same point, so GJK can rebuild a simplex after the poses change.
int supportOfCore(const Shape& shape, const Vector3& direction, Vector3& point);
Vector3 vertexOfCore(const Shape& shape, int id);

}  // namespace stance::collision
