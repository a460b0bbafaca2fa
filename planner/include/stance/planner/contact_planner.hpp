#pragma once
/// @file
/// The contact-set tree planner (paper section II-A): a best-first search over sets
/// of contacts. Each son differs from its father by exactly one contact, added or
/// removed; the best leaf by the potential f'_T is expanded; sons too close to an
/// existing node are discarded; every son is checked by the posture generator with
/// the potential as its criterion, which also chooses the new contact's placement.
///
/// Beyond the paper, a son joins the tree only once the step to it can be started and
/// finished (PlannerSettings::transitions): its transition posture exists, the moving
/// contact touching while the robot stands on the contacts it keeps (transition_posture.hpp);
/// and by default a goal is taken only once the motion of every step to it is made
/// (motion.hpp), which the plan then carries (Plan::motion).
/// A son that removes a contact has it solved first, from its father's witness (it
/// needs no son witness); none, and the son is not generated; one, and the son's
/// generation starts there, so that its witness lies near the motion that reaches it
/// (which also leaves the search fewer and better sons than generating it from the
/// father and checking it after). A son that adds a
/// contact has its touch-down posture solved after it, where its witness put the
/// contact.
///
/// Posture generations of one expansion run on a pool of threads; their results are merged in a fixed order, so the plan does not depend
/// on the number of threads.
#include <functional>
#include <stop_token>

#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"
#include "stance/planner/thread_pool.hpp"

namespace stance::planner {

struct PlannerProgress {
  int nodesGenerated = 0;
  int treeSize = 0;
  int postureGenerations = 0;
  double bestPotential = 0.0;
  double seconds = 0.0;
};
using ProgressCallback = std::function<void(const PlannerProgress&)>;

/// How a caller follows a search and ends it early.
struct PlanControl {
  ProgressCallback progress;  ///< after every expansion, on the thread that plans
  /// Once stopped (std::stop_source::request_stop, from any thread: a GUI's cancel
  /// button, a signal handler's flag turned into a request, a supervisor), the
  /// posture generations under way end at their solver's next iteration and the
  /// search returns without a plan, StopReason::Cancelled, within milliseconds.
  std::stop_token stop;
  /// Where the search's workers (PlannerSettings::threads - 1 of them) come from;
  /// nullptr: the process's pool (thread_pool.hpp). The plan is the same whichever.
  ThreadPool* pool = nullptr;
  // When the search ends without reaching the goal (a stop, a limit, the tree
  // exhausted), the plan holds the path from the root to the best node found (the
  // lowest potential): PlanStatistics::partial, success false, no motion. Its nodes
  // and steps are as valid as a full plan's; they only end short of the goal.
  bool partialOnStop = false;
};

/// Runs the search of a scenario. Throws std::invalid_argument naming the field when
/// the scenario's settings or its parts are invalid (Scenario::validate), and
/// std::runtime_error when the start posture does not hold its contacts (the search
/// cannot begin). PlannerSettings::maxSeconds is kept the same way as a stop: the
/// generations under way are interrupted at the deadline. With TransitionCheck::Motion
/// the plan's motion is filled (timed with the default MotionSettings); else it is
/// left empty for planMotion.
Plan planContacts(const Scenario& scenario, const PlanControl& control = {});

}  // namespace stance::planner
