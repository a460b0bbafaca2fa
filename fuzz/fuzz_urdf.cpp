// libFuzzer target: the URDF reader. Any input ends in a model or in a
// kinematics::ModelError (a std::runtime_error) naming the problem; never a crash,
// a hang or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "stance/kinematics/kinematics.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  try {
    const stance::kinematics::Model model = stance::kinematics::loadUrdfString(xml, "fuzz.urdf");
    stance::kinematics::Data workspace(model);
    stance::kinematics::forwardKinematics(model, workspace, stance::kinematics::neutralConfiguration(model));
  } catch (const std::runtime_error&) {
  }
  return 0;
}
