// libFuzzer target: mc_rtc's RSDF surface files (formats::addRsdfSurfaces) on a small
// robot of the tests. Any input ends in the robot's new contact surfaces or a
// std::runtime_error naming the file, line and element; a surface that is added is
// convex and counter-clockwise, on a frame of the model.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "input_file.hpp"
#include "stance/formats/robot_file.hpp"
#include "stance/formats/rsdf_file.hpp"
#include "stance/planner/detail/polygon.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const stance::planner::Robot robot =
      stance::formats::loadRobot(std::string(STANCE_SOURCE_DIR) + "/tests/planner/data/urdf_shapes_rsdf.stance.yaml");
  const std::string path = stance::fuzz::writeInputFile(data, size, "input.rsdf");
  stance::planner::Robot copy = robot;
  try {
    stance::formats::addRsdfSurfaces(copy, path);
  } catch (const std::runtime_error&) {
    return 0;
  }
  for (std::size_t i = robot.surfaces.size(); i < copy.surfaces.size(); ++i) {
    const stance::planner::RobotSurface& s = copy.surfaces[i];
    if (!stance::planner::detail::isConvexCounterClockwise(s.polygon) || s.frame < 0 ||
        s.frame >= static_cast<int>(copy.model.frames.size()))
      __builtin_trap();  // accepted what the planner cannot use
  }
  return 0;
}
