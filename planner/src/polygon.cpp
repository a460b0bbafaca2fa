#include "stance/planner/detail/polygon.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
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

double polygonArea(const std::vector<Eigen::Vector2d>& polygon) {
  double twice = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) twice += cross(polygon[i], polygon[(i + 1) % polygon.size()]);
  return 0.5 * twice;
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

std::vector<Eigen::Vector2d> insetConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, double inset) {
  const std::size_t n = polygon.size();
  if (n < 3) return {};
  // Edge k from vertex k to k + 1, as a line n_k . x = b_k with n_k the outward normal.
  std::vector<Eigen::Vector2d> normals(n);
  std::vector<double> offsets(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d edge = polygon[(k + 1) % n] - polygon[k];
    if (edge.norm() <= 0.0) return {};
    normals[k] = Eigen::Vector2d(edge.y(), -edge.x()).normalized();
    offsets[k] = normals[k].dot(polygon[k]) - inset;
  }
  std::vector<Eigen::Vector2d> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t before = (k + n - 1) % n;
    Eigen::Matrix2d lines;
    lines.row(0) = normals[before].transpose();
    lines.row(1) = normals[k].transpose();
    if (std::abs(lines.determinant()) < 1e-12) return {};
    out[k] = lines.inverse() * Eigen::Vector2d(offsets[before], offsets[k]);
  }
  // Nothing left when an inset vertex lies outside another inset edge (the edges crossed).
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      if (normals[j].dot(out[k]) > offsets[j] + 1e-12) return {};
    }
  }
  return out;
}

std::vector<double> convexWeights(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p) {
  const std::size_t n = polygon.size();
  std::vector<double> weights(n, 0.0);
  auto cross = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); };
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const Eigen::Vector2d a = polygon[0], b = polygon[k], c = polygon[k + 1];
    const double area = cross(b - a, c - a);
    if (area <= 0.0) continue;
    const double wb = cross(p - a, c - a) / area, wc = cross(b - a, p - a) / area;
    const double wa = 1.0 - wb - wc;
    if (wa < -1e-12 || wb < -1e-12 || wc < -1e-12) continue;
    weights[0] = std::max(wa, 0.0);
    weights[k] = std::max(wb, 0.0);
    weights[k + 1] = std::max(wc, 0.0);
    const double sum = weights[0] + weights[k] + weights[k + 1];
    for (double& w : weights) w /= sum;
    return weights;
  }
  return {};  // outside
}

}  // namespace stance::planner::detail
