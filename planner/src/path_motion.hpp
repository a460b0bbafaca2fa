#pragma once
// TransitionCheck::Motion, lazily (as Lazy PRM checks edges): a node that reaches the
// goal is taken only once the motion of every step on its path is made. The steps
// not made yet run in parallel, each once (a step's motion depends on its two nodes
// alone). A step that cannot be made is repaired where it can be: the son's stance
// (its contacts where they are) is given another witness, solved from the step's
// transition posture and drawn to it, and the step is made to that one instead.
// The son's witness is one posture of its stance among many, and the one its
// generation found may lie across an obstacle from the father's (a free hand that
// the solver moved through the table's edge); the one near the transition posture
// does not. The son's subtree stays (its contacts are unchanged); the steps from it
// are made again from the new witness. A step that cannot be repaired takes its son
// and the son's subtree out of the search, which goes on. The search pays for the
// motion of the paths it proposes only, and that motion is the plan's.
#include <map>
#include <memory>
#include <stop_token>
#include <vector>

#include "stance/planner/plan.hpp"
#include "stance/planner/potential.hpp"
#include "stance/planner/scenario.hpp"
#include "job_queue.hpp"
#include "plan_extraction.hpp"
#include "search_tree.hpp"
#include "son_generation.hpp"
#include "step_motion.hpp"

namespace stance::planner::detail {

class PathMotion {
 public:
  // Inactive (every path accepted, no motion) unless the scenario checks the motion.
  PathMotion(const Scenario& scenario, const GuidePotential& potential, int workers, std::stop_token stop);
  bool active() const { return !stepMotions_.empty(); }

  // True when every step to `id` can be made (repairs included); else the first that
  // cannot is taken out of `tree` with its subtree. Runs the steps on `queue`.
  bool pathMade(int id, SearchTree& tree, SonGeneration& sons, JobQueue& queue, PlanStatistics& stats);
  // The transitions along `path` (each made by pathMade), moved out, numbered by place on it.
  std::vector<Transition> takeTransitionsAlong(const std::vector<int>& path);
  // Wall time spent making steps.
  double seconds() const { return seconds_; }

 private:
  struct Step {
    PlanNode from, to;
    Transition made;
    std::optional<PlanNode> witness;  // the son's new witness, when the step was repaired
  };
  // The step from `step.from` to `step.to`, repaired if need be (on one worker).
  void make(Step& step, SonGeneration& sons, int worker);

  const Scenario& scenario_;
  const GuidePotential& potential_;
  std::vector<std::unique_ptr<StepMotion>> stepMotions_;  // one per worker
  std::map<int, Transition> steps_;  // by the id of the step's son: made, or failed
  NodeExtraction nodes_;
  double seconds_ = 0.0;
};

}  // namespace stance::planner::detail
