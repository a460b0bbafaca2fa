#pragma once
// Convex hull of points in the plane (Andrew's monotone chain), counter-clockwise,
// without collinear points; fewer than three distinct points come back as they are.
#include <vector>

#include <Eigen/Core>

namespace stance::viewer {

std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points);

}  // namespace stance::viewer
