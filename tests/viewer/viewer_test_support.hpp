#pragma once
// Shared by the viewer suites: a scratch directory per test and the glass fixture
// plan (written once per process), its text, robot and collision model.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "stance/collision/collision_model.hpp"
#include "stance/planner/robot.hpp"

namespace stance::viewer::testing {

class ScratchDirectory : public ::testing::Test {
 protected:
  void SetUp() override;
  void TearDown() override;
  std::filesystem::path directory_;
};

const std::string& glassPlanPath();  // under the system's temporary directory
const std::string& glassPlanText();
const planner::Robot& hrp2c();
const collision::CollisionModel& hrp2cCollision();
std::string robotsDirectory();

}  // namespace stance::viewer::testing
