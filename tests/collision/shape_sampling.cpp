#include "shape_sampling.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace stance::collision::testing {

double supportValue(const Shape& s, const Transform& pose, const Vector3& u) {
  double core = 0.0;
  const Vector3& t = pose.translation;
  const Matrix3& r = pose.rotation;
  switch (s.core) {
    case CoreType::Point: core = t.dot(u); break;
    case CoreType::Segment: {
      const Vector3 axis = r.col(2) * s.halfLength;
      core = t.dot(u) + std::abs(axis.dot(u));
      break;
    }
    case CoreType::Box:
      core = t.dot(u);
      for (int i = 0; i < 3; ++i) core += s.halfExtents[i] * std::abs(r.col(i).dot(u));
      break;
    case CoreType::Hull:
      core = -1e300;
      for (const Vector3& v : s.hull->vertices) core = std::max(core, (r * v + t).dot(u));
      break;
    case CoreType::HalfSpace: {
      const Vector3 n = r.col(2);
      core = (u - n * n.dot(u)).norm() < 1e-12 && n.dot(u) > 0 ? t.dot(u) : 1e300;
      break;
    }
  }
  return core + s.radius * u.norm();
}

namespace {

double objective(const Shape& a, const Transform& pa, const Shape& b, const Transform& pb,
                 const Vector3& u) {
  return -(supportValue(a, pa, u) + supportValue(b, pb, -u));
}

std::vector<Vector3> fibonacciSphere(int n) {
  std::vector<Vector3> dirs;
  dirs.reserve(n);
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / n;
    const double rr = std::sqrt(1.0 - z * z);
    dirs.emplace_back(rr * std::cos(golden * i), rr * std::sin(golden * i), z);
  }
  return dirs;
}

}  // namespace

double bruteForceSignedDistance(const Shape& a, const Transform& pa, const Shape& b,
                                const Transform& pb, Vector3* normal) {
  static const std::vector<Vector3> dirs = fibonacciSphere(3000);
  // Coarse search, then a shrinking pattern search on the sphere from the 12 best.
  std::vector<std::pair<double, Vector3>> scored;
  scored.reserve(dirs.size());
  for (const Vector3& u : dirs) scored.emplace_back(objective(a, pa, b, pb, u), u);
  std::partial_sort(scored.begin(), scored.begin() + 12, scored.end(),
                    [](const auto& x, const auto& y) { return x.first > y.first; });
  double best = -1e300;
  Vector3 bestU = Vector3::UnitZ();
  for (int k = 0; k < 12; ++k) {
    Vector3 u = scored[k].second;
    double f = scored[k].first;
    // Random tangent directions: the objective has ridges (where a support point
    // switches) along which a fixed stencil stalls.
    std::mt19937_64 rng(k + 1);
    std::normal_distribution<double> g;
    int failures = 0;
    for (double step = 0.05; step > 1e-11;) {
      bool moved = false;
      for (int attempt = 0; attempt < 16 && !moved; ++attempt) {
        Vector3 dir(g(rng), g(rng), g(rng));
        dir -= u * u.dot(dir);
        const Vector3 cand = (u + step * dir.normalized()).normalized();
        const double fc = objective(a, pa, b, pb, cand);
        if (fc > f) {
          f = fc;
          u = cand;
          moved = true;
        }
      }
      if (moved) {
        failures = 0;
        step *= 1.5;
      } else if (++failures >= 1) {
        step *= 0.5;
      }
    }
    if (f > best) {
      best = f;
      bestU = u;
    }
  }
  if (normal != nullptr) *normal = bestU;
  return best;
}

namespace {

std::vector<Vector3> coreVertices(const Shape& s) {
  switch (s.core) {
    case CoreType::Point: return {Vector3::Zero()};
    case CoreType::Segment: return {Vector3(0, 0, -s.halfLength), Vector3(0, 0, s.halfLength)};
    case CoreType::Box: {
      std::vector<Vector3> corners;
      for (int c = 0; c < 8; ++c)
        corners.push_back(s.halfExtents.cwiseProduct(Vector3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1)));
      return corners;
    }
    case CoreType::Hull: return s.hull->vertices;
    case CoreType::HalfSpace: return {};
  }
  return {};
}

}  // namespace

PolytopeFeatures polytopeFeatures(const Shape& core) {
  const std::vector<Vector3> v = coreVertices(core);
  const int n = static_cast<int>(v.size());
  double size = 0.0;
  for (const Vector3& p : v) size = std::max(size, p.norm());
  const double eps = 1e-12 * std::max(size, 1e-12);
  PolytopeFeatures f;
  std::vector<std::vector<bool>> edge(n, std::vector<bool>(n, false));
  bool anyFace = false;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      for (int k = j + 1; k < n; ++k) {
        const Vector3 normal = (v[j] - v[i]).cross(v[k] - v[i]);
        if (normal.norm() <= eps * size) continue;
        const Vector3 u = normal.normalized();
        double above = 0.0, below = 0.0;
        for (const Vector3& p : v) {
          above = std::max(above, u.dot(p - v[i]));
          below = std::min(below, u.dot(p - v[i]));
        }
        if (above > eps && below < -eps) continue;  // cuts through: not a face
        anyFace = true;
        f.faceNormals.push_back(u);
        edge[i][j] = edge[j][i] = edge[i][k] = edge[k][i] = edge[j][k] = edge[k][j] = true;
      }
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((edge[i][j] || !anyFace) && (v[j] - v[i]).norm() > eps) f.edges.push_back((v[j] - v[i]).normalized());
  return f;
}

double facetSignedDistance(const Shape& a, const PolytopeFeatures& fa, const Transform& pa, const Shape& b,
                           const PolytopeFeatures& fb, const Transform& pb, Vector3* normal) {
  Shape coreA = a, coreB = b;
  coreA.radius = coreB.radius = 0.0;
  double best = -1e300;
  Vector3 bestU = Vector3::UnitZ();
  auto consider = [&](const Vector3& direction) {
    const double length = direction.norm();
    if (!(length > 1e-12)) return;  // parallel edges: their facets are faces of A or B
    for (const double sign : {1.0, -1.0}) {
      const Vector3 u = sign * direction / length;
      const double d = objective(coreA, pa, coreB, pb, u);
      if (d > best) best = d, bestU = u;
    }
  };
  for (const Vector3& n : fa.faceNormals) consider(pa.rotation * n);
  for (const Vector3& n : fb.faceNormals) consider(pb.rotation * n);
  for (const Vector3& ea : fa.edges)
    for (const Vector3& eb : fb.edges) consider((pa.rotation * ea).cross(pb.rotation * eb));
  // A Minkowski difference without facets (a segment or a point): any direction
  // across it gives the (zero) depth.
  consider(Vector3::UnitZ());
  for (const Vector3& e : fa.edges) consider((pa.rotation * e).cross(Vector3(1.0, 0.3, 0.1)));
  for (const Vector3& e : fb.edges) consider((pb.rotation * e).cross(Vector3(1.0, 0.3, 0.1)));
  if (normal != nullptr) *normal = bestU;
  return best;
}

double membershipViolation(const Shape& shape, const Transform& pose, const Vector3& p) {
  static const std::vector<Vector3> dirs = fibonacciSphere(200);
  double worst = -1e300;
  for (const Vector3& u : dirs) worst = std::max(worst, u.dot(p) - supportValue(shape, pose, u));
  return worst;
}

Vector3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Vector3 v(g(rng), g(rng), g(rng));
  return v.normalized();
}

Transform randomPose(std::mt19937_64& rng, double spread) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> uni(-spread, spread);
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return Transform(q.toRotationMatrix(), Vector3(uni(rng), uni(rng), uni(rng)));
}

}  // namespace stance::collision::testing
