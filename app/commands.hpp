#pragma once
// The stance command's subcommands. Each adds itself to the application with its
// typed options (CLI11); its callback runs it and sets `status`, the process's exit
// status: 0 success, 1 an error (its message printed), 3 a check that ran and
// failed (simulate); 2, a usage error, comes from the option parser.
#include <CLI/CLI.hpp>

namespace stance::app {

void addPlanCommand(CLI::App& app, int& status);
void addExportCommand(CLI::App& app, int& status);
void addViewCommand(CLI::App& app, int& status);
void addFiguresCommand(CLI::App& app, int& status);
void addReproduceCommand(CLI::App& app, int& status);
void addSimulateCommand(CLI::App& app, int& status);

// Where robots are looked for when a plan names one (view, figures, simulate).
std::string defaultRobotsDirectory();

}  // namespace stance::app
