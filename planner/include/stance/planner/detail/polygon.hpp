#pragma once
// Small planar-polygon helpers for contact surfaces.
#include <Eigen/Core>
#include <vector>

namespace stance::planner::detail {

// True for a convex polygon (at least 3 vertices) given counter-clockwise.
bool isConvexCounterClockwise(const std::vector<Eigen::Vector2d>& polygon);
// Area centroid of a simple polygon.
Eigen::Vector2d polygonCentroid(const std::vector<Eigen::Vector2d>& polygon);
/// Area enclosed (positive for counter-clockwise vertices).
double polygonArea(const std::vector<Eigen::Vector2d>& polygon);
// Signed distance from a point to the boundary of a convex CCW polygon, negative
// inside (the largest of the edge-line distances).
double signedDistanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
// Euclidean distance from a point to a convex CCW polygon, 0 inside.
double distanceToConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
// The convex CCW polygon whose points lie at least `inset` inside `polygon` (every
// edge moved inward by it); empty when nothing is left.
std::vector<Eigen::Vector2d> insetConvexPolygon(const std::vector<Eigen::Vector2d>& polygon, double inset);
// Weights w >= 0, sum 1, with sum w_k polygon[k] = p, for p inside a convex polygon
// (barycentric in a fan triangle from vertex 0).
std::vector<double> convexWeights(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);

}  // namespace stance::planner::detail
