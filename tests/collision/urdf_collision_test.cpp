// A URDF's own <collision> elements as robot shapes (formats::loadRobot): boxes and
// spheres as themselves, a cylinder as the prism that circumscribes it, in the frame
// of their link (a link merged into its parent by a fixed joint included); a sidecar's
// collision list overrides them link by link; a mesh is a clear error until meshes are
// read; bad geometry names the link.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "stance/formats/robot_file.hpp"
#include "stance/kinematics/kinematics.hpp"

namespace stance::collision {
namespace {

namespace kin = stance::kinematics;
const std::string kData = std::string(STANCE_SOURCE_DIR) + "/tests/collision/data/";

TEST(UrdfCollision, TheUrdfsBoxesSpheresAndCylindersAreTheRobotsShapes) {
  const planner::Robot robot = formats::loadRobot(kData + "urdf_shapes.stance.yaml");
  const auto& shapes = robot.collision.robotShapes();
  ASSERT_EQ(shapes.size(), 4u);
  const kin::Index arm = robot.model.frames[robot.model.frameIndexOrThrow("arm")].body;
  ASSERT_NE(arm, 0);

  EXPECT_EQ(shapes[0].link, "base");
  EXPECT_EQ(shapes[0].body, 0);
  EXPECT_EQ(shapes[0].shape.core, CoreType::Box);
  EXPECT_TRUE(shapes[0].shape.halfExtents.isApprox(Vector3(0.1, 0.15, 0.05)));
  EXPECT_TRUE(shapes[0].bodyFromShape.translation.isApprox(Vector3(0, 0, 0.05)));
  EXPECT_TRUE(shapes[0].bodyFromShape.rotation.isApprox(kin::rotationFromRpy(0, 0, 0.5)));

  EXPECT_EQ(shapes[1].link, "arm");
  EXPECT_EQ(shapes[1].body, arm);
  EXPECT_EQ(shapes[1].shape.core, CoreType::Point);
  EXPECT_DOUBLE_EQ(shapes[1].shape.radius, 0.04);
  EXPECT_TRUE(shapes[1].bodyFromShape.translation.isApprox(Vector3(0, 0, 0.3)));

  // The cylinder (r 0.03, length 0.2, its axis turned onto the arm's x): a hull whose
  // support is never below the cylinder's, and at most 1/cos(pi/16) above it.
  EXPECT_EQ(shapes[2].link, "arm");
  ASSERT_EQ(shapes[2].shape.core, CoreType::Hull);
  EXPECT_TRUE(shapes[2].bodyFromShape.translation.isApprox(Vector3(0, 0, 0.15)));
  EXPECT_TRUE(shapes[2].bodyFromShape.rotation.isApprox(kin::rotationFromRpy(0, std::numbers::pi / 2, 0)));
  const ConvexHull& hull = *shapes[2].shape.hull;
  EXPECT_EQ(hull.vertices.size(), 32u);
  std::mt19937_64 random(4);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 500; ++trial) {
    const Vector3 d = Vector3(normal(random), normal(random), normal(random)).normalized();
    const double cylinder = 0.03 * d.head<2>().norm() + 0.1 * std::abs(d.z());
    const double polytope = hull.vertices[hull.support(d)].dot(d);
    EXPECT_GE(polytope, cylinder - 1e-12);
    EXPECT_LE(polytope, 0.03 / std::cos(std::numbers::pi / 16) * d.head<2>().norm() + 0.1 * std::abs(d.z()) + 1e-12);
  }

  // The tip, merged into the arm's body by its fixed joint: 0.4 m up the arm.
  EXPECT_EQ(shapes[3].link, "tip");
  EXPECT_EQ(shapes[3].body, arm);
  EXPECT_TRUE(shapes[3].bodyFromShape.translation.isApprox(Vector3(0, 0, 0.4)));
  // And the adjacent bodies are not checked against each other: base / arm excluded.
  for (const CollisionPair& pair : robot.collision.pairs()) {
    if (pair.environment) continue;
    EXPECT_NE(shapes[pair.shapeA].body, shapes[pair.shapeB].body);
  }
}

TEST(UrdfCollision, ASidecarsListReplacesTheUrdfsShapesLinkByLink) {
  const planner::Robot robot = formats::loadRobot(kData + "urdf_shapes_override.stance.yaml");
  const auto& shapes = robot.collision.robotShapes();
  ASSERT_EQ(shapes.size(), 3u);
  EXPECT_EQ(shapes[0].link, "arm");
  EXPECT_EQ(shapes[0].shape.core, CoreType::Segment);
  EXPECT_EQ(shapes[1].link, "base");
  EXPECT_EQ(shapes[2].link, "tip");
  // The collision part alone reads the URDF's shapes the same way.
  const CollisionModel alone = formats::loadCollisionModel(robot.model, kData + "urdf_shapes_override.stance.yaml");
  EXPECT_EQ(alone.robotShapes().size(), 3u);
}

TEST(UrdfCollision, AMeshIsAnErrorNamingTheFileLinkAndMesh) {
  try {
    formats::loadRobot(kData + "urdf_mesh.stance.yaml");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              kData + "urdf_mesh.urdf: link 'arm' <collision> mesh 'package://urdf_shapes/meshes/arm.stl': expected a "
                      "box, sphere or cylinder (meshes are not read yet; give the link's shapes in the sidecar's "
                      "collision list)");
  }
}

TEST(UrdfCollision, BadGeometryNamesTheLink) {
  std::string xml = "<robot name=\"r\"><link name=\"base\"><collision><geometry>GEOMETRY</geometry></collision>"
                    "</link></robot>";
  const auto message = [&](const std::string& geometry) {
    std::string text = xml;
    text.replace(text.find("GEOMETRY"), 8, geometry);
    std::vector<kin::UrdfCollision> collisions;
    kin::UrdfOptions options;
    options.collisions = &collisions;
    try {
      kin::loadUrdfString(text, "bad.urdf", options);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("<box size=\"0 0.3 0.1\"/>"),
            "bad.urdf: link 'base' <collision> 1: <box> size x must be a positive finite number");
  EXPECT_EQ(message("<cylinder radius=\"0.1\" length=\"-1\"/>"),
            "bad.urdf: link 'base' <collision> 1: <cylinder> length must be a positive finite number");
  EXPECT_EQ(message("<sphere radius=\"0.1\"/>"), "no error");
}

}  // namespace
}  // namespace stance::collision
