// The stance command:
//   stance plan SCENARIO.yaml -o PLAN.json [--threads N] [--seed S] [--max-nodes N]
//                                          [--max-seconds T] [--no-body-fields] [--quiet]
//   stance reproduce [-o TABLE.md] [--max-seconds T]   the paper's experiments, side by side
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "reproduce.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"

namespace {

using namespace stance::planner;

int usage(const char* why) {
  if (why) std::cerr << "stance: " << why << "\n";
  std::cerr << "usage:\n"
               "  stance plan SCENARIO.yaml -o PLAN.json [--threads N] [--seed S] [--max-nodes N]\n"
               "                                         [--max-seconds T] [--no-body-fields] [--quiet]\n"
               "  stance reproduce [-o TABLE.md] [--max-seconds T]\n";
  return 2;
}

// Parses an integer or a number for an option; false (with a message) when malformed.
bool parseNumber(const std::string& option, const char* text, double& out) {
  char* end = nullptr;
  out = std::strtod(text, &end);
  if (end == text || *end != '\0') {
    std::cerr << "stance: " << option << " expects a number, got '" << text << "'\n";
    return false;
  }
  return true;
}

void printProgress(const PlannerProgress& p) {
  std::fprintf(stderr, "\r  nodes %6d  tree %6d  generations %7d  best potential %10.4f  %7.2f s", p.nodesGenerated,
               p.treeSize, p.postureGenerations, p.bestPotential, p.seconds);
  std::fflush(stderr);
}

void printSummary(const Plan& plan) {
  const PlanStatistics& s = plan.statistics;
  std::fprintf(stderr, "\n%s: %s after %d nodes (%d posture generations, %d solved, %d discarded as too close), "
                       "tree %d, %.2f s on %d thread%s; plan of %zu nodes\n",
               plan.scenario.c_str(), s.stopReason.c_str(), s.nodesGenerated, s.postureGenerations, s.postureSuccesses,
               s.discardedTooClose, s.treeSize, s.seconds, s.threads, s.threads == 1 ? "" : "s", plan.nodes.size());
}

int plan(const std::vector<std::string>& args) {
  std::string scenarioPath, output;
  double threads = -1, seed = -1, maxNodes = -1, maxSeconds = -1;
  bool noBodyFields = false, quiet = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](double& out) {
      if (i + 1 >= args.size()) return false;
      return parseNumber(a, args[++i].c_str(), out);
    };
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) return usage("-o expects a file name");
      output = args[++i];
    } else if (a == "--threads") {
      if (!value(threads) || threads < 0) return usage("--threads expects a count >= 0 (0: all cores)");
    } else if (a == "--seed") {
      if (!value(seed) || seed < 0) return usage("--seed expects a non-negative integer");
    } else if (a == "--max-nodes") {
      if (!value(maxNodes) || maxNodes < 1) return usage("--max-nodes expects a positive integer");
    } else if (a == "--max-seconds") {
      if (!value(maxSeconds) || maxSeconds <= 0) return usage("--max-seconds expects a positive number");
    } else if (a == "--no-body-fields") {
      noBodyFields = true;
    } else if (a == "--quiet") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (scenarioPath.empty()) {
      scenarioPath = a;
    } else {
      return usage("only one scenario file may be given");
    }
  }
  if (scenarioPath.empty()) return usage("plan needs a scenario file");
  if (output.empty()) return usage("plan needs -o PLAN.json");
  Scenario scenario = loadScenario(scenarioPath);
  if (threads >= 0) scenario.planner.threads = static_cast<int>(threads);
  if (seed >= 0) scenario.planner.seed = static_cast<unsigned>(seed);
  if (maxNodes > 0) scenario.planner.maxNodes = static_cast<int>(maxNodes);
  if (maxSeconds > 0) scenario.planner.maxSeconds = maxSeconds;
  if (noBodyFields) scenario.potential.useBodyFields = false;
  const Plan result = planContacts(scenario, quiet ? ProgressCallback{} : ProgressCallback(printProgress));
  printSummary(result);
  if (!result.statistics.success) {
    std::cerr << "stance: no plan found (" << result.statistics.stopReason << "); nothing written to " << output << "\n";
    return 1;
  }
  writePlanJson(result, scenario, output);
  std::cerr << "plan written to " << output << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(nullptr);
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "plan") return plan(args);
    if (command == "reproduce") return stance::app::reproduce(args);
    if (command == "--help" || command == "-h" || command == "help") {
      usage(nullptr);
      return 0;
    }
    return usage(("unknown command '" + command + "'").c_str());
  } catch (const std::exception& e) {
    std::cerr << "stance: " << e.what() << "\n";
    return 1;
  }
}
