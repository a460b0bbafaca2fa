#pragma once
// The robot models every kinematics test runs on.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

namespace stance::testing {

inline std::vector<std::string> kinematicsTestModels() {
  const std::string root = STANCE_SOURCE_DIR;
  return {
      root + "/robots/hrp2c/hrp2c.urdf",
      root + "/robots/wide3/wide3.urdf",
      root + "/tests/kinematics/data/test_humanoid.urdf",
  };
}

// GoogleTest parameter name: the file's stem.
inline std::string modelTestName(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param.substr(info.param.find_last_of('/') + 1);
  name = name.substr(0, name.find('.'));
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

}  // namespace stance::testing
