// An SRDF's self-collision exclusions and group states (formats::readSrdf, the
// sidecar's `srdf` key): exclusions before the sidecar's filters, postures after the
// sidecar's; the virtual joint skipped; every bad file named with its line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/srdf_file.hpp"

namespace stance::planner {
namespace {

const std::string kData = std::string(STANCE_SOURCE_DIR) + "/tests/planner/data/";

// Self pairs of the robot's shapes between bodies a and b.
int selfPairs(const Robot& robot, kinematics::Index a, kinematics::Index b) {
  int count = 0;
  const auto& shapes = robot.collision.robotShapes();
  for (const collision::CollisionPair& p : robot.collision.pairs()) {
    if (p.environment) continue;
    const auto x = shapes[p.shapeA].body, y = shapes[p.shapeB].body;
    count += (x == a && y == b) || (x == b && y == a);
  }
  return count;
}

TEST(Srdf, DisabledPairsAndGroupStatesJoinTheRobot) {
  const Robot robot = formats::loadRobot(kData + "urdf_shapes_srdf.stance.yaml");
  const kinematics::Index arm = robot.model.frames[robot.model.frameIndexOrThrow("arm")].body;
  EXPECT_EQ(selfPairs(robot, 0, arm), 0);  // base / tip disabled: base / arm's body
  const kinematics::Index shoulder = robot.model.qIndex[robot.model.jointIndexOrThrow("shoulder")];
  ASSERT_TRUE(robot.postures.count("raised"));
  EXPECT_DOUBLE_EQ(robot.postures.at("raised")[shoulder], 0.5);
  EXPECT_DOUBLE_EQ(robot.postures.at("raised")[2], 0.3);  // at the sidecar's root height
  EXPECT_DOUBLE_EQ(robot.postures.at("lowered")[shoulder], -0.25);  // the sidecar's wins
}

TEST(Srdf, TheSidecarsIncludeWinsOverADisabledPair) {
  const std::string path = (std::filesystem::temp_directory_path() / "stance_srdf_include.stance.yaml").string();
  std::ofstream(path) << "robot: urdf_shapes\nurdf: " << kData << "../../collision/data/urdf_shapes.urdf\n"
                      << "srdf: " << kData << "urdf_shapes.srdf\n"
                      << "self_collision: {exclude_adjacent: false, include: [[base, arm]]}\n";
  const Robot robot = formats::loadRobot(path);
  const kinematics::Index arm = robot.model.frames[robot.model.frameIndexOrThrow("arm")].body;
  EXPECT_GT(selfPairs(robot, 0, arm), 0);
  std::filesystem::remove(path);
}

TEST(Srdf, BadFilesNameTheLineAndElement) {
  const Robot robot = formats::loadRobot(kData + "urdf_shapes_rsdf.stance.yaml");
  const std::string path = (std::filesystem::temp_directory_path() / "stance_bad.srdf").string();
  const auto message = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      formats::readSrdf(robot.model, path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).substr(path.size());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("<robot>\n<disable_collisions link1=\"base\" link2=\"nose\"/></robot>"),
            ":2: <disable_collisions>: expected links of the URDF, not 'nose'");
  EXPECT_EQ(message("<robot><disable_collisions link1=\"base\"/></robot>"),
            ":1: <disable_collisions>: expected a 'link2' attribute");
  EXPECT_EQ(message("<robot><group_state name=\"s\"><joint name=\"elbow\" value=\"1\"/></group_state></robot>"),
            ":1: <group_state name=\"s\"> <joint>: expected a moving joint of the URDF, not 'elbow'");
  EXPECT_EQ(message("<robot><group_state name=\"s\"><joint name=\"shoulder\" value=\"2\"/></group_state></robot>"),
            ":1: <group_state name=\"s\"> <joint name=\"shoulder\">: expected a value within the joint's limits");
  EXPECT_EQ(message("<robot><group_state name=\"s\"><joint name=\"shoulder\" value=\"x\"/></group_state></robot>"),
            ":1: <group_state name=\"s\"> <joint name=\"shoulder\">: expected a number 'value'");
  EXPECT_EQ(message("<semantic/>"), ":1: document: expected a <robot> element");
  EXPECT_EQ(message("<robot/>"), "no error");
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stance::planner
