#include "reach_check.hpp"

#include <algorithm>
#include <cmath>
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
    r.centre = c.heldPlacement().act(Vector3(robotSurface.centre.x(), robotSurface.centre.y(), 0.0));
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

std::string reachConflict(const Scene& scene, const ContactSet& contacts, double slack, double angleSlack) {
  const Robot& robot = *scene.robot;
  const kinematics::Model& model = robot.model;
  for (std::size_t i = 0; i < contacts.size(); ++i) {
    if (contacts[i].onlyAbove()) continue;  // anywhere above its surface, in any pose
    for (std::size_t j = i + 1; j < contacts.size(); ++j) {
      if (contacts[j].onlyAbove()) continue;
      const RobotSurface& si = robot.surfaces[contacts[i].robotSurface];
      const RobotSurface& sj = robot.surfaces[contacts[j].robotSurface];
      const kinematics::Frame& fi = model.frames[si.frame];
      const kinematics::Frame& fj = model.frames[sj.frame];
      const double span = kinematics::maximumPointDistance(
          model, fi.body, fi.bodyFromFrame.act(Vector3(si.centre.x(), si.centre.y(), 0.0)), fj.body,
          fj.bodyFromFrame.act(Vector3(sj.centre.x(), sj.centre.y(), 0.0)));
      const double apart = separation(regionOf(scene, contacts[i]), regionOf(scene, contacts[j]));
      char text[256];
      if (apart > span + slack) {
        std::snprintf(text, sizeof text, "'%s' and '%s' are at least %.3f m apart; the robot spans at most %.3f m",
                      si.name.c_str(), sj.name.c_str(), apart, span);
        return text;
      }
      // On their surfaces the two normals make the surfaces' angle; the joints between
      // them may not be able to turn them that far apart, or that close.
      if (robot.normalAngles.size() != robot.surfaces.size() * robot.surfaces.size()) continue;  // not computed
      const kinematics::AngleRange& range =
          robot.normalAngles[static_cast<std::size_t>(contacts[i].robotSurface) * robot.surfaces.size() +
                             static_cast<std::size_t>(contacts[j].robotSurface)];
      const auto& environment = scene.environment.surfaces();
      const Vector3 ni = environment[contacts[i].environmentSurface].normal();
      const Vector3 nj = environment[contacts[j].environmentSurface].normal();
      const double angle = std::atan2(ni.cross(nj).norm(), ni.dot(nj));
      if (angle >= range.lower - angleSlack && angle <= range.upper + angleSlack) continue;
      std::snprintf(text, sizeof text,
                    "the normals of '%s' and '%s' must be %.3f rad apart; the joints between them keep them "
                    "%.3f to %.3f rad apart",
                    si.name.c_str(), sj.name.c_str(), angle, range.lower, range.upper);
      return text;
    }
  }
  return {};
}

}  // namespace stance::planner::detail
