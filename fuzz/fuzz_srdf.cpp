// libFuzzer target: a semantic robot description (formats::readSrdf) for a small robot
// of the tests. Any input ends in its exclusions and postures or a std::runtime_error
// naming the file, line and element; every posture read lies within the joint limits.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/srdf_file.hpp"
#include "stance/kinematics/configuration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const stance::planner::Robot robot =
      stance::formats::loadRobot(std::string(STANCE_SOURCE_DIR) + "/tests/planner/data/urdf_shapes_rsdf.stance.yaml");
  static const std::string path =
      (std::filesystem::temp_directory_path() / ("stance_fuzz_" + std::to_string(::getpid()) + ".srdf")).string();
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const stance::formats::Srdf srdf = stance::formats::readSrdf(robot.model, path, 0.5);
    for (const auto& [name, q] : srdf.postures) {
      if (!stance::kinematics::isWithinLimits(robot.model, q, 1e-6)) __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
