// stance reproduce: the paper's two experiments (section V), side by side with its
// figures, with its posture model and with stance's robust one.
#include "commands.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "stance/formats/scenario_file.hpp"
#include "stance/formats/atomic_file.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/plan.hpp"
#include "reproduce_figures.hpp"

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

struct ReproduceOptions {
  std::string output = "reproduce.md";
  std::string scenarios = defaultScenariosDirectory();
  double maxSeconds = 0.0;
  std::string figures;  // a directory, or none
  std::string only;     // a scenario name: run its two experiments only
};

int reproduce(const ReproduceOptions& o) {
  const std::string directory = o.scenarios + "/";
  const double maxSeconds = o.maxSeconds;
  const std::string& only = o.only;
#ifdef STANCE_WITH_VIEWER
  std::unique_ptr<ReproduceFigures> figures;
  if (!o.figures.empty()) figures = std::make_unique<ReproduceFigures>(o.figures);
#else
  const bool figures = false;
#endif
  std::ostringstream table;
  // Each experiment twice: with the paper's posture model (static equilibrium, no
  // margin, no torques) and with stance's default robust one (balance and friction
  // margins, joint torques within the effort limits). Figures: the paper's model.
  table << "| experiment | model | paper (2009, FSQP) | stance: result | nodes | plan length | wall time | speed-up |\n"
        << "|---|---|---|---|---|---|---|---|\n";
  for (const Experiment& e : kExperiments) {
    if (!only.empty() && std::filesystem::path(e.scenario).stem() != only) continue;
    for (const bool paperModel : {true, false}) {
      planner::Scenario scenario = formats::loadScenario(directory + e.scenario);
      scenario.potential.useBodyFields = e.bodyFields;
      if (paperModel) {
        scenario.posture.withPaperModel();
        scenario.planner.transitions = planner::TransitionCheck::None;  // the paper's search
      }
      char model[128];
      if (paperModel) {
        std::snprintf(model, sizeof model, "paper's (equilibrium)");
      } else {
        std::snprintf(model, sizeof model, "robust (%.0f cm, friction -%.0f %%, torques)",
                      100.0 * scenario.posture.balanceMargin, 100.0 * scenario.posture.frictionMargin);
      }
      if (maxSeconds > 0.0) scenario.planner.maxSeconds = maxSeconds;
      if (figures && paperModel) scenario.planner.recordExploration = true;
      std::cerr << e.name << ", " << model << " model ...\n";
      const planner::Plan plan = planner::planContacts(scenario);
      const planner::PlanStatistics& s = plan.statistics;
      char speedup[64] = "n/a";
      if (s.success && e.paperSeconds > 0.0) std::snprintf(speedup, sizeof speedup, "%.0fx", e.paperSeconds / s.seconds);
      char line[512];
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %d | %zu | %.2f s | %s |\n", e.name, model, e.paper,
                    s.success ? "success" : toString(s.stopReason), s.nodesGenerated, plan.nodes.size(), s.seconds,
                    speedup);
      table << line;
      std::cout << line << std::flush;
#ifdef STANCE_WITH_VIEWER
      if (figures && paperModel) figures->add(e.bodyFields, scenario, plan);
#endif
    }
  }
#ifdef STANCE_WITH_VIEWER
  if (figures) figures->finish();
#endif
  formats::writeFileAtomically(o.output, table.str());
  std::cerr << "table written to " << o.output << "\n";
  return 0;
}

}  // namespace

void addReproduceCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<ReproduceOptions>();
  CLI::App* c = app.add_subcommand("reproduce", "Run the paper's two experiments (sitting at a table with a glass, "
                                                "passing under a table), with and without body fields, with the "
                                                "paper's posture model and stance's robust one; write the table");
  c->add_option("-o,--output", o->output, "the Markdown table to write")->capture_default_str();
  c->add_option("--scenarios", o->scenarios, "where sit_glass.yaml and under_table.yaml are")->capture_default_str();
  c->add_option("--max-seconds", o->maxSeconds, "time limit of each search, s (default: the scenario's)")
      ->check(CLI::PositiveNumber);
#ifdef STANCE_WITH_VIEWER
  c->add_option("--figures", o->figures, "also draw the filmstrips and exploration scatters into this directory");
#endif
  c->add_option("--only", o->only, "one scenario's experiments (sit_glass or under_table)");
  c->callback([o, &status] { status = reproduce(*o); });
}

}  // namespace stance::app
