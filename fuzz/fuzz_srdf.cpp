// libFuzzer target: a semantic robot description (formats::readSrdf) for a small robot
// of the tests. Any input ends in its exclusions and postures or a std::runtime_error
// naming the file, line and element; every posture read lies within the joint limits.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "input_file.hpp"
#include "stance/formats/robot_file.hpp"
#include "stance/formats/srdf_file.hpp"
#include "stance/kinematics/configuration.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const stance::planner::Robot robot =
      stance::formats::loadRobot(std::string(STANCE_SOURCE_DIR) + "/tests/planner/data/urdf_shapes_rsdf.stance.yaml");
  const std::string path = stance::fuzz::writeInputFile(data, size, "input.srdf");
  try {
    const stance::formats::Srdf srdf = stance::formats::readSrdf(robot.model, path, 0.5);
    for (const auto& [name, q] : srdf.postures) {
      if (!stance::kinematics::isWithinLimits(robot.model, q, 1e-6)) __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
