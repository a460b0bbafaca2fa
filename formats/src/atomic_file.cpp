#include "stance/formats/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <vector>

namespace stance::formats {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::filesystem::path target(path);
  const std::filesystem::path directory = target.has_parent_path() ? target.parent_path() : ".";
  std::string pattern = (directory / (target.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0) throw std::runtime_error(path + ": cannot create a file in " + directory.string() + ": " + std::strerror(errno));
  const auto failWith = [&](const char* step) {
    const int error = errno;
    ::close(fd);
    ::unlink(name.data());
    throw std::runtime_error(path + ": " + step + ": " + std::strerror(error));
  };
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n == 0) errno = ENOSPC;  // no byte taken and no error given: nothing more fits
    if (n <= 0) failWith("cannot write");
    written += static_cast<std::size_t>(n);
  }
  if (::fchmod(fd, 0644) != 0 || ::fsync(fd) != 0) failWith("cannot flush to disk");
  if (::close(fd) != 0) {
    ::unlink(name.data());
    throw std::runtime_error(path + ": cannot close: " + std::strerror(errno));
  }
  if (::rename(name.data(), path.c_str()) != 0) {
    const int error = errno;
    ::unlink(name.data());
    throw std::runtime_error(path + ": cannot rename into place: " + std::strerror(error));
  }
  // Make the rename itself durable; the file is complete either way.
  const int directoryFd = ::open(directory.c_str(), O_RDONLY | O_DIRECTORY);
  if (directoryFd >= 0) {
    ::fsync(directoryFd);
    ::close(directoryFd);
  }
}

}  // namespace stance::formats
