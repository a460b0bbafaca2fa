#pragma once
// The fuzz input as a file, for readers that take a path: written whole to one file
// per process (`name` in the temporary directory, made unique by the process id).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace stance::fuzz {

inline std::string writeInputFile(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("stance_fuzz_" + std::to_string(::getpid()) + "_" + name)).string();
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace stance::fuzz
