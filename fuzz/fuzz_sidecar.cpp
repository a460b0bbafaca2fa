// libFuzzer target: a robot sidecar's collision part (shapes, pairs, exclusions) on
// hrp2c's model. Any input ends in a collision model or a std::runtime_error naming
// the line and field.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "stance/formats/robot_file.hpp"
#include "stance/collision/collision_model.hpp"
#include "stance/kinematics/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const stance::kinematics::Model model =
      stance::kinematics::loadUrdfFile(std::string(STANCE_SOURCE_DIR) + "/robots/hrp2c/hrp2c.urdf");
  const std::string yaml(reinterpret_cast<const char*>(data), size);
  try {
    stance::formats::loadCollisionModelFromString(model, yaml, "fuzz.stance.yaml");
  } catch (const std::runtime_error&) {
  }
  return 0;
}
