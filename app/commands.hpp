#pragma once
// The stance command's subcommands. Each adds itself to the application with its
// typed options (CLI11); its callback runs it and sets `status`, the process's exit
// status: 0 success, 1 an error (its message printed), 3 a check that ran and
// failed (simulate); 2, a usage error, comes from the option parser.
#include <CLI/CLI.hpp>

#include "data_directory.hpp"

namespace stance::app {

void addPlanCommand(CLI::App& app, int& status);
void addReproduceCommand(CLI::App& app, int& status);  // --figures with the viewer
void addExportCommand(CLI::App& app, int& status);
void addRobotCommand(CLI::App& app, int& status);
void addViewCommand(CLI::App& app, int& status);       // with the viewer (STANCE_WITH_VIEWER)
void addFiguresCommand(CLI::App& app, int& status);    // with the viewer
void addSimulateCommand(CLI::App& app, int& status);   // with the physics check (STANCE_WITH_PHYSICS)

}  // namespace stance::app
