#include "reach_check.hpp"

#include <algorithm>
#include <cstdio>

#include "stance/kinematics/reach.hpp"

namespace stance::planner::detail {

namespace {

// Where a contact's reference point can be: a point (fixed) or a polygon (free),
// with the polygon's centre and radius for the polygon-polygon bound.
struct Region {
  bool point = false;
  Vector3 centre = Vector3::Zero();
  double radius = 0.0;
  const EnvironmentSurface* surface = nullptr;
};

Region regionOf(const Scene& scene, const Contact& c) {
  const RobotSurface& robotSurface = scene.robot->surfaces[c.robotSurface];
  Region r;
  if (c.fixed) {
    r.point = true;
    r.centre = c.worldFromRobotSurface.act(Vector3(robotSurface.centre.x(), robotSurface.centre.y(), 0.0));
    return r;
  }
  const EnvironmentSurface& s = scene.environment.surfaces()[c.environmentSurface];
  r.surface = &s;
  Vector2 mean = Vector2::Zero();
  for (const Vector2& v : s.polygon) mean += v;
  mean /= static_cast<double>(s.polygon.size());
  for (const Vector2& v : s.polygon) r.radius = std::max(r.radius, (v - mean).norm());
  r.centre = s.worldFromSurface.act(Vector3(mean.x(), mean.y(), 0.0));
  return r;
}

// A lower bound on the distance between two regions (exact unless both are polygons).
double separation(const Region& a, const Region& b) {
  if (a.point && b.point) return (a.centre - b.centre).norm();
  if (a.point) return b.surface->distanceTo(a.centre);
  if (b.point) return a.surface->distanceTo(b.centre);
  return std::max(0.0, (a.centre - b.centre).norm() - a.radius - b.radius);
}

}  // namespace

std::string reachConflict(const Scene& scene, const ContactSet& contacts, double slack) {
  const Robot& robot = *scene.robot;
  const kinematics::Model& model = robot.model;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    for (std::size_t j = i + 1; j < contacts.size(); ++j) {
      const RobotSurface& si = robot.surfaces[contacts[i].robotSurface];
      const RobotSurface& sj = robot.surfaces[contacts[j].robotSurface];
      const kinematics::Frame& fi = model.frames[si.frame];
      const kinematics::Frame& fj = model.frames[sj.frame];
      const double span = kinematics::maximumPointDistance(
          model, fi.body, fi.bodyFromFrame.act(Vector3(si.centre.x(), si.centre.y(), 0.0)), fj.body,
          fj.bodyFromFrame.act(Vector3(sj.centre.x(), sj.centre.y(), 0.0)));
      const double apart = separation(regionOf(scene, contacts[i]), regionOf(scene, contacts[j]));
      if (apart <= span + slack) continue;
      char text[256];
      std::snprintf(text, sizeof text, "'%s' and '%s' are at least %.3f m apart; the robot spans at most %.3f m",
                    si.name.c_str(), sj.name.c_str(), apart, span);
      return text;
    }
  }
  return {};
}

}  // namespace stance::planner::detail
