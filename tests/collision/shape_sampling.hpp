#pragma once
// Independent reference geometry for the collision tests: support functions written
// apart from the library, a brute-force signed distance by maximising over sampled
// directions, random poses and a point-membership test.
#include <random>
#include <vector>

#include "stance/collision/shape.hpp"

namespace stance::collision::testing {

// Support value h(u) = max over the (rounded) shape of u . x, world frame.
double supportValue(const Shape& shape, const Transform& pose, const Vector3& u);

// Signed distance by duality: max over unit u of -(h_A(u) + h_B(-u)); exact for
// convex shapes in both the separated and the penetrating case. `normal` gets the
// maximising u (from A towards B).
double bruteForceSignedDistance(const Shape& a, const Transform& pa, const Shape& b,
                                const Transform& pb, Vector3* normal = nullptr);

// What the facet normals of a polytope core are made of (shape frame), found by
// brute force over vertex triples: the normals of its faces (planes through three
// vertices with all others on one side) and the directions of its edges (vertex
// pairs on such faces; diagonals of polygonal faces too, which only add candidates).
struct PolytopeFeatures {
  std::vector<Vector3> faceNormals;
  std::vector<Vector3> edges;
};
PolytopeFeatures polytopeFeatures(const Shape& core);

// Exact signed distance of two intersecting polytope cores (radius ignored): every
// facet of the Minkowski difference A - B has the normal of a face of A or B or the
// cross product of an edge of each, so the depth is the least support overlap over
// these candidates. `normal` gets the best (from A towards B).
double facetSignedDistance(const Shape& a, const PolytopeFeatures& fa, const Transform& pa, const Shape& b,
                           const PolytopeFeatures& fb, const Transform& pb, Vector3* normal = nullptr);

// Largest violation of u . p <= h(u) over sampled u: <= 0 when p is in the shape.
double membershipViolation(const Shape& shape, const Transform& pose, const Vector3& p);

Transform randomPose(std::mt19937_64& rng, double spread);
Vector3 randomUnit(std::mt19937_64& rng);

}  // namespace stance::collision::testing
