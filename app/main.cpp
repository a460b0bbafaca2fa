// stance: plan acyclic multi-contact motion for humanoid robots, then look at the plan,
// export it, simulate it. `stance --help` lists the commands, `stance COMMAND --help`
// their options.
#include <iostream>
#include <string>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app("stance: acyclic multi-contact motion planning for humanoid robots", "stance");
  app.set_version_flag("--version", "stance " STANCE_VERSION);
  app.require_subcommand(1);
  app.fallthrough(false);
  int status = 0;
  stance::app::addPlanCommand(app, status);
  stance::app::addExportCommand(app, status);
  stance::app::addRobotCommand(app, status);
#ifdef STANCE_WITH_VIEWER
  stance::app::addViewCommand(app, status);
  stance::app::addFiguresCommand(app, status);
#endif
#ifdef STANCE_WITH_PHYSICS
  stance::app::addSimulateCommand(app, status);
#endif
  stance::app::addReproduceCommand(app, status);
  if (argc < 2) {  // what there is to do
    std::cerr << app.help();
    return 2;
  }
  if (const std::string first = argv[1]; first.empty() || first[0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* command : app.get_subcommands([](const CLI::App*) { return true; })) {
      known = known || command->get_name() == first;
      names += (names.empty() ? "" : ", ") + command->get_name();
    }
    if (!known) {
      std::cerr << "stance: unknown command '" << first << "' (commands: " << names << "; see stance --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "stance: " << e.what() << "\n";
    return 1;
  }
  return status;
}
