#pragma once
#include <string>
#include <vector>

namespace stance::viewer {

// Runs a program (argv[0] is its path, no shell) and waits for it; its output goes
// to this process's stderr. Throws std::runtime_error naming `what` when it cannot
// be started or exits with a non-zero status.
void runProgram(const std::vector<std::string>& argv, const std::string& what);

// True when `path` names an executable file.
bool isExecutable(const std::string& path);

}  // namespace stance::viewer
