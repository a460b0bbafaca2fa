#include "data_directory.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace stance::app {

std::string dataDirectory() {
  if (const char* chosen = std::getenv("STANCE_DATA_DIR"); chosen && *chosen) return chosen;
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  if (!error) {
    const std::filesystem::path installed = program.parent_path().parent_path() / "share" / "stance";
    if (std::filesystem::is_directory(installed / "scenarios", error)) return installed.string();
  }
  return STANCE_SOURCE_DIR;
}

std::string defaultRobotsDirectory() { return dataDirectory() + "/robots"; }
std::string defaultScenariosDirectory() { return dataDirectory() + "/scenarios"; }

}  // namespace stance::app
