#pragma once
// Support of the Minkowski difference A - B of two placed cores, in A's frame:
// one rotation per support call (of B's direction and point) instead of two per
// shape. GJK and EPA both iterate on it; vertex ids let them rebuild a point.
#include "stance/collision/shape.hpp"

namespace stance::collision::detail {

struct PairFrame {
  const Shape& a;
  const Shape& b;
  Matrix3 rotationAB;     // B's axes in A's frame
  Vector3 translationAB;  // B's origin in A's frame
  Matrix3 rotationBA;

  PairFrame(const Shape& shapeA, const Transform& worldFromA, const Shape& shapeB, const Transform& worldFromB)
      : a(shapeA),
        b(shapeB),
        rotationAB(worldFromA.rotation.transpose() * worldFromB.rotation),
        translationAB(worldFromA.rotation.transpose() * (worldFromB.translation - worldFromA.translation)),
        rotationBA(rotationAB.transpose()) {}

  // Support points of A along d and of B along -d (A frame), with their vertex ids.
  void support(const Vector3& d, int& ia, int& ib, Vector3& pa, Vector3& pb) const {
    ia = supportOfCore(a, d, pa);
    Vector3 local;
    ib = supportOfCore(b, rotationBA * (-d), local);
    pb = rotationAB * local + translationAB;
  }
  // The point of A - B farthest along d.
  Vector3 support(const Vector3& d) const {
    int ia, ib;
    Vector3 pa, pb;
    support(d, ia, ib, pa, pb);
    return pa - pb;
  }
  Vector3 vertexA(int ia) const { return vertexOfCore(a, ia); }
  Vector3 vertexB(int ib) const { return rotationAB * vertexOfCore(b, ib) + translationAB; }
};

}  // namespace stance::collision::detail
