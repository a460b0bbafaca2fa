#include "reproduce.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "stance/planner/contact_planner.hpp"

namespace stance::app {
namespace {

struct Experiment {
  const char* name;
  const char* scenario;
  bool bodyFields;
  const char* paper;        // the paper's outcome
  double paperSeconds;      // the paper's planning time (0: failed)
};

// Paper section V: A (sit at a table with a glass) and B (pass under a table).
const Experiment kExperiments[] = {
    {"sit with glass, no body fields", "sit_glass.yaml", false, "5400 nodes, ~4 h, 69-node plan", 4 * 3600.0},
    {"sit with glass, body fields", "sit_glass.yaml", true, "3800 nodes, ~3 h", 3 * 3600.0},
    {"under table, no body fields", "under_table.yaml", false, "failure after 20000 nodes", 0.0},
    {"under table, body fields", "under_table.yaml", true, "2916 nodes, 1.3 h, 141-node plan", 1.3 * 3600.0},
};

}  // namespace

int reproduce(const std::vector<std::string>& args) {
  std::string output = "reproduce.md";
  std::string directory = std::string(STANCE_SOURCE_DIR) + "/scenarios/";
  double maxSeconds = 0.0;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if ((args[i] == "-o" || args[i] == "--output") && i + 1 < args.size()) {
      output = args[++i];
    } else if (args[i] == "--scenarios" && i + 1 < args.size()) {
      directory = args[++i] + "/";
    } else if (args[i] == "--max-seconds" && i + 1 < args.size()) {
      maxSeconds = std::atof(args[++i].c_str());
    } else {
      std::cerr << "stance reproduce: unknown argument '" << args[i] << "'\n";
      return 2;
    }
  }
  std::ostringstream table;
  table << "| experiment | paper (2009, FSQP) | stance: result | nodes | plan length | wall time | speed-up |\n"
        << "|---|---|---|---|---|---|---|\n";
  for (const Experiment& e : kExperiments) {
    planner::Scenario scenario = planner::loadScenario(directory + e.scenario);
    scenario.potential.useBodyFields = e.bodyFields;
    if (maxSeconds > 0.0) scenario.planner.maxSeconds = maxSeconds;
    std::cerr << e.name << " ...\n";
    const planner::Plan plan = planner::planContacts(scenario);
    const planner::PlanStatistics& s = plan.statistics;
    char speedup[64] = "n/a";
    if (s.success && e.paperSeconds > 0.0) std::snprintf(speedup, sizeof speedup, "%.0fx", e.paperSeconds / s.seconds);
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %s | %s | %d | %zu | %.2f s | %s |\n", e.name, e.paper,
                  s.success ? "success" : s.stopReason.c_str(), s.nodesGenerated, plan.nodes.size(), s.seconds,
                  speedup);
    table << line;
    std::cout << line << std::flush;
  }
  std::ofstream file(output);
  if (!file || !(file << table.str())) {
    std::cerr << "stance reproduce: cannot write " << output << "\n";
    return 1;
  }
  std::cerr << "table written to " << output << "\n";
  return 0;
}

}  // namespace stance::app
