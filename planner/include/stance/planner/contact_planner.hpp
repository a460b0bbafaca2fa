#pragma once
// The contact-set tree planner (paper section II-A): a best-first search over sets
// of contacts. Each son differs from its father by exactly one contact, added or
// removed; the best leaf by the potential f'_T is expanded; sons too close to an
// existing node are discarded; every son is checked by the posture generator with
// the potential as its criterion, which also chooses the new contact's placement.
//
// Posture generations of one expansion run on a pool of threads; their results are merged in a fixed order, so the plan does not depend
// on the number of threads.
#include <functional>

#include "stance/planner/plan.hpp"
#include "stance/planner/scenario.hpp"

namespace stance::planner {

struct PlannerProgress {
  int nodesGenerated = 0;
  int treeSize = 0;
  int postureGenerations = 0;
  double bestPotential = 0.0;
  double seconds = 0.0;
};
using ProgressCallback = std::function<void(const PlannerProgress&)>;

// Runs the search of a scenario. Throws std::runtime_error when the start posture
// does not hold its contacts (the search cannot begin).
Plan planContacts(const Scenario& scenario, const ProgressCallback& progress = {});

}  // namespace stance::planner
