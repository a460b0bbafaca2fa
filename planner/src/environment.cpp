#include "stance/planner/environment.hpp"

#include <cmath>
#include <stdexcept>

#include "stance/planner/detail/polygon.hpp"

namespace stance::planner {
namespace {

// Rotation whose z axis is the face's outward normal (box frame), x and y in the face.
Matrix3 faceRotation(BoxFace face) {
  Matrix3 r;
  switch (face) {
    case BoxFace::PlusZ: r << 1, 0, 0, 0, 1, 0, 0, 0, 1; break;
    case BoxFace::MinusZ: r << 1, 0, 0, 0, -1, 0, 0, 0, -1; break;
    case BoxFace::PlusX: r << 0, 0, 1, 1, 0, 0, 0, 1, 0; break;
    case BoxFace::MinusX: r << 0, 0, -1, -1, 0, 0, 0, 1, 0; break;
    case BoxFace::PlusY: r << 0, 1, 0, 0, 0, 1, 1, 0, 0; break;
    case BoxFace::MinusY: r << 1, 0, 0, 0, 0, -1, 0, 1, 0; break;
  }
  return r;
}

}  // namespace

int Environment::addBox(const std::string& name, const Transform& worldFromBox, const Vector3& size) {
  if (objectIndex(name) >= 0) throw std::invalid_argument("environment object '" + name + "' defined twice");
  if (!(size.minCoeff() > 0.0) || !size.allFinite()) {
    throw std::invalid_argument("environment box '" + name + "': size must be three positive numbers");
  }
  objects_.push_back({name, ObjectKind::Box, worldFromBox, size});
  return static_cast<int>(objects_.size() - 1);
}

int Environment::addFloor(const std::string& name, double height, double halfExtent) {
  if (objectIndex(name) >= 0) throw std::invalid_argument("environment object '" + name + "' defined twice");
  Transform pose;
  pose.translation.z() = height;
  objects_.push_back({name, ObjectKind::Floor, pose, Vector3::Zero()});
  EnvironmentSurface surface;
  surface.name = name;
  surface.object = static_cast<int>(objects_.size() - 1);
  surface.worldFromSurface = pose;
  surface.polygon = {{halfExtent, -halfExtent}, {halfExtent, halfExtent}, {-halfExtent, halfExtent},
                     {-halfExtent, -halfExtent}};
  addSurface(std::move(surface));
  return static_cast<int>(objects_.size() - 1);
}

int Environment::addBoxFaceSurface(const std::string& surfaceName, const std::string& boxName, BoxFace face,
                                   double friction, double inset) {
  const int object = objectIndex(boxName);
  if (object < 0 || objects_[object].kind != ObjectKind::Box) {
    throw std::invalid_argument("surface '" + surfaceName + "': no box named '" + boxName + "'");
  }
  const EnvironmentObject& box = objects_[object];
  const Matrix3 boxFromFace = faceRotation(face);
  const Vector3 half = 0.5 * box.size;
  // Face centre: half extent along the normal; the face spans the two other axes.
  const Vector3 normal = boxFromFace.col(2);
  const Vector3 extentX = (boxFromFace.col(0).cwiseAbs().array() * half.array()).matrix();
  const Vector3 extentY = (boxFromFace.col(1).cwiseAbs().array() * half.array()).matrix();
  const double hx = extentX.sum() - inset;
  const double hy = extentY.sum() - inset;
  if (!(hx > 0.0 && hy > 0.0)) {
    throw std::invalid_argument("surface '" + surfaceName + "': inset larger than the face");
  }
  EnvironmentSurface surface;
  surface.name = surfaceName;
  surface.object = object;
  surface.friction = friction;
  surface.worldFromSurface =
      box.worldFromObject * Transform(boxFromFace, (normal.cwiseAbs().array() * half.array()).matrix().norm() * normal);
  surface.polygon = {{hx, -hy}, {hx, hy}, {-hx, hy}, {-hx, -hy}};
  return addSurface(std::move(surface));
}

double EnvironmentSurface::distanceTo(const Vector3& point) const {
  const Vector3 local = worldFromSurface.actInverse(point);
  return std::hypot(detail::distanceToConvexPolygon(polygon, local.head<2>()), local.z());
}

int Environment::addSurface(EnvironmentSurface surface) {
  if (surfaceIndex(surface.name) >= 0) {
    throw std::invalid_argument("environment surface '" + surface.name + "' defined twice");
  }
  if (!detail::isConvexCounterClockwise(surface.polygon)) {
    throw std::invalid_argument("environment surface '" + surface.name +
                                "': polygon must be convex with counter-clockwise vertices");
  }
  if (!(surface.friction > 0.0)) {
    throw std::invalid_argument("environment surface '" + surface.name + "': friction must be positive");
  }
  surfaces_.push_back(std::move(surface));
  return static_cast<int>(surfaces_.size() - 1);
}

int Environment::objectIndex(const std::string& name) const {
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    if (objects_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Environment::surfaceIndex(const std::string& name) const {
  for (std::size_t i = 0; i < surfaces_.size(); ++i) {
    if (surfaces_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace stance::planner
