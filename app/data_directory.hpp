#pragma once
// Where the data stance ships (robots/, scenarios/, the figure script) is found: the
// directory named by the environment variable STANCE_DATA_DIR; else, for an installed
// stance, <prefix>/share/stance beside the program's <prefix>/bin; else the source
// tree the program was built from. The three share one layout, so a scenario's
// relative robot path (../robots/...) holds in each.
#include <string>

namespace stance::app {

std::string dataDirectory();
std::string defaultRobotsDirectory();     // dataDirectory()/robots
std::string defaultScenariosDirectory();  // dataDirectory()/scenarios

}  // namespace stance::app
