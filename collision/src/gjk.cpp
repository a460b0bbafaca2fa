// GJK distance between convex cores (Gilbert, Johnson & Keerthi, IEEE J. Robotics
// and Automation 4(2), 1988) on support functions, with the closest point on the
// simplex found by Voronoi-region tests (Ericson, "Real-Time Collision Detection",
// sec. 5.1.5-5.1.6). Support points carry vertex ids so a later query of the same
// pair can rebuild the last simplex under the new poses (warm start).
#include <cmath>

#include "core_distance.hpp"
#include "pair_frame.hpp"

namespace stance::collision::detail {
namespace {

struct Simplex {
  int size = 0;
  Vector3 w[4];   // Minkowski-difference points a - b (A frame)
  Vector3 a[4];   // support points of A (A frame)
  Vector3 b[4];   // support points of B (A frame)
  int idA[4];
  int idB[4];
  double lambda[4];

  void keep(const int* which, int count, const double* weights) {
    Vector3 w2[4], a2[4], b2[4];
    int ia[4], ib[4];
    for (int k = 0; k < count; ++k) {
      w2[k] = w[which[k]];
      a2[k] = a[which[k]];
      b2[k] = b[which[k]];
      ia[k] = idA[which[k]];
      ib[k] = idB[which[k]];
    }
    for (int k = 0; k < count; ++k) {
      w[k] = w2[k];
      a[k] = a2[k];
      b[k] = b2[k];
      idA[k] = ia[k];
      idB[k] = ib[k];
      lambda[k] = weights[k];
    }
    size = count;
  }
};

// Closest point to the origin on segment (p, q); writes indices kept and weights.
inline int closestOnSegment(const Vector3& p, const Vector3& q, int ip, int iq, int* which,
                            double* weights) {
  const Vector3 pq = q - p;
  const double len2 = pq.squaredNorm();
  const double t = len2 > 0.0 ? -p.dot(pq) / len2 : 0.0;
  if (t <= 0.0) {
    which[0] = ip;
    weights[0] = 1.0;
    return 1;
  }
  if (t >= 1.0) {
    which[0] = iq;
    weights[0] = 1.0;
    return 1;
  }
  which[0] = ip;
  which[1] = iq;
  weights[0] = 1.0 - t;
  weights[1] = t;
  return 2;
}

inline Vector3 combine(const Vector3* pts, const int* which, const double* weights, int count) {
  Vector3 v = Vector3::Zero();
  for (int k = 0; k < count; ++k) v += weights[k] * pts[which[k]];
  return v;
}

// Closest point to the origin on triangle (ia, ib, ic) of the simplex (Ericson 5.1.5).
int closestOnTriangle(const Simplex& s, int ia, int ib, int ic, int* which, double* weights) {
  const Vector3& a = s.w[ia];
  const Vector3& b = s.w[ib];
  const Vector3& c = s.w[ic];
  const Vector3 ab = b - a, ac = c - a;
  const double d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= 0.0 && d2 <= 0.0) {
    which[0] = ia;
    weights[0] = 1.0;
    return 1;
  }
  const double d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= 0.0 && d4 <= d3) {
    which[0] = ib;
    weights[0] = 1.0;
    return 1;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    which[0] = ia;
    which[1] = ib;
    weights[0] = 1.0 - v;
    weights[1] = v;
    return 2;
  }
  const double d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= 0.0 && d5 <= d6) {
    which[0] = ic;
    weights[0] = 1.0;
    return 1;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    which[0] = ia;
    which[1] = ic;
    weights[0] = 1.0 - w;
    weights[1] = w;
    return 2;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    which[0] = ib;
    which[1] = ic;
    weights[0] = 1.0 - w;
    weights[1] = w;
    return 2;
  }
  const double sum = va + vb + vc;
  if (!(sum > 1e-300)) {
    // Degenerate (collinear) triangle: the best of its edges.
    int bestWhich[2];
    double bestWeights[2];
    double best = std::numeric_limits<double>::infinity();
    int bestCount = 0;
    const int edges[3][2] = {{ia, ib}, {ib, ic}, {ia, ic}};
    for (const auto& edge : edges) {
      int wh[2];
      double wt[2];
      const int n = closestOnSegment(s.w[edge[0]], s.w[edge[1]], edge[0], edge[1], wh, wt);
      const double d = combine(s.w, wh, wt, n).squaredNorm();
      if (d < best) {
        best = d;
        bestCount = n;
        for (int k = 0; k < n; ++k) {
          bestWhich[k] = wh[k];
          bestWeights[k] = wt[k];
        }
      }
    }
    for (int k = 0; k < bestCount; ++k) {
      which[k] = bestWhich[k];
      weights[k] = bestWeights[k];
    }
    return bestCount;
  }
  const double inv = 1.0 / sum;
  which[0] = ia;
  which[1] = ib;
  which[2] = ic;
  weights[1] = vb * inv;
  weights[2] = vc * inv;
  weights[0] = 1.0 - weights[1] - weights[2];
  return 3;
}

// The smallest sub-simplex containing the simplex's closest point to the origin:
// its vertices (`which`) and barycentric weights; returns the count, or 0 when the
// origin lies inside the tetrahedron. Leaves the simplex as it is.
int closestSubsimplex(const Simplex& s, int* which, double* weights) {
  int count = 0;
  switch (s.size) {
    case 1:
      which[0] = 0;
      weights[0] = 1.0;
      count = 1;
      break;
    case 2: count = closestOnSegment(s.w[0], s.w[1], 0, 1, which, weights); break;
    case 3: count = closestOnTriangle(s, 0, 1, 2, which, weights); break;
    case 4: {
      // Faces whose plane separates the origin from the opposite vertex (Ericson 5.1.6).
      const int faces[4][4] = {{0, 1, 2, 3}, {0, 2, 3, 1}, {0, 3, 1, 2}, {1, 3, 2, 0}};
      double best = std::numeric_limits<double>::infinity();
      bool anyOutside = false;
      for (const auto& f : faces) {
        const Vector3& a = s.w[f[0]];
        const Vector3 nrm = (s.w[f[1]] - a).cross(s.w[f[2]] - a);
        const double signOrigin = -a.dot(nrm);
        const double signOpposite = (s.w[f[3]] - a).dot(nrm);
        // Flat tetrahedron (|signOpposite| <= 1e-14 |nrm| |w3 - a|), compared squared.
        const bool degenerate =
            signOpposite * signOpposite <= 1e-28 * nrm.squaredNorm() * (s.w[f[3]] - a).squaredNorm();
        if (!degenerate && signOrigin * signOpposite >= 0.0) continue;
        anyOutside = true;
        int wh[3];
        double wt[3];
        const int n = closestOnTriangle(s, f[0], f[1], f[2], wh, wt);
        const double d = combine(s.w, wh, wt, n).squaredNorm();
        if (d < best) {
          best = d;
          count = n;
          for (int k = 0; k < n; ++k) {
            which[k] = wh[k];
            weights[k] = wt[k];
          }
        }
      }
      if (!anyOutside) return 0;
      break;
    }
    default: return 0;
  }
  return count;
}

// Reduces the simplex to closestSubsimplex and writes its closest point to the
// origin; returns false when the origin lies inside the tetrahedron.
bool reduce(Simplex& s, Vector3& v) {
  int which[4];
  double weights[4];
  const int count = closestSubsimplex(s, which, weights);
  if (count == 0) return false;
  s.keep(which, count, weights);
  v = Vector3::Zero();
  for (int k = 0; k < s.size; ++k) v += s.lambda[k] * s.w[k];
  return true;
}

}  // namespace

bool gjkCores(const Shape& shapeA, const Transform& worldFromA, const Shape& shapeB,
              const Transform& worldFromB, DistanceCache* cache, const DistanceOptions& options,
              CoreDistance& out, int& iterations, QueryStatus& status) {
  const PairFrame frame(shapeA, worldFromA, shapeB, worldFromB);  // work in A's frame
  Simplex s;
  auto addVertex = [&](int ia, int ib) {
    const int k = s.size++;
    s.idA[k] = ia;
    s.idB[k] = ib;
    s.a[k] = frame.vertexA(ia);
    s.b[k] = frame.vertexB(ib);
    s.w[k] = s.a[k] - s.b[k];
  };
  Vector3 v = Vector3::Zero();
  bool warm = cache != nullptr && cache->size > 0 && cache->size <= 4;
  if (warm) {
    for (int k = 0; k < cache->size; ++k) addVertex(cache->idA[k], cache->idB[k]);
  } else {
    Vector3 d = frame.rotationAB * shapeB.centre() + frame.translationAB - shapeA.centre();
    if (d.squaredNorm() == 0.0) d = Vector3::UnitX();
    int ia, ib;
    Vector3 pa, pb;
    frame.support(d, ia, ib, pa, pb);
    s.size = 1;
    s.idA[0] = ia;
    s.idB[0] = ib;
    s.a[0] = pa;
    s.b[0] = pb;
    s.w[0] = pa - pb;
  }
  bool separated = reduce(s, v);
  const double tol = options.gjkTolerance;
  status = QueryStatus::Ok;
  iterations = 0;
  double vv = v.squaredNorm();
  Vector3 lastDirection = v;  // the penetration normal's guess when shapes barely touch
  while (separated) {
    if (vv <= 1e-28) {
      // Touching or intersecting (a simplex through the origin): penetration decides.
      separated = false;
      break;
    }
    lastDirection = v;
    if (iterations >= options.gjkMaxIterations) {
      status = QueryStatus::MaxIterations;
      break;
    }
    ++iterations;
    int ia, ib;
    Vector3 pa, pb;
    frame.support(-v, ia, ib, pa, pb);
    const Vector3 w = pa - pb;
    // Duality gap: |v| - dist <= (v.v - v.w)/|v|.
    if (vv - v.dot(w) <= tol * vv) break;
    bool repeated = false;
    for (int k = 0; k < s.size; ++k) repeated |= (s.idA[k] == ia && s.idB[k] == ib);
    if (repeated) break;
    const int k = s.size++;
    s.idA[k] = ia;
    s.idB[k] = ib;
    s.a[k] = pa;
    s.b[k] = pb;
    s.w[k] = w;
    int which[4];
    double weights[4];
    const int count = closestSubsimplex(s, which, weights);
    if (count == 0) {
      separated = false;
      break;
    }
    const Vector3 next = combine(s.w, which, weights, count);
    const double nextVv = next.squaredNorm();
    if (nextVv >= vv) {  // no progress in floating point: keep what we had
      s.size = k;
      break;
    }
    s.keep(which, count, weights);
    v = next;
    vv = nextVv;
  }
  if (cache != nullptr) {
    cache->size = s.size;
    for (int k = 0; k < s.size; ++k) {
      cache->idA[k] = s.idA[k];
      cache->idB[k] = s.idB[k];
    }
  }
  if (!separated) {
    // The last search direction is the best guess of the penetration normal for
    // shapes that barely touch, where EPA is ill-conditioned.
    out.normal = lastDirection.squaredNorm() > 0.0
                     ? Vector3(worldFromA.rotation * (-lastDirection.normalized()))
                     : Vector3::Zero();
    return false;
  }
  Vector3 pa = Vector3::Zero(), pb = Vector3::Zero();
  for (int k = 0; k < s.size; ++k) {
    pa += s.lambda[k] * s.a[k];
    pb += s.lambda[k] * s.b[k];
  }
  const double dist = std::sqrt(vv);
  out.distance = dist;
  out.pointA = worldFromA.act(pa);
  out.pointB = worldFromA.act(pb);
  out.normal = worldFromA.rotation * (-v / dist);
  return true;
}

}  // namespace stance::collision::detail
