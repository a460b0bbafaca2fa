#include "viewer_test_support.hpp"

#include <unistd.h>

#include <fstream>
#include <sstream>

#include "fixture_plan.hpp"
#include "stance/formats/robot_file.hpp"

namespace stance::viewer::testing {

namespace fs = std::filesystem;

void ScratchDirectory::SetUp() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  directory_ = fs::temp_directory_path() /
               ("stance_viewer_" + std::string(test->name()) + "_" + std::to_string(::getpid()));
  fs::remove_all(directory_);
  fs::create_directories(directory_);
}

void ScratchDirectory::TearDown() { fs::remove_all(directory_); }

namespace {

// The fixture file lives as long as the test process.
struct FixtureFile {
  std::string path;
  FixtureFile()
      : path(writeGlassPlan(
            (fs::temp_directory_path() / ("stance_viewer_glass_" + std::to_string(::getpid()) + ".json")).string())) {}
  ~FixtureFile() { fs::remove(path); }
};

}  // namespace

const std::string& glassPlanPath() {
  static const FixtureFile file;
  return file.path;
}

const std::string& glassPlanText() {
  static const std::string text = [] {
    std::ifstream file(glassPlanPath());
    std::ostringstream out;
    out << file.rdbuf();
    return out.str();
  }();
  return text;
}

std::string robotsDirectory() { return std::string(STANCE_SOURCE_DIR) + "/robots"; }

const planner::Robot& hrp2c() {
  static const planner::Robot robot = formats::loadRobot(robotsDirectory() + "/hrp2c/hrp2c.stance.yaml");
  return robot;
}

const collision::CollisionModel& hrp2cCollision() {
  static const collision::CollisionModel& model = hrp2c().collision;
  return model;
}

}  // namespace stance::viewer::testing
