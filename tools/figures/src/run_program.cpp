#include "run_program.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

extern char** environ;

namespace stance::figures {

bool isExecutable(const std::string& path) { return ::access(path.c_str(), X_OK) == 0; }

namespace {

// The last lines of a log, for an error message.
std::string logTail(const std::string& logPath) {
  if (logPath.empty()) return "";
  std::ifstream file(logPath);
  std::ostringstream text;
  text << file.rdbuf();
  const std::string log = text.str();
  return log.empty() ? "" : "; its output ends:\n" + log.substr(log.size() > 2000 ? log.size() - 2000 : 0);
}

}  // namespace

void runProgram(const std::vector<std::string>& argv, const std::string& what, const std::string& logPath) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Its stdout joins stderr: stance's stdout carries results (the reproduce table).
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (logPath.empty()) {
    posix_spawn_file_actions_adddup2(&actions, STDERR_FILENO, STDOUT_FILENO);
  } else {
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  }
  pid_t pid = 0;
  const int error = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error(what + ": cannot run " + argv[0] + ": " + std::strerror(error));
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw std::runtime_error(what + ": lost " + argv[0] + ": " + std::strerror(errno));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    throw std::runtime_error(what + ": " + argv[0] +
                             (WIFEXITED(status) ? " exited with status " + std::to_string(WEXITSTATUS(status))
                                                : " was killed by signal " + std::to_string(WTERMSIG(status))) +
                             logTail(logPath));
  }
}

}  // namespace stance::figures
