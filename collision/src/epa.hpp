#pragma once
// Penetration depth of intersecting cores by stance's own expanding polytope
// algorithm (epa.cpp): exact to a tolerance, allocation-free.
#include "stance/collision/distance.hpp"

namespace stance::collision::detail {

struct EpaResult {
  Vector3 normal = Vector3::UnitZ();  // world frame, unit, from A to B: least overlap
  double depth = 0.0;                 // h_A(normal) + h_B(-normal), >= the true depth
  // False when the polytope ran out of capacity or stopped on a numerical
  // degeneracy: `normal` is then the best direction found so far.
  bool converged = false;
  int iterations = 0;
};

// Polytope capacity (vertices): fixed, the storage lives on the caller's stack.
constexpr int kEpaMaxVertices = 128;

// `seed`: vertex ids of GJK's terminating simplex (1 to 4 points with the origin
// in or on it, as gjkCores leaves in the pair's cache when the cores intersect);
// fewer than 4 points, or a flat tetrahedron, are blown up to a tetrahedron with
// support points. Stops at options.epaTolerance, or unconverged after
// options.epaMaxIterations or when the polytope is full. Returns false (and leaves
// `out` alone) when no polytope enclosing the origin could be built.
bool epaPenetration(const Shape& a, const Transform& worldFromA, const Shape& b, const Transform& worldFromB,
                    const DistanceCache& seed, const DistanceOptions& options, EpaResult& out);

}  // namespace stance::collision::detail
