// The convex hull's support function: the hot loop of GJK on hulls (over half of
// a 30-vertex hull-hull query), scanned 4 vertices at a time with AVX2 where the
// build targets it (STANCE_ARCH=x86-64-v3), one at a time otherwise.
#include <cstddef>
#include <limits>
#include <utility>

#include "stance/collision/shape.hpp"

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#define STANCE_HULL_AVX2 1
#endif

namespace stance::collision {

ConvexHull::ConvexHull(std::vector<Vector3> points) : vertices(std::move(points)) {
  for (const Vector3& p : vertices) centroid += p;
  if (!vertices.empty()) centroid /= static_cast<double>(vertices.size());
  const std::size_t n = vertices.size();
  const std::size_t blocks = (n + 3) / 4;
  blocks_.assign(12 * blocks, 0.0);
  for (std::size_t i = 0; i < 4 * blocks; ++i) {
    const Vector3& v = vertices[i < n ? i : 0];
    for (int axis = 0; axis < 3; ++axis) blocks_[12 * (i / 4) + 4 * axis + i % 4] = v[axis];
  }
}

int ConvexHull::support(const Vector3& d) const {
  const int n = static_cast<int>(vertices.size());
  if (n == 0) return -1;
#ifdef STANCE_HULL_AVX2
  const __m256d dx = _mm256_set1_pd(d.x()), dy = _mm256_set1_pd(d.y()), dz = _mm256_set1_pd(d.z());
  const __m256d step = _mm256_set1_pd(4.0);
  __m256d index = _mm256_setr_pd(0.0, 1.0, 2.0, 3.0);
  __m256d best = _mm256_set1_pd(-std::numeric_limits<double>::infinity());
  __m256d bestIndex = index;
  const double* block = blocks_.data();
  for (int b = 0, count = (n + 3) / 4; b < count; ++b, block += 12) {
    __m256d dot = _mm256_mul_pd(_mm256_loadu_pd(block), dx);
    dot = _mm256_fmadd_pd(_mm256_loadu_pd(block + 4), dy, dot);
    dot = _mm256_fmadd_pd(_mm256_loadu_pd(block + 8), dz, dot);
    const __m256d better = _mm256_cmp_pd(dot, best, _CMP_GT_OQ);  // strict: earlier wins ties
    best = _mm256_blendv_pd(best, dot, better);
    bestIndex = _mm256_blendv_pd(bestIndex, index, better);
    index = _mm256_add_pd(index, step);
  }
  alignas(32) double value[4], which[4];
  _mm256_store_pd(value, best);
  _mm256_store_pd(which, bestIndex);
  int lane = 0;
  for (int k = 1; k < 4; ++k)
    if (value[k] > value[lane] || (value[k] == value[lane] && which[k] < which[lane])) lane = k;
  return static_cast<int>(which[lane]);
#else
  int best = 0;
  double bestDot = vertices[0].dot(d);
  for (int i = 1; i < n; ++i) {
    const double dot = vertices[i].dot(d);
    if (dot > bestDot) {
      bestDot = dot;
      best = i;
    }
  }
  return best;
#endif
}

}  // namespace stance::collision
