#pragma once
#include <string>
#include <vector>

namespace stance::figures {

// Runs a program (argv[0] is its path, no shell) and waits for it. Its output goes
// to `logPath`, or to this process's stderr when that is empty. Throws
// std::runtime_error naming `what` (with the log's end) when it cannot be started
// or exits with a non-zero status.
void runProgram(const std::vector<std::string>& argv, const std::string& what, const std::string& logPath = "");

// True when `path` names an executable file.
bool isExecutable(const std::string& path);

}  // namespace stance::figures
