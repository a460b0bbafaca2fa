// mc_rtc's RSDF surface files as contact surfaces (formats::addRsdfSurfaces, the
// sidecar's `rsdf` key): a frame per planar surface on its link, turned so that +z
// points out of the robot, the polygon mirrored with it and counter-clockwise; other
// surface kinds skipped; every bad file named with its line and element.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/rsdf_file.hpp"
#include "stance/kinematics/kinematics.hpp"
#include "stance/planner/detail/polygon.hpp"

namespace stance::planner {
namespace {

const std::string kData = std::string(STANCE_SOURCE_DIR) + "/tests/planner/data/";

TEST(Rsdf, PlanarSurfacesBecomeContactSurfacesFacingOut) {
  const Robot robot = formats::loadRobot(kData + "urdf_shapes_rsdf.stance.yaml");
  ASSERT_EQ(robot.surfaces.size(), 2u);  // the gripper surface is not a planar contact
  // Files by name: base.rsdf, then tip.rsdf.
  const RobotSurface& bottom = robot.surfaces[0];
  const RobotSurface& pad = robot.surfaces[1];
  EXPECT_EQ(bottom.name, "BaseBottom");
  EXPECT_EQ(pad.name, "TipPad");
  for (const RobotSurface* s : {&bottom, &pad}) {
    EXPECT_EQ(robot.model.frames[s->frame].name, s->name);
    EXPECT_TRUE(detail::isConvexCounterClockwise(s->polygon)) << s->name;
  }
  kinematics::Data data(robot.model);
  const Eigen::VectorXd q = kinematics::neutralConfiguration(robot.model);
  kinematics::forwardKinematics(robot.model, data, q);
  // The tip pad: 1 cm above the tip's origin (0.1 + 0.4 m up the arm), +z of the RSDF
  // (the arm's +z) turned to point down into... out of the pad: -z of the arm.
  const kinematics::Transform padFrame = kinematics::frameTransform(robot.model, data, pad.frame);
  const kinematics::Transform tipFrame =
      kinematics::frameTransform(robot.model, data, robot.model.frameIndexOrThrow("tip"));
  EXPECT_TRUE(padFrame.translation.isApprox(tipFrame.act(kinematics::Vector3(0, 0, 0.01))));
  EXPECT_TRUE(padFrame.rotation.col(2).isApprox(-tipFrame.rotation.col(2)));
  EXPECT_TRUE(padFrame.rotation.col(0).isApprox(tipFrame.rotation.col(0)));
  // Mirrored across x: the RSDF's (0.03, 0.02) corner is at y = -0.02 in the new frame,
  // which lies at the same point in the world.
  bool found = false;
  for (const auto& v : pad.polygon) found = found || v.isApprox(Eigen::Vector2d(0.03, -0.02));
  EXPECT_TRUE(found);
  const kinematics::Vector3 corner = padFrame.act(kinematics::Vector3(0.03, -0.02, 0));
  EXPECT_TRUE(corner.isApprox(tipFrame.act(kinematics::Vector3(0.03, 0.02, 0.01))));
  // The base's bottom faces down in the world (the RSDF's +z up, into the base).
  const kinematics::Transform bottomFrame = kinematics::frameTransform(robot.model, data, bottom.frame);
  EXPECT_TRUE(bottomFrame.rotation.col(2).isApprox(kinematics::Vector3(0, 0, -1)));
  EXPECT_NEAR(bottomFrame.translation.z() - data.worldFromBody[0].translation.z(), -0.05, 1e-12);
}

class RsdfErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    directory_ = std::filesystem::temp_directory_path() /
                 ("stance_rsdf_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    std::filesystem::create_directories(directory_);
  }
  void TearDown() override { std::filesystem::remove_all(directory_); }
  // What addRsdfSurfaces says of a file holding `text`.
  std::string message(const std::string& text) {
    const std::string path = (directory_ / "bad.rsdf").string();
    std::ofstream(path) << text;
    Robot robot = formats::loadRobot(kData + "urdf_shapes_rsdf.stance.yaml");
    try {
      formats::addRsdfSurfaces(robot, path);
    } catch (const std::runtime_error& e) {
      return std::string(e.what()).substr(path.size());
    }
    return "no error";
  }
  std::filesystem::path directory_;
};

TEST_F(RsdfErrors, NameTheFileLineAndElement) {
  const std::string square = "<points><point xy=\"0 0\"/><point xy=\"1 0\"/><point xy=\"1 1\"/></points>";
  EXPECT_EQ(message("<robot><planar_surface name=\"A\" link=\"nose\">" + square + "</planar_surface></robot>"),
            ":1: <planar_surface name=\"A\"> link: expected a link of the URDF, not 'nose'");
  EXPECT_EQ(message("<robot>\n<planar_surface name=\"TipPad\" link=\"tip\">" + square + "</planar_surface></robot>"),
            ":2: <planar_surface name=\"TipPad\">: expected a name no frame or surface of the robot has already");
  EXPECT_EQ(message("<robot><planar_surface name=\"A\" link=\"tip\"><points><point xy=\"0 0\"/><point xy=\"1 0\"/>"
                    "<point xy=\"0 1\"/><point xy=\"0.2 0.2\"/></points></planar_surface></robot>"),
            ":1: <planar_surface name=\"A\"> <points>: expected a convex polygon of at least 3 points");
  EXPECT_EQ(message("<robot><planar_surface name=\"A\" link=\"tip\"><points><point xy=\"0 zero\"/></points>"
                    "</planar_surface></robot>"),
            ":1: <planar_surface name=\"A\"> <point> xy: expected 2 finite numbers");
  EXPECT_EQ(message("<robot><planar_surface name=\"A\" link=\"tip\"><origin xyz=\"0 0 1e400\"/>" + square +
                    "</planar_surface></robot>"),
            ":1: <planar_surface name=\"A\"> <origin> xyz: expected 3 finite numbers");
  const std::string unparsed = message("<robot>\n<planar_surface name=\"A\"\n");
  EXPECT_NE(unparsed.find(": document: expected XML (Error="), std::string::npos) << unparsed;
  EXPECT_EQ(message("<surfaces/>"), ":1: document: expected a <robot> element");
  EXPECT_EQ(message("<robot><planar_surface link=\"tip\"/></robot>"), ":1: <planar_surface>: expected a name");
}

TEST(Rsdf, ASidecarNamingAMissingFileSaysWhere) {
  const std::string path = (std::filesystem::temp_directory_path() / "stance_rsdf_missing.stance.yaml").string();
  std::ofstream(path) << "robot: urdf_shapes\nurdf: " << kData << "../../collision/data/urdf_shapes.urdf\n"
                      << "rsdf: [no_such.rsdf]\n";
  try {
    formats::loadRobot(path);
    FAIL();
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ":3:"), std::string::npos) << what;
    EXPECT_NE(what.find("rsdf[0]: expected readable RSDF surfaces: "), std::string::npos) << what;
    EXPECT_NE(what.find("no_such.rsdf: expected an RSDF file or a directory of them"), std::string::npos) << what;
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace stance::planner
