// The stance command:
//   stance plan SCENARIO.yaml -o PLAN.json [--threads N] [--seed S] [--max-nodes N]
//                                          [--max-seconds T] [--no-body-fields] [--quiet]
//                                          [--record-exploration]
//   stance view PLAN.json -o PLAN.html [--robots DIR]   the plan in 3D, one self-contained page
//   stance figures PLAN.json [MORE.json ...] -o DIR [--every K] [--columns C] [--format svg|png]
//                                             filmstrip of the first plan, exploration scatter of all
//   stance reproduce [-o TABLE.md] [--max-seconds T] [--figures DIR] [--only SCENARIO]
//                                             the paper's experiments, side by side
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "reproduce.hpp"
#include "signal_stop.hpp"
#include "simulate.hpp"
#include "stance/planner/atomic_file.hpp"
#include "stance/viewer/figures.hpp"
#include "stance/viewer/plan_file.hpp"
#include "stance/viewer/viewer.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/motion.hpp"
#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"

namespace {

using namespace stance::planner;

int usage(const char* why) {
  if (why) std::cerr << "stance: " << why << "\n";
  std::cerr << "usage:\n"
               "  stance plan SCENARIO.yaml -o PLAN.json [--threads N] [--seed S] [--max-nodes N]\n"
               "                                         [--max-seconds T] [--no-body-fields] [--quiet]\n"
               "                                         [--record-exploration] [--no-motion]\n"
               "  stance view PLAN.json -o PLAN.html [--robots DIR]\n"
               "  stance figures PLAN.json [MORE.json ...] -o DIR [--every K] [--columns C] [--format svg|png]\n"
               "                                                  [--robots DIR]\n"
               "  stance reproduce [-o TABLE.md] [--max-seconds T] [--figures DIR] [--only SCENARIO]\n"
               "  stance export PLAN.json -o TRAJECTORY.csv   (the motion's joint trajectory: t, then q_names)\n"
               "  stance simulate PLAN.json [-o REPORT.json] [--push NEWTONS] [--threads N] [--robots DIR] [--no-motion]\n"
               "                            [--no-nodes] [--save-model MODEL.xml]   (the plan in MuJoCo; --help for more)\n"
               "--seed S > 0 starts each posture generation from its father's witness with the joints\n"
               "jittered (limits.start_jitter, drawn from S): another search, the same for any thread count.\n"
               "plan --no-motion makes no motion and writes none (a scenario that checks the motion in the\n"
               "search, the default, then checks its transition postures only).\n";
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
  std::fprintf(stderr, "\n%s: %s after %d nodes (%d posture generations, %d solved, %d refused for want of a transition, "
                       "%d discarded as too close, %d known duplicates skipped), "
                       "tree %d, %.2f s on %d thread%s; plan of %zu nodes\n",
               plan.scenario.c_str(), toString(s.stopReason), s.nodesGenerated, s.postureGenerations, s.postureSuccesses,
               s.transitionsRefused, s.discardedTooClose, s.duplicatesSkipped, s.treeSize, s.seconds, s.threads,
               s.threads == 1 ? "" : "s", plan.nodes.size());
  if (s.motionSteps > 0) {
    std::fprintf(stderr,
                 "the search made the motion of %d steps (%d nodes given another witness for it, %d taken out "
                 "for want of it)\n",
                 s.motionSteps, s.witnessesRepaired, s.motionRefused);
  }
}

void printMotionSummary(const Motion& motion) {
  int samples = 0, solves = 0, failed = 0;
  for (const Transition& t : motion.transitions) {
    samples += static_cast<int>(t.samples.size());
    solves += t.waypointSolves;
    failed += !t.ok;
  }
  std::fprintf(stderr, "motion: %zu transitions, %d samples (%d waypoint solves), %.1f s long, computed in %.2f s%s\n",
               motion.transitions.size(), samples, solves, motion.duration, motion.seconds,
               motion.complete ? "" : "; INCOMPLETE");
  for (const Transition& t : motion.transitions) {
    if (!t.ok) std::fprintf(stderr, "  transition %d -> %d: %s\n", t.fromNode, t.toNode, t.failure.c_str());
  }
}

int plan(const std::vector<std::string>& args) {
  std::string scenarioPath, output;
  double threads = -1, seed = -1, maxNodes = -1, maxSeconds = -1;
  bool noBodyFields = false, quiet = false, recordExploration = false, noMotion = false;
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
    } else if (a == "--no-motion") {
      noMotion = true;
    } else if (a == "--record-exploration") {
      recordExploration = true;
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
  if (recordExploration) scenario.planner.recordExploration = true;
  // No motion wanted: the search need not make one either.
  if (noMotion && scenario.planner.transitions == TransitionCheck::Motion) {
    scenario.planner.transitions = TransitionCheck::KeyPostures;
  }
  // Ctrl-C or SIGTERM: the search (or the motion) stops, nothing is written.
  const stance::app::SignalStop signalStop;
  auto interrupted = [&] {
    const int number = signalStop.signal();
    std::cerr << "stance: interrupted by " << (number == SIGINT ? "SIGINT" : "SIGTERM") << "; nothing written to "
              << output << "\n";
    return 128 + number;
  };
  Plan result = planContacts(scenario, {quiet ? ProgressCallback{} : ProgressCallback(printProgress), signalStop.token()});
  printSummary(result);
  if (result.statistics.stopReason == StopReason::Cancelled) return interrupted();
  if (!result.statistics.success) {
    std::cerr << "stance: no plan found (" << toString(result.statistics.stopReason) << "); nothing written to " << output << "\n";
    return 1;
  }
  if (!noMotion) {
    // check_transitions: motion made it in the search already.
    if (scenario.planner.transitions != TransitionCheck::Motion) {
      MotionSettings motionSettings;
      motionSettings.threads = scenario.planner.threads;
      result.motion = planMotion(scenario, result, motionSettings, signalStop.token());
      if (signalStop.signal() != 0) return interrupted();
    }
    printMotionSummary(result.motion);
  }
  writePlanJson(result, scenario, output);
  std::cerr << "plan written to " << output << "\n";
  return 0;
}

// The plan's motion as CSV: a header "t,<q_names>", then one row per sample.
int exportTrajectory(const std::vector<std::string>& args) {
  std::string planPath, output;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output") {
      if (i + 1 >= args.size()) return usage("-o expects a file name");
      output = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (planPath.empty()) {
      planPath = a;
    } else {
      return usage("only one plan file may be given");
    }
  }
  if (planPath.empty()) return usage("export needs a plan file");
  if (output.empty()) return usage("export needs -o TRAJECTORY.csv");
  const stance::viewer::PlanFile plan = stance::viewer::readPlanFile(planPath);
  if (!plan.hasMotion) {
    std::cerr << "stance: " << planPath << ": motion: missing (the plan was written with --no-motion); nothing written\n";
    return 1;
  }
  if (!plan.motion.empty() && plan.motion.front().q.size() != static_cast<Eigen::Index>(plan.qNames.size())) {
    std::cerr << "stance: " << planPath << ": motion: samples of " << plan.motion.front().q.size()
              << " numbers for " << plan.qNames.size() << " q_names; nothing written\n";
    return 1;
  }
  std::string csv = "t";
  for (const std::string& name : plan.qNames) csv += "," + name;
  csv += "\n";
  char number[32];
  for (const stance::viewer::PlanMotionSample& s : plan.motion) {
    std::snprintf(number, sizeof number, "%.9g", s.time);
    csv += number;
    for (Eigen::Index i = 0; i < s.q.size(); ++i) {
      std::snprintf(number, sizeof number, ",%.17g", s.q[i]);
      csv += number;
    }
    csv += "\n";
  }
  writeFileAtomically(output, csv);
  std::cerr << "trajectory of " << plan.motion.size() << " samples written to " << output
            << (plan.motionComplete ? "" : " (the motion is incomplete: it stops where a transition failed)") << "\n";
  return 0;
}

int view(const std::vector<std::string>& args) {
  std::string planPath, output;
  stance::viewer::ViewOptions options;
  options.robotsDirectory = std::string(STANCE_SOURCE_DIR) + "/robots";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "-o" || a == "--output" || a == "--robots") {
      if (i + 1 >= args.size()) return usage((a + " expects a path").c_str());
      (a == "--robots" ? options.robotsDirectory : output) = args[++i];
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else if (planPath.empty()) {
      planPath = a;
    } else {
      return usage("only one plan file may be given");
    }
  }
  if (planPath.empty()) return usage("view needs a plan file");
  if (output.empty()) return usage("view needs -o PLAN.html");
  stance::viewer::writeViewer(planPath, output, options);
  std::cerr << "viewer written to " << output << "\n";
  return 0;
}

// Filmstrip of the first plan; scatter of the waists of every plan that recorded
// its exploration (run them with and without --no-body-fields for Fig. 6).
int figures(const std::vector<std::string>& args) {
  std::vector<std::string> plans;
  std::string directory, format = "svg";
  stance::viewer::FilmstripOptions filmstrip;
  stance::viewer::ViewOptions view;
  view.robotsDirectory = std::string(STANCE_SOURCE_DIR) + "/robots";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    double number = 0;
    if (a == "-o" || a == "--output" || a == "--robots" || a == "--format") {
      if (i + 1 >= args.size()) return usage((a + " expects a value").c_str());
      (a == "--robots" ? view.robotsDirectory : a == "--format" ? format : directory) = args[++i];
    } else if (a == "--every" || a == "--columns") {
      if (i + 1 >= args.size() || !parseNumber(a, args[++i].c_str(), number) || number < 1) {
        return usage((a + " expects a positive integer").c_str());
      }
      (a == "--every" ? filmstrip.every : filmstrip.columns) = static_cast<int>(number);
    } else if (!a.empty() && a[0] == '-') {
      return usage(("unknown option " + a).c_str());
    } else {
      plans.push_back(a);
    }
  }
  if (plans.empty()) return usage("figures needs a plan file");
  if (directory.empty()) return usage("figures needs -o DIR");
  if (format != "svg" && format != "png") return usage("--format expects svg or png");
  std::filesystem::create_directories(directory);
  const stance::viewer::FigureTools tools = stance::viewer::figureToolsFromEnvironment(STANCE_SOURCE_DIR);
  const std::string stem = directory + "/" + std::filesystem::path(plans.front()).stem().string();
  stance::viewer::writeFilmstrip(plans.front(), stem + "-filmstrip.png", filmstrip, view, tools);
  std::cerr << "filmstrip written to " << stem << "-filmstrip.png\n";

  std::vector<stance::viewer::ExplorationRun> runs;
  std::vector<stance::viewer::PlanFileObject> objects;
  std::string title;
  for (const std::string& path : plans) {
    const stance::viewer::PlanFile plan = stance::viewer::readPlanFile(path);
    if (plan.exploration.empty()) continue;
    if (runs.empty()) {
      objects = plan.objects;
      title = plan.scenario + ": waist position of every generated node";
    }
    runs.push_back({std::string(plan.bodyFields ? "with" : "without") + " body fields (" +
                        std::filesystem::path(path).filename().string() + ")",
                    plan.exploration});
  }
  if (runs.empty()) {
    std::cerr << "no exploration scatter: no plan recorded one (stance plan --record-exploration)\n";
    return 0;
  }
  stance::viewer::writeExplorationScatter(title, runs, objects, stem + "-exploration." + format, tools);
  std::cerr << "exploration scatter written to " << stem << "-exploration." << format << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage(nullptr);
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "plan") return plan(args);
    if (command == "view") return view(args);
    if (command == "export") return exportTrajectory(args);
    if (command == "figures") return figures(args);
    if (command == "reproduce") return stance::app::reproduce(args);
    if (command == "simulate") return stance::app::simulate(args);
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
