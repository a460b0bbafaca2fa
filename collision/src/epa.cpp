// Expanding polytope algorithm (van den Bergen, "Proximity Queries and Penetration
// Depth Computation on 3D Game Objects", GDC 2001). P is a polytope inside the
// Minkowski difference M = A - B that encloses the origin. The face of P closest to
// the origin gives a lower bound of the depth (its distance) and a direction n; the
// support point w of M along n gives an upper bound, h_M(n) = n . w. P grows by w
// (the faces w sees are removed, the horizon is joined to w) until the bounds meet.
// Cores are polytopes, so M is one and EPA ends on one of its faces.
// Storage is fixed (kEpaMaxVertices) and lives on the stack: no allocation.
#include "epa.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core_distance.hpp"
#include "pair_frame.hpp"

namespace stance::collision::detail {
namespace {

constexpr int kMaxFaces = 2 * kEpaMaxVertices;  // a closed triangulated polytope has 2V - 4
// Below this extent (relative to M's size) M is taken as flat, a face as a sliver.
constexpr double kFlat = 1e-10;
constexpr double kSliver = 1e-13;
constexpr double kCoplanar = 1e-12;  // a point this close to a face's plane is in it

struct Point {
  Vector3 w;
  int idA, idB;
};

struct Face {
  int vertex[3];    // counter-clockwise seen from outside
  int adjacent[3];  // the face across edge (vertex[k], vertex[k + 1])
  Vector3 normal;   // outward, unit
  double distance;  // of the face's plane from the origin (>= 0 while P encloses it)
  bool live;
};

Point supportPoint(const PairFrame& frame, const Vector3& d) {
  Point p;
  Vector3 pa, pb;
  frame.support(d, p.idA, p.idB, pa, pb);
  p.w = pa - pb;
  return p;
}

// The support point among `count` directions that maximises `gain`; returns the gain.
template <typename Gain>
double farthest(const PairFrame& frame, const Vector3* directions, int count, Gain&& gain, Point& best) {
  double bestGain = -1.0;
  for (int k = 0; k < count; ++k) {
    const Point p = supportPoint(frame, directions[k]);
    const double g = gain(p.w);
    if (g > bestGain) {
      bestGain = g;
      best = p;
    }
  }
  return bestGain;
}

// Whether the origin's projection along `normal` falls in triangle (a, b, c).
bool projectsInside(const Vector3& a, const Vector3& b, const Vector3& c, const Vector3& normal) {
  const double area = (b - a).cross(c - a).dot(normal);
  if (area == 0.0) return false;
  const double side = area > 0.0 ? 1.0 : -1.0, slack = -1e-12 * std::abs(area);
  return side * (b - a).cross(-a).dot(normal) >= slack && side * (c - b).cross(-b).dot(normal) >= slack &&
         side * (a - c).cross(-c).dot(normal) >= slack;
}

// Grows GJK's simplex (points with the origin in or on their hull) to a tetrahedron
// by support points off its affine hull. When M itself is flatter than kFlat it has
// no such point: then `flatNormal` gets a direction across M (the depth along it is
// ~0, the least overlap) and the result is false, as it is after too many steps.
bool blowUp(const PairFrame& frame, Point* p, int& n, double& scale, bool& flat, Vector3& flatNormal) {
  flat = false;
  for (int step = 0; step < 16; ++step) {
    const double eps = kFlat * scale;
    switch (n) {
      case 1: {
        const Vector3 axes[6] = {Vector3::UnitX(), -Vector3::UnitX(), Vector3::UnitY(),
                                 -Vector3::UnitY(), Vector3::UnitZ(), -Vector3::UnitZ()};
        const double d = farthest(frame, axes, 6, [&](const Vector3& w) { return (w - p[0].w).norm(); }, p[1]);
        scale = std::max(scale, d);
        if (d <= kFlat * scale) {  // M is a point
          flat = true;
          flatNormal = Vector3::UnitZ();
          return false;
        }
        n = 2;
        break;
      }
      case 2: {
        const Vector3 line = p[1].w - p[0].w;
        if (line.norm() <= eps) {  // coincident: keep the point nearer the origin
          if (p[1].w.squaredNorm() < p[0].w.squaredNorm()) p[0] = p[1];
          n = 1;
          break;
        }
        const Vector3 u = line.normalized(), e1 = anyOrthogonal(u), e2 = u.cross(e1);
        // Six directions around the line positively span its normal plane, so one
        // finds a point off the line unless M lies along it.
        Vector3 around[6];
        for (int k = 0; k < 6; ++k) around[k] = std::cos(k * M_PI / 3) * e1 + std::sin(k * M_PI / 3) * e2;
        const double d = farthest(frame, around, 6, [&](const Vector3& w) {
          const Vector3 r = w - p[0].w;
          return (r - u * u.dot(r)).norm();
        }, p[2]);
        if (d <= eps) {
          flat = true;
          flatNormal = e1;
          return false;
        }
        n = 3;
        break;
      }
      case 3: {
        const Vector3 normal = (p[1].w - p[0].w).cross(p[2].w - p[0].w);
        int i = 0, j = 1;  // the longest edge
        for (int k = 1; k < 3; ++k)
          for (int m = 0; m < k; ++m)
            if ((p[k].w - p[m].w).squaredNorm() > (p[j].w - p[i].w).squaredNorm()) i = m, j = k;
        if (normal.norm() <= eps * (p[j].w - p[i].w).norm()) {  // collinear: keep the longest edge
          const Point pi = p[i], pj = p[j];
          p[0] = pi;
          p[1] = pj;
          n = 2;
          break;
        }
        const Vector3 nu = normal.normalized();
        const Vector3 both[2] = {nu, -nu};
        const double d = farthest(frame, both, 2, [&](const Vector3& w) { return std::abs(nu.dot(w - p[0].w)); }, p[3]);
        if (d <= eps) {
          flat = true;
          flatNormal = nu;
          return false;
        }
        n = 4;
        return true;
      }
      case 4: {
        // GJK's tetrahedron: keep it unless it is flat; then keep a face the
        // origin projects into and blow that up.
        const Vector3* w[4] = {&p[0].w, &p[1].w, &p[2].w, &p[3].w};
        const double volume = std::abs((*w[1] - *w[0]).cross(*w[2] - *w[0]).dot(*w[3] - *w[0]));
        const int faces[4][3] = {{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}};
        int widest = 0;
        double widestArea = 0.0;
        for (int f = 0; f < 4; ++f) {
          const double area = (*w[faces[f][1]] - *w[faces[f][0]]).cross(*w[faces[f][2]] - *w[faces[f][0]]).norm();
          if (area > widestArea) widestArea = area, widest = f;
        }
        if (volume > eps * widestArea) return true;  // the height over its widest face
        if (!(widestArea > 0.0)) return false;
        const Vector3 normal = (*w[faces[widest][1]] - *w[faces[widest][0]])
                                   .cross(*w[faces[widest][2]] - *w[faces[widest][0]]) / widestArea;
        int inside = -1;
        for (int f = 0; f < 4 && inside < 0; ++f)
          if (projectsInside(*w[faces[f][0]], *w[faces[f][1]], *w[faces[f][2]], normal)) inside = f;
        if (inside < 0) return false;
        const Point kept[3] = {p[faces[inside][0]], p[faces[inside][1]], p[faces[inside][2]]};
        for (int k = 0; k < 3; ++k) p[k] = kept[k];
        n = 3;
        break;
      }
      default: return false;
    }
  }
  return false;
}

class Polytope {
 public:
  Polytope(const PairFrame& frame, double scale)
      : frame_(frame), eps_(kFlat * scale), coplanar_(kCoplanar * scale), sliver_(kSliver * scale * scale) {}

  // The tetrahedron of p[0..3]; false unless it is proper and encloses the origin.
  bool start(const Point* p) {
    const bool positive = (p[1].w - p[0].w).cross(p[2].w - p[0].w).dot(p[3].w - p[0].w) > 0.0;
    for (int k = 0; k < 4; ++k) addVertex(p[k]);
    // With a negative orientation these four faces wind outwards.
    if (positive) std::swap(points_[1], points_[2]);
    const int corners[4][3] = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
    for (int f = 0; f < 4; ++f) {
      if (!makeFace(f, corners[f][0], corners[f][1], corners[f][2]) || faces_[f].distance < -eps_) return false;
    }
    faceCount_ = 4;
    for (int f = 0; f < 4; ++f)  // neighbours share an edge run the other way
      for (int e = 0; e < 3; ++e)
        for (int g = 0; g < 4; ++g)
          for (int k = 0; k < 3; ++k)
            if (faces_[g].vertex[k] == faces_[f].vertex[(e + 1) % 3] && faces_[g].vertex[(k + 1) % 3] == faces_[f].vertex[e])
              faces_[f].adjacent[e] = g;
    return true;
  }

  int closestFace() const {
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int f = 0; f < faceCount_; ++f)
      if (faces_[f].live && faces_[f].distance < bestDistance) bestDistance = faces_[f].distance, best = f;
    return best;
  }
  const Face& face(int f) const { return faces_[f]; }
  bool full() const { return vertexCount_ == kEpaMaxVertices; }
  bool has(const Point& p) const {
    for (int k = 0; k < vertexCount_; ++k)
      if (points_[k].idA == p.idA && points_[k].idB == p.idB) return true;
    return false;
  }

  // Adds p, which face `seen` sees: removes the faces p sees and fans the horizon
  // to p. False on a numerical degeneracy (sliver, inverted face, broken horizon)
  // or when the faces run out; the polytope is then unusable.
  bool expand(int seen, const Point& p) {
    const double lower = faces_[seen].distance;
    const int apex = addVertex(p);
    horizonCount_ = 0;
    faces_[seen].live = false;
    free_[freeCount_++] = seen;
    for (int e = 0; e < 3; ++e)
      if (!carve(faces_[seen].adjacent[e], seen, p.w)) return false;
    if (horizonCount_ > freeCount_ + (kMaxFaces - faceCount_)) return false;
    for (int h = 0; h < horizonCount_; ++h) {
      const Face& kept = faces_[horizon_[h].face];
      for (int end = 0; end < 2; ++end) {
        const int v = kept.vertex[(horizon_[h].edge + end) % 3];
        byFirst_[v] = bySecond_[v] = -1;
      }
    }
    for (int h = 0; h < horizonCount_; ++h) {
      const int keptIndex = horizon_[h].face, edge = horizon_[h].edge;
      const int from = faces_[keptIndex].vertex[edge], to = faces_[keptIndex].vertex[(edge + 1) % 3];
      const int slot = freeCount_ > 0 ? free_[--freeCount_] : faceCount_++;
      // The new face runs the kept face's edge the other way, then to the apex.
      if (!makeFace(slot, to, from, apex) || faces_[slot].distance < lower - eps_) return false;
      if (byFirst_[to] >= 0 || bySecond_[from] >= 0) return false;  // horizon not a simple loop
      byFirst_[to] = slot;
      bySecond_[from] = slot;
      faces_[slot].adjacent[0] = keptIndex;
      faces_[keptIndex].adjacent[edge] = slot;
      horizon_[h].face = slot;
    }
    for (int h = 0; h < horizonCount_; ++h) {
      Face& f = faces_[horizon_[h].face];
      f.adjacent[1] = byFirst_[f.vertex[1]];   // edge (vertex[1], apex)
      f.adjacent[2] = bySecond_[f.vertex[0]];  // edge (apex, vertex[0])
      if (f.adjacent[1] < 0 || f.adjacent[2] < 0) return false;
    }
    return true;
  }

 private:
  int addVertex(const Point& p) {
    points_[vertexCount_] = p;
    return vertexCount_++;
  }

  bool makeFace(int slot, int i, int j, int k) {
    Face& f = faces_[slot];
    f.vertex[0] = i;
    f.vertex[1] = j;
    f.vertex[2] = k;
    f.adjacent[0] = f.adjacent[1] = f.adjacent[2] = -1;
    const Vector3 n = (points_[j].w - points_[i].w).cross(points_[k].w - points_[i].w);
    const double length = n.norm();
    if (!(length > sliver_)) return false;
    f.normal = n / length;
    f.distance = f.normal.dot(points_[i].w);
    f.live = true;
    return true;
  }

  // Depth-first over the faces `w` sees, entered from face `from` (van den
  // Bergen's silhouette): visible faces die, the first invisible face across an
  // edge makes that edge a horizon edge.
  bool carve(int index, int from, const Vector3& w) {
    if (index < 0) return false;
    Face& f = faces_[index];
    if (!f.live) return true;
    int edge = 0;
    while (edge < 3 && f.adjacent[edge] != from) ++edge;
    if (edge == 3) return false;
    // w in a face's plane counts as seeing it: that face is refanned, since a face
    // through w and one of its edges would be a sliver (boxes make this exact).
    if (f.normal.dot(w) - f.distance < -coplanar_) {
      if (horizonCount_ == kMaxFaces) return false;
      horizon_[horizonCount_++] = {index, edge};
      return true;
    }
    f.live = false;
    free_[freeCount_++] = index;
    return carve(f.adjacent[(edge + 1) % 3], index, w) && carve(f.adjacent[(edge + 2) % 3], index, w);
  }

  struct HorizonEdge {
    int face;  // the face kept (then the new face on its edge)
    int edge;  // its edge on the horizon
  };

  const PairFrame& frame_;
  const double eps_, coplanar_, sliver_;
  Point points_[kEpaMaxVertices];
  int vertexCount_ = 0;
  Face faces_[kMaxFaces];
  int faceCount_ = 0;
  int free_[kMaxFaces];
  int freeCount_ = 0;
  HorizonEdge horizon_[kMaxFaces];
  int horizonCount_ = 0;
  int byFirst_[kEpaMaxVertices];   // new face whose first vertex is the index
  int bySecond_[kEpaMaxVertices];  // new face whose second vertex is the index
};

}  // namespace

bool epaPenetration(const Shape& a, const Transform& worldFromA, const Shape& b, const Transform& worldFromB,
                    const DistanceCache& seed, const DistanceOptions& options, EpaResult& out) {
  if (seed.size < 1 || seed.size > 4) return false;
  const PairFrame frame(a, worldFromA, b, worldFromB);
  Point p[4];
  int n = 0;
  double scale = 0.0;
  for (int k = 0; k < seed.size; ++k) {
    p[n].idA = seed.idA[k];
    p[n].idB = seed.idB[k];
    p[n].w = frame.vertexA(seed.idA[k]) - frame.vertexB(seed.idB[k]);
    scale = std::max(scale, p[n].w.norm());
    ++n;
  }
  bool flat = false;
  Vector3 flatNormal;
  if (!blowUp(frame, p, n, scale, flat, flatNormal)) {
    if (!flat) return false;
    // Flat M through the origin: no overlap across it (the smaller of both sides).
    const double up = flatNormal.dot(frame.support(flatNormal));
    const double down = -flatNormal.dot(frame.support(-flatNormal));
    out.normal = worldFromA.rotation * (up <= down ? flatNormal : Vector3(-flatNormal));
    out.depth = std::min(up, down);
    out.converged = true;
    out.iterations = 0;
    return true;
  }
  for (int k = 0; k < 4; ++k) scale = std::max(scale, p[k].w.norm());
  Polytope polytope(frame, scale);
  if (!polytope.start(p)) return false;
  const double gap = options.epaTolerance * scale;
  double bestUpper = std::numeric_limits<double>::infinity();
  Vector3 bestNormal = Vector3::UnitZ();
  bool converged = false;
  int iterations = 0;
  for (;;) {
    const int closest = polytope.closestFace();
    if (closest < 0) break;
    const Face& f = polytope.face(closest);
    const Point w = supportPoint(frame, f.normal);
    const double upper = f.normal.dot(w.w);
    if (upper < bestUpper) bestUpper = upper, bestNormal = f.normal;
    ++iterations;
    if (upper - f.distance <= gap) {
      converged = true;
      break;
    }
    // Out of room or time, or a repeated point with an open gap (rounding): keep the best.
    if (iterations >= options.epaMaxIterations || polytope.full() || polytope.has(w) || !polytope.expand(closest, w)) break;
  }
  if (!std::isfinite(bestUpper)) return false;
  out.normal = worldFromA.rotation * bestNormal;
  out.depth = bestUpper;
  out.converged = converged;
  out.iterations = iterations;
  return true;
}

}  // namespace stance::collision::detail
