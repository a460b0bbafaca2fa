// The scene the page draws: shape poses by forward kinematics (checked against
// physical facts of the posture, not the same formula), contacts, support polygon,
// centre of mass and tool axis; and errors when the plan does not fit the robot.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "stance/formats/plan_file.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/viewer/view_scene.hpp"
#include "viewer_test_support.hpp"

namespace stance::viewer {
namespace {

using testing::glassPlanPath;
using testing::glassPlanText;
using testing::hrp2c;
using testing::hrp2cCollision;
using Json = nlohmann::json;

const formats::PlanFile& glassPlan() {
  static const formats::PlanFile plan = formats::readPlanFile(glassPlanPath());
  return plan;
}

const ViewScene& glassScene() {
  static const ViewScene scene = buildViewScene(glassPlan(), hrp2c(), hrp2cCollision());
  return scene;
}

int shapeOn(const std::string& link) {
  const auto& shapes = hrp2cCollision().robotShapes();
  for (std::size_t i = 0; i < shapes.size(); ++i) if (shapes[i].link == link) return static_cast<int>(i);
  return -1;
}

// Lowest world z of a (rounded) box shape at a pose.
double lowestPoint(const collision::Shape& box, const Transform& pose) {
  double lowest = kinematics::kInfinity;
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3 sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
    lowest = std::min(lowest, pose.act(box.halfExtents.cwiseProduct(sign)).z());
  }
  return lowest - box.radius;
}

TEST(ViewScene, OnePosePerShapePerNode) {
  ASSERT_EQ(glassScene().nodes.size(), 2u);
  for (const ViewNode& node : glassScene().nodes) EXPECT_EQ(node.worldFromShape.size(), hrp2cCollision().robotShapes().size());
}

// The motion's frames: one per sample (the fixture has three), the root shape where
// the sample's q puts it, times and transitions carried.
TEST(ViewScene, OneFramePerMotionSample) {
  const ViewScene& scene = glassScene();
  ASSERT_EQ(scene.motion.size(), glassPlan().motion.size());
  ASSERT_EQ(scene.motion.size(), 3u);
  const int waist = shapeOn("BODY");
  for (std::size_t k = 0; k < scene.motion.size(); ++k) {
    const ViewFrame& frame = scene.motion[k];
    EXPECT_EQ(frame.worldFromShape.size(), hrp2cCollision().robotShapes().size());
    EXPECT_EQ(frame.transition, 0);
    EXPECT_DOUBLE_EQ(frame.time, glassPlan().motion[k].time);
    const Eigen::VectorXd& q = glassPlan().motion[k].q;
    EXPECT_NEAR(frame.worldFromShape[waist].translation.x(),
                q[0] + (Eigen::Quaterniond(q[6], q[3], q[4], q[5]) *
                        hrp2cCollision().robotShapes()[waist].bodyFromShape.translation).x(),
                1e-12);
  }
}

TEST(ViewScene, RootShapeFollowsTheFreeFlyer) {
  // The waist box is on the root body: its pose is q's root pose times its offset.
  const int waist = shapeOn("BODY");
  ASSERT_GE(waist, 0);
  for (std::size_t n = 0; n < glassPlan().nodes.size(); ++n) {
    const Eigen::VectorXd& q = glassPlan().nodes[n].q;
    const Eigen::Quaterniond root(q[6], q[3], q[4], q[5]);
    const Transform expected = Transform(root.toRotationMatrix(), q.head<3>()) *
                               hrp2cCollision().robotShapes()[waist].bodyFromShape;
    EXPECT_TRUE(glassScene().nodes[n].worldFromShape[waist].isApprox(expected, 1e-12)) << "node " << n;
  }
}

TEST(ViewScene, FeetRestFlatOnTheFloorAtTheStart) {
  // The start posture has both soles flat at z = 0 and each foot box's bottom face is
  // the sole (robots/hrp2c): so the lowest point of each foot box is at z = 0 and the
  // sole polygon is horizontal at z = 0. This goes through the whole leg chain.
  const ViewNode& start = glassScene().nodes[0];
  for (const char* foot : {"RLEG_LINK5", "LLEG_LINK5"}) {
    const int s = shapeOn(foot);
    ASSERT_GE(s, 0) << foot;
    EXPECT_NEAR(lowestPoint(hrp2cCollision().robotShapes()[s].shape, start.worldFromShape[s]), 0.0, 1e-6) << foot;
  }
  ASSERT_EQ(start.contacts.size(), 2u);
  for (const ViewContact& contact : start.contacts) {
    EXPECT_EQ(contact.environmentSurface, "floor");
    ASSERT_GE(contact.polygon.size(), 3u);
    for (const Vector3& v : contact.polygon) EXPECT_NEAR(v.z(), 0.0, 1e-6) << contact.robotSurface;
    // The highlighted shapes are the foot's.
    ASSERT_EQ(contact.shapes.size(), 1u);
    EXPECT_EQ(hrp2cCollision().robotShapes()[contact.shapes[0]].link,
              contact.robotSurface == "r_sole" ? "RLEG_LINK5" : "LLEG_LINK5");
  }
}

TEST(ViewScene, SupportPolygonHoldsBothSolesAndTheCentreOfMass) {
  const ViewNode& start = glassScene().nodes[0];
  EXPECT_NEAR(start.supportHeight, 0.0, 1e-6);
  const auto& polygon = start.supportPolygon;
  ASSERT_GE(polygon.size(), 4u);
  const auto inside = [&](const Eigen::Vector2d& p) {
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Eigen::Vector2d edge = polygon[(i + 1) % polygon.size()] - polygon[i];
      const Eigen::Vector2d to = p - polygon[i];
      if (edge.x() * to.y() - edge.y() * to.x() < -1e-9) return false;  // right of a CCW edge
    }
    return true;
  };
  for (const ViewContact& contact : start.contacts) {
    for (const Vector3& v : contact.polygon) EXPECT_TRUE(inside(v.head<2>())) << contact.robotSurface;
  }
  // Half-sitting is statically stable: the CoM is over the support polygon, at waist height.
  EXPECT_TRUE(inside(start.centerOfMass.head<2>()));
  EXPECT_GT(start.centerOfMass.z(), 0.5);
  EXPECT_LT(start.centerOfMass.z(), 0.9);
}

TEST(ViewScene, CreatedContactIsMarked) {
  EXPECT_FALSE(glassScene().nodes[0].contacts[1].created);
  EXPECT_TRUE(glassScene().nodes[1].contacts[1].created);
}

TEST(ViewScene, GlassAxisIsVerticalAndMovesWithTheRobot) {
  // sit_glass starts with the glass exactly vertical (scenarios/sit_glass.yaml).
  for (const ViewNode& node : glassScene().nodes) {
    ASSERT_EQ(node.tools.size(), 1u);
    EXPECT_EQ(node.tools[0].name, "glass");
    EXPECT_NEAR(node.tools[0].axis.z(), 1.0, 1e-6);
  }
  const Vector3 shift = glassScene().nodes[1].tools[0].origin - glassScene().nodes[0].tools[0].origin;
  EXPECT_TRUE(shift.isApprox(Vector3(0.3, 0, 0), 1e-9)) << shift.transpose();
  // In the right hand, in front of the waist and below the head.
  const Vector3& glass = glassScene().nodes[0].tools[0].origin;
  EXPECT_GT(glass.x(), 0.1);
  EXPECT_LT(glass.y(), 0.0);
  EXPECT_GT(glass.z(), 0.6);
}

TEST(ViewScene, JsonHasEveryShapeAndNode) {
  const Json scene = Json::parse(viewSceneJson(glassScene()));
  EXPECT_EQ(scene["format"], "stance-view");
  EXPECT_EQ(scene["shapes"].size(), hrp2cCollision().robotShapes().size());
  ASSERT_EQ(scene["nodes"].size(), 2u);
  EXPECT_EQ(scene["nodes"][1]["poses"].size(), hrp2cCollision().robotShapes().size());
  EXPECT_EQ(scene["nodes"][1]["poses"][0].size(), 7u);
  EXPECT_EQ(scene["nodes"][0]["tools"][0]["name"], "glass");
  EXPECT_EQ(scene["environment"]["objects"].size(), 3u);
  int segments = 0;
  for (const Json& shape : scene["shapes"]) segments += shape["core"] == "segment";
  EXPECT_GT(segments, 0);  // hrp2c's limbs are capsules
  // Rounded to 1e-5: the waist position reads back within that.
  const Vector3 waist = glassScene().nodes[1].worldFromShape[shapeOn("BODY")].translation;
  EXPECT_NEAR(scene["nodes"][1]["poses"][shapeOn("BODY")][0].get<double>(), waist.x(), 1e-5);
}

std::string sceneError(void (*edit)(Json&)) {
  Json text = Json::parse(glassPlanText());
  edit(text);
  try {
    const formats::PlanFile plan = formats::parsePlanText(text.dump(), "edited.json");
    buildViewScene(plan, hrp2c(), hrp2cCollision());
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ViewScene, PlanThatDoesNotFitTheRobotIsRefused) {
  EXPECT_EQ(sceneError([](Json& p) { p["nodes"][1]["q"].erase(36); }),
            "edited.json: nodes[1].q: expected 37 numbers (robot 'hrp2c'), got 36");
  EXPECT_EQ(sceneError([](Json& p) { p["q_names"][7] = "KNEE"; }),
            "edited.json: q_names[7]: expected 'CHEST_JOINT0' (robot 'hrp2c'), got 'KNEE'");
  EXPECT_EQ(sceneError([](Json& p) { p["q_names"].erase(36); }),
            "edited.json: q_names: robot 'hrp2c' has nq = 37, the plan has 36 names");
  EXPECT_EQ(sceneError([](Json& p) { p["nodes"][0]["contacts"][1]["robot_surface"] = "l_foot"; }),
            "edited.json: nodes[0].contacts[1].robot_surface: robot 'hrp2c' has no contact surface 'l_foot'");
  EXPECT_EQ(sceneError([](Json& p) { p["held_tools"][0] = "cup"; }),
            "edited.json: held_tools[0]: robot 'hrp2c' has no tool 'cup'");
  EXPECT_EQ(sceneError([](Json& p) { p["nodes"][0]["q"][6] = 2.0; }),
            "edited.json: nodes[0].q: the root quaternion q[3..6] is not unit");
  const std::string limit = sceneError([](Json& p) { p["nodes"][1]["q"][10] = 40.0; });
  EXPECT_NE(limit.find("edited.json: nodes[1].q[10]: expected HEAD_JOINT1 within its limits ["), std::string::npos)
      << limit;
  EXPECT_NE(limit.find("got 40.0"), std::string::npos) << limit;
  const std::string quaternion = sceneError([](Json& p) {
    for (int i = 3; i < 7; ++i) p["motion"]["transitions"][0]["samples"][1]["q"][i] = 0.0;
  });
  EXPECT_NE(quaternion.find("edited.json: motion (transition 0, t = "), std::string::npos) << quaternion;
  EXPECT_NE(quaternion.find(").q: the root quaternion q[3..6] is not unit"), std::string::npos) << quaternion;
  EXPECT_EQ(sceneError([](Json&) {}), "");
}

}  // namespace
}  // namespace stance::viewer
