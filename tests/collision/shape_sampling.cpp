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
