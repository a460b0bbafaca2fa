// stance plan SCENARIO.yaml -o PLAN.json: the contact plan and its motion.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>

#include "commands.hpp"
#include "signal_stop.hpp"
#include "stance/formats/scenario_file.hpp"
#include "stance/formats/plan_file.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/motion.hpp"
#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::app {
namespace {

using namespace stance::planner;

struct PlanOptions {
  std::string scenario, output;
  int threads = -1;  // -1: the scenario's
  long long seed = -1;
  int maxNodes = -1;
  double maxSeconds = -1.0;
  bool noBodyFields = false, quiet = false, recordExploration = false, noMotion = false, partial = false;
};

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
  int samples = 0, solves = 0;
  for (const Transition& t : motion.transitions) {
    samples += static_cast<int>(t.samples.size());
    solves += t.waypointSolves;
  }
  std::fprintf(stderr, "motion: %zu transitions, %d samples (%d waypoint solves), %.1f s long, computed in %.2f s%s\n",
               motion.transitions.size(), samples, solves, motion.duration, motion.seconds,
               motion.complete ? "" : "; INCOMPLETE");
  for (const Transition& t : motion.transitions) {
    if (!t.ok) std::fprintf(stderr, "  transition %d -> %d: %s\n", t.fromNode, t.toNode, t.failure.c_str());
  }
}

int plan(const PlanOptions& o) {
  Scenario scenario = formats::loadScenario(o.scenario);
  if (o.threads >= 0) scenario.planner.threads = o.threads;
  if (o.seed >= 0) scenario.planner.seed = static_cast<unsigned>(o.seed);
  if (o.maxNodes > 0) scenario.planner.maxNodes = o.maxNodes;
  if (o.maxSeconds > 0) scenario.planner.maxSeconds = o.maxSeconds;
  if (o.noBodyFields) scenario.potential.useBodyFields = false;
  if (o.recordExploration) scenario.planner.recordExploration = true;
  // No motion wanted: the search need not make one either.
  if (o.noMotion && scenario.planner.transitions == TransitionCheck::Motion) {
    scenario.planner.transitions = TransitionCheck::KeyPostures;
  }
  // Ctrl-C or SIGTERM: the search (or the motion) stops; nothing is written, or with
  // --partial the path to the best node found.
  const SignalStop signalStop;
  PlanControl control;
  if (!o.quiet) control.progress = printProgress;
  control.stop = signalStop.token();
  control.partialOnStop = o.partial;
  Plan result = planContacts(scenario, control);
  printSummary(result);
  // The plan of a search stopped short of the goal: written when asked and not empty.
  auto stoppedShort = [&](const std::string& why, int status) {
    const bool write = result.statistics.partial && !result.nodes.empty();
    if (write) formats::writePlanJson(result, scenario, o.output);
    std::cerr << "stance: " << why << "; "
              << (write ? "partial plan of " + std::to_string(result.nodes.size()) + " nodes written to "
                        : std::string("nothing written to "))
              << o.output << "\n";
    return status;
  };
  auto interrupted = [&] {
    const int number = signalStop.signal();
    return stoppedShort(std::string("interrupted by ") + (number == SIGINT ? "SIGINT" : "SIGTERM"), 128 + number);
  };
  if (result.statistics.stopReason == StopReason::Cancelled) return interrupted();
  if (!result.statistics.success) {
    return stoppedShort(std::string("no plan found (") + toString(result.statistics.stopReason) + ")", 1);
  }
  if (!o.noMotion) {
    // check_transitions: motion made it in the search already.
    if (scenario.planner.transitions != TransitionCheck::Motion) {
      MotionSettings motionSettings;
      motionSettings.threads = scenario.planner.threads;
      result.motion = planMotion(scenario, result, motionSettings, signalStop.token());
      if (signalStop.signal() != 0) return interrupted();
    }
    printMotionSummary(result.motion);
  }
  formats::writePlanJson(result, scenario, o.output);
  std::cerr << "plan written to " << o.output << "\n";
  return 0;
}

}  // namespace

void addPlanCommand(CLI::App& app, int& status) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* c = app.add_subcommand("plan", "Plan the contacts from a scenario's start to its goal, and the motion "
                                           "between them; write the plan as JSON (docs/plan-schema.md)");
  c->add_option("scenario", o->scenario, "the scenario file (scenarios/README.md)")->required();
  c->add_option("-o,--output", o->output, "the plan file to write (whole or not at all)")->required();
  c->add_option("--threads", o->threads, "worker threads; 0: every core (default: the scenario's limits.threads)")
      ->check(CLI::Range(0, 1024));
  c->add_option("--seed", o->seed,
                "S > 0 starts each posture generation from its father's witness with the joints jittered "
                "(limits.start_jitter, drawn from S): another search, the same for any thread count")
      ->check(CLI::Range(0LL, static_cast<long long>(std::numeric_limits<unsigned>::max())));
  c->add_option("--max-nodes", o->maxNodes, "stop after this many nodes (default: limits.max_nodes)")
      ->check(CLI::Range(1, std::numeric_limits<int>::max()));
  c->add_option("--max-seconds", o->maxSeconds, "stop after this long, s (default: limits.max_seconds)")
      ->check(CLI::PositiveNumber);
  c->add_flag("--no-body-fields", o->noBodyFields, "the potential without its per-body fields (eq. 12 ablation)");
  c->add_flag("--quiet", o->quiet, "no progress line");
  c->add_flag("--record-exploration", o->recordExploration, "keep every generated waist position (Fig. 6)");
  c->add_flag("--no-motion", o->noMotion,
              "make and write no motion (a scenario that checks the motion in the search, the default, then "
              "checks its transition postures only)");
  c->add_flag("--partial", o->partial,
              "when the search stops short of the goal (a limit, Ctrl-C, SIGTERM), write the path to the best "
              "node found, marked partial (no motion); the exit status still says the goal was not reached");
  c->footer("Ctrl-C or SIGTERM stops the search; nothing is written (or the partial plan, with --partial), the "
            "exit status is 128 + the signal.");
  c->callback([o, &status] { status = plan(*o); });
}

}  // namespace stance::app
