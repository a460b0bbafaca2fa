// libFuzzer target: the scenario reader, the file written beside a link to the
// shipped robots (a scenario names its robot by a relative path). Any input ends in a
// validated scenario or a std::runtime_error naming the file, line and field. Each
// robot is loaded once (the robot files have their own targets), so that the
// executions go to the scenario reader.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>

#include "stance/formats/robot_file.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/planner/scenario.hpp"

namespace {

std::string scenarioPath() {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / ("stance_fuzz_scenario_" + std::to_string(::getpid()));
  fs::create_directories(root / "scenarios");
  if (!fs::exists(root / "robots")) fs::create_directory_symlink(fs::path(STANCE_SOURCE_DIR) / "robots", root / "robots");
  return (root / "scenarios" / "fuzz.yaml").string();
}

stance::planner::Robot cachedRobot(const std::string& sidecarPath) {
  static std::map<std::string, stance::planner::Robot> robots;
  auto found = robots.find(sidecarPath);
  if (found == robots.end()) found = robots.emplace(sidecarPath, stance::formats::loadRobot(sidecarPath)).first;
  return found->second;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = scenarioPath();
  {
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    const stance::planner::Scenario scenario = stance::formats::loadScenario(path, cachedRobot);
    if (const std::string wrong = scenario.validate(); !wrong.empty()) {
      // The loader accepted what the planner would refuse: a gap between the two checks.
      __builtin_trap();
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
