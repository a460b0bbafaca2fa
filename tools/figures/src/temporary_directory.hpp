#pragma once
#include <filesystem>
#include <string>

namespace stance::figures {

// A fresh directory under the system's temporary directory, removed with all it
// holds when this goes out of scope (on errors too).
class TemporaryDirectory {
 public:
  TemporaryDirectory();
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

// The whole content of a file; throws std::runtime_error naming it.
std::string readWholeFile(const std::filesystem::path& path);

}  // namespace stance::figures
