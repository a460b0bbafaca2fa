#pragma once
/// @file
/// The environment: solid objects (boxes, the floor) and the named planar surfaces
/// on them that robot surfaces may be placed on.
#include <string>
#include <vector>

#include "stance/planner/robot.hpp"

namespace stance::planner {

enum class ObjectKind { Box, Floor };

struct EnvironmentObject {
  std::string name;
  ObjectKind kind = ObjectKind::Box;
  Transform worldFromObject;      ///< box centre / floor plane (z = 0, solid below)
  Vector3 size = Vector3::Zero();  ///< box full edge lengths
};

/// A convex polygon in the xy-plane of worldFromSurface, whose +z is the outward
/// normal of the object's face (pointing into free space). Vertices CCW from +z.
struct EnvironmentSurface {
  std::string name;
  int object = -1;  ///< index into Environment::objects
  Transform worldFromSurface;
  std::vector<Vector2> polygon;
  double friction = 0.7;  ///< Coulomb coefficient used by the equilibrium constraints

  Vector3 normal() const { return worldFromSurface.rotation.col(2); }
  /// Euclidean distance from a world point to the polygon (0 on it).
  double distanceTo(const Vector3& point) const;
};

/// Faces of a box, named by their outward normal in the box frame.
enum class BoxFace { PlusX, MinusX, PlusY, MinusY, PlusZ, MinusZ };

class Environment {
 public:
  int addBox(const std::string& name, const Transform& worldFromBox, const Vector3& size);
  /// The floor: the plane z = height, solid below; its surface is a square of
  /// `halfExtent` around the origin.
  int addFloor(const std::string& name, double height = 0.0, double halfExtent = 50.0);
  /// A contact surface covering a whole box face (inset by `inset` on every side).
  int addBoxFaceSurface(const std::string& surfaceName, const std::string& boxName, BoxFace face,
                        double friction = 0.7, double inset = 0.0);
  int addSurface(EnvironmentSurface surface);

  const std::vector<EnvironmentObject>& objects() const { return objects_; }
  const std::vector<EnvironmentSurface>& surfaces() const { return surfaces_; }
  int objectIndex(const std::string& name) const;   ///< -1 when absent
  int surfaceIndex(const std::string& name) const;  ///< -1 when absent

 private:
  std::vector<EnvironmentObject> objects_;
  std::vector<EnvironmentSurface> surfaces_;
};

}  // namespace stance::planner
