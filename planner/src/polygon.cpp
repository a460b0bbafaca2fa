#include "polygon.hpp"

#include <algorithm>
#include <limits>

namespace stance::planner::detail {
namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

bool isConvexCounterClockwise(const std::vector<Eigen::Vector2d>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % n];
    const Eigen::Vector2d& c = polygon[(i + 2) % n];
    if (cross(b - a, c - b) <= 1e-12) return false;
  }
  return true;
}

Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0.0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d& b = polygon[(i + 1) % polygon.size()];
    const double w = cross(a, b);
    area += w;
    centroid += w * (a + b);
  }
  return centroid / (3.0 * area);
}

double signedDistanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  double worst = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - a;
    // Outward normal of a CCW edge is (dy, -dx).
    const Eigen::Vector2d outward = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    worst = std::max(worst, outward.dot(p - a));
  }
  return worst;
}

double distanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  if (signedDistanceToConvexPolygon(polygon, p) <= 0.0) return 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Eigen::Vector2d& a = polygon[i];
    const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - a;
    const double t = std::clamp(edge.dot(p - a) / std::max(edge.squaredNorm(), 1e-300), 0.0, 1.0);
    nearest = std::min(nearest, (a + t * edge - p).norm());
  }
  return nearest;
}

}  // namespace stance::planner::detail
