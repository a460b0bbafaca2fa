// Penetration depth and direction of intersecting cores: box pairs by the
// separating-axis test, other pairs by stance's EPA (epa.cpp), or through libccd
// 2.1 (MPR, or its GJK+EPA as a reference) on the same support functions as GJK.
#include <ccd/ccd.h>

#include <cmath>
#include <limits>

#include "core_distance.hpp"
#include "epa.hpp"

namespace stance::collision::detail {
namespace {

struct CcdObject {
  const Shape* shape;
  const Transform* worldFromShape;
  int* supportCalls;  // shared by both objects of a query
};

// libccd 2.1's MPR bounds only its last phase by max_iterations: its portal discovery
// and refinement loops can cycle forever on degenerate inputs (found by fuzzing: a
// flat hull against a box a million times larger). Past this many support points a
// query has gone wrong; the support function then answers points far behind the
// search direction, on which every MPR loop gives up, and the query reports failure.
constexpr int kCcdSupportBudget = 2000;

void ccdSupport(const void* object, const ccd_vec3_t* direction, ccd_vec3_t* result) {
  const auto* o = static_cast<const CcdObject*>(object);
  const Vector3 d(direction->v[0], direction->v[1], direction->v[2]);
  if (++*o->supportCalls > kCcdSupportBudget) {
    const Vector3 c = o->worldFromShape->act(o->shape->centre());
    const double norm = d.norm();
    const Vector3 behind = c - (1e3 * (c.norm() + o->shape->boundingRadius() + 1.0)) *
                                   (norm > 0.0 ? Vector3(d / norm) : Vector3::UnitX());
    ccdVec3Set(result, behind.x(), behind.y(), behind.z());
    return;
  }
  Vector3 local;
  supportOfCore(*o->shape, o->worldFromShape->rotation.transpose() * d, local);
  const Vector3 p = o->worldFromShape->act(local);
  ccdVec3Set(result, p.x(), p.y(), p.z());
}

void ccdCentre(const void* object, ccd_vec3_t* centre) {
  const auto* o = static_cast<const CcdObject*>(object);
  const Vector3 c = o->worldFromShape->act(o->shape->centre());
  ccdVec3Set(centre, c.x(), c.y(), c.z());
}

// Signed distance certified by the direction n (from A to B): -(h_A(n) + h_B(-n)),
// a lower bound of the true signed distance that equals it for the optimal n.
double distanceAlong(const Shape& a, const Transform& worldFromA, const Shape& b,
                     const Transform& worldFromB, const Vector3& n, CoreDistance& out) {
  Vector3 local;
  supportOfCore(a, worldFromA.rotation.transpose() * n, local);
  const Vector3 pa = worldFromA.act(local);
  supportOfCore(b, worldFromB.rotation.transpose() * (-n), local);
  const Vector3 pb = worldFromB.act(local);
  const double d = n.dot(pb - pa);
  if (d > out.distance) {
    out.distance = d;
    out.normal = n;
    out.pointA = pa;
    out.pointB = pb;
  }
  return d;
}

// Runs libccd; on success returns the unit direction from A to B in `n` and the depth.
bool runCcd(const Shape& a, const Transform& worldFromA, const Shape& b, const Transform& worldFromB,
            PenetrationMethod method, Vector3& n, double& depthOut) {
  int supportCalls = 0;
  const CcdObject objectA{&a, &worldFromA, &supportCalls};
  const CcdObject objectB{&b, &worldFromB, &supportCalls};
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccdSupport;
  ccd.support2 = ccdSupport;
  ccd.center1 = ccdCentre;
  ccd.center2 = ccdCentre;
  ccd.max_iterations = 100;
  ccd.epa_tolerance = 1e-8;
  ccd.mpr_tolerance = 1e-8;
  ccd_real_t depth = 0.0;
  ccd_vec3_t direction, position;
  const int rc = method == PenetrationMethod::LibccdEpa
                     ? ccdGJKPenetration(&objectA, &objectB, &ccd, &depth, &direction, &position)
                     : ccdMPRPenetration(&objectA, &objectB, &ccd, &depth, &direction, &position);
  // libccd: translating B by depth along `direction` separates, so it points from A to B.
  n = Vector3(direction.v[0], direction.v[1], direction.v[2]);
  const double norm = n.norm();
  if (rc != 0 || !std::isfinite(depth) || !(norm > 0.5) || !std::isfinite(norm)) return false;
  n /= norm;
  depthOut = depth;
  return true;
}

// Separating-axis penetration of two box cores: the Minkowski difference of two
// boxes is a polytope whose face normals are the 3 + 3 face normals and the 9
// edge-edge cross products, so the best of these 15 axes is the exact penetration
// direction (no EPA, no allocation). Returns the unit normal from A to B.
Vector3 boxBoxAxis(const Shape& a, const Transform& worldFromA, const Shape& b, const Transform& worldFromB) {
  const Vector3 centreLine = worldFromB.translation - worldFromA.translation;
  const Matrix3& ra = worldFromA.rotation;
  const Matrix3& rb = worldFromB.rotation;
  double best = -std::numeric_limits<double>::infinity();
  Vector3 normal = Vector3::UnitZ();
  // Signed separation along a unit axis: |s| - r_A - r_B (its larger sign).
  auto consider = [&](const Vector3& axis) {
    const double s = axis.dot(centreLine);
    const double reach = (ra.transpose() * axis).cwiseAbs().dot(a.halfExtents) +
                         (rb.transpose() * axis).cwiseAbs().dot(b.halfExtents);
    const double separation = std::abs(s) - reach;
    if (separation > best) {
      best = separation;
      normal = s >= 0.0 ? axis : Vector3(-axis);
    }
  };
  for (int i = 0; i < 3; ++i) {
    consider(ra.col(i));
    consider(rb.col(i));
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const Vector3 axis = ra.col(i).cross(rb.col(j));
      const double n2 = axis.squaredNorm();
      if (n2 > 1e-12) consider(axis / std::sqrt(n2));  // parallel edges add no face
    }
  }
  return normal;
}

// Witnesses: the touching points once B is moved out along out.normal (by the
// depth plus `slack`). They sit where the contact features meet (edge crossing,
// vertex over face), whose motion gives the depth's derivative also under
// rotation; support points alone would pick an arbitrary end of a tied edge or face.
void touchingWitnesses(const Shape& a, const Transform& worldFromA, const Shape& b, const Transform& worldFromB,
                       const DistanceOptions& options, double slack, DistanceCache* cache, CoreDistance& out) {
  Transform shifted = worldFromB;
  const Vector3 shift = (slack - out.distance) * out.normal;
  shifted.translation += shift;
  CoreDistance apart;
  int iterations = 0;
  QueryStatus status;
  // Only where B so moved touches A (the normal is optimal): else the GJK points are
  // not along the normal and the support points stay, which certify the depth.
  if (gjkCores(a, worldFromA, b, shifted, cache, options, apart, iterations, status) &&
      std::abs(apart.distance - slack) <= 1e-9) {
    out.pointA = apart.pointA;
    out.pointB = apart.pointB - shift;
    out.distance = out.normal.dot(out.pointB - out.pointA);
  }
}

}  // namespace

Method penetrationCores(const Shape& a, const Transform& worldFromA, const Shape& b,
                        const Transform& worldFromB, const DistanceOptions& options, const Vector3& guess,
                        DistanceCache& cache, CoreDistance& out, QueryStatus& status) {
  // Every candidate direction certifies a lower bound of the signed distance; keep
  // the best. The witnesses are the support points along the chosen direction,
  // whose motion gives the depth's derivative (Danskin's theorem).
  out.distance = -std::numeric_limits<double>::infinity();
  status = QueryStatus::Ok;
  const double slack = 1e-9;
  if (a.core == CoreType::Box && b.core == CoreType::Box) {  // exact axis: no candidates, no refinement
    distanceAlong(a, worldFromA, b, worldFromB, boxBoxAxis(a, worldFromA, b, worldFromB), out);
    touchingWitnesses(a, worldFromA, b, worldFromB, options, slack, &cache, out);
    return Method::ClosedForm;
  }
  const Vector3 centreLine = worldFromB.act(b.centre()) - worldFromA.act(a.centre());
  distanceAlong(a, worldFromA, b, worldFromB,
                centreLine.squaredNorm() > 0.0 ? Vector3(centreLine.normalized()) : Vector3::UnitZ(), out);
  if (guess.squaredNorm() > 0.5) distanceAlong(a, worldFromA, b, worldFromB, guess, out);
  Vector3 n;
  double depth = 0.0;  // libccd's; the certified depth comes from distanceAlong
  Method method = Method::Mpr;
  bool refine = true;
  EpaResult epa;
  if (options.penetration == PenetrationMethod::Epa &&
      epaPenetration(a, worldFromA, b, worldFromB, cache, options, epa)) {
    // Converged, EPA ends on a face of the Minkowski difference: exact, nothing to refine.
    method = Method::Epa;
    distanceAlong(a, worldFromA, b, worldFromB, epa.normal, out);
    refine = !epa.converged;
    if (!epa.converged) status = QueryStatus::MaxIterations;
  } else if (options.penetration == PenetrationMethod::LibccdEpa &&
             runCcd(a, worldFromA, b, worldFromB, PenetrationMethod::LibccdEpa, n, depth)) {
    method = Method::LibccdEpa;
    distanceAlong(a, worldFromA, b, worldFromB, n, out);
  } else if (runCcd(a, worldFromA, b, worldFromB, PenetrationMethod::Mpr, n, depth)) {
    distanceAlong(a, worldFromA, b, worldFromB, n, out);  // MPR, or the fallback of both EPAs
  }
  // Refine: move B out along the best direction so far (by its certified depth plus
  // a slack, so the shapes are apart), where GJK is exact, and try GJK's normal
  // there. This fixes MPR's approximate direction, libccd's EPA near touching
  // contact and for flat Minkowski differences, and an EPA out of room.
  for (int attempt = 0; refine && attempt < 4; ++attempt) {
    Transform shifted = worldFromB;
    shifted.translation += (slack - out.distance) * out.normal;
    CoreDistance apart;
    int iterations = 0;
    QueryStatus gjkStatus;
    if (!gjkCores(a, worldFromA, b, shifted, nullptr, options, apart, iterations, gjkStatus)) break;
    const double before = out.distance;
    if (distanceAlong(a, worldFromA, b, worldFromB, apart.normal, out) <= before + 1e-12) break;
  }
  touchingWitnesses(a, worldFromA, b, worldFromB, options, slack, &cache, out);
  return method;
}

}  // namespace stance::collision::detail
