#pragma once
// Independent reference geometry for the collision tests: support functions written
// apart from the library, a brute-force signed distance by maximising over sampled
// directions, random poses and a point-membership test.
#include <random>

#include "stance/collision/shape.hpp"

namespace stance::collision::testing {

// Support value h(u) = max over the (rounded) shape of u . x, world frame.
double supportValue(const Shape& shape, const Transform& pose, const Vector3& u);

// Signed distance by duality: max over unit u of -(h_A(u) + h_B(-u)); exact for
// convex shapes in both the separated and the penetrating case. `normal` gets the
// maximising u (from A towards B).
double bruteForceSignedDistance(const Shape& a, const Transform& pa, const Shape& b,
                                const Transform& pb, Vector3* normal = nullptr);

// Largest violation of u . p <= h(u) over sampled u: <= 0 when p is in the shape.
double membershipViolation(const Shape& shape, const Transform& pose, const Vector3& p);

Transform randomPose(std::mt19937_64& rng, double spread);
Vector3 randomUnit(std::mt19937_64& rng);

}  // namespace stance::collision::testing
