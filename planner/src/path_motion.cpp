#include "path_motion.hpp"

#include <chrono>
#include <iterator>

#include "transition_posture.hpp"

namespace stance::planner::detail {

PathMotion::PathMotion(const Scenario& scenario, const GuidePotential& potential, int workers, std::stop_token stop)
    : scenario_(scenario), potential_(potential), nodes_(scenario) {
  if (scenario.planner.transitions != TransitionCheck::Motion) return;
  for (int w = 0; w < workers; ++w) {
    stepMotions_.push_back(std::make_unique<StepMotion>(scenario));
    stepMotions_.back()->setStopToken(stop);
  }
}

void PathMotion::make(Step& step, SonGeneration& sons, int worker) {
  StepMotion& motion = *stepMotions_[static_cast<std::size_t>(worker)];
  step.made = motion.make(step.from, step.to, 0);
  if (step.made.ok) return;
  const bool adding = step.to.contacts.size() > step.from.contacts.size();
  PostureRequest key =
      transitionRequest(step.from.contacts, step.from.q, step.to.contacts, step.to.q, scenario_.tasks, 0.0);
  // From the father's side of whatever the son's witness went across.
  key.start = step.from.q;
  key.reference = step.from.q;
  PostureResult touching = sons.generate(key, worker);
  if (touching.status != PostureStatus::Solved && adding) {
    key.start = step.to.q;
    key.reference = step.to.q;
    touching = sons.generate(key, worker);
  }
  if (touching.status != PostureStatus::Solved) return;
  PostureRequest again;
  again.contacts = step.to.contacts;
  again.tasks = scenario_.tasks;
  again.start = touching.q;
  again.reference = touching.q;
  const PostureResult& r = sons.generate(again, worker);
  if (r.status != PostureStatus::Solved) return;
  PlanNode witness = step.to;
  witness.q = r.q;
  witness.vertexForces = r.vertexForces;
  witness.torques = r.torques;
  Transition made = motion.make(step.from, witness, 0);
  if (!made.ok) return;
  step.made = std::move(made);
  step.witness = std::move(witness);
}

bool PathMotion::pathMade(int id, SearchTree& tree, SonGeneration& sons, JobQueue& queue, PlanStatistics& stats) {
  if (!active()) return true;
  using Clock = std::chrono::steady_clock;
  const auto begin = Clock::now();
  const auto spent = [&] { seconds_ += std::chrono::duration<double>(Clock::now() - begin).count(); };
  const std::vector<int> path = tree.pathTo(id);
  for (;;) {
    std::vector<Step> jobs;
    jobs.reserve(path.size());    // never moved while the jobs run
    std::vector<std::size_t> at;  // each job's place on the path
    for (std::size_t i = 1; i < path.size(); ++i) {
      if (steps_.count(path[i])) continue;
      jobs.push_back({nodes_.node(tree, path[i - 1]), nodes_.node(tree, path[i]), {}, {}});
      at.push_back(i);
    }
    std::vector<int> tickets;
    for (Step& step : jobs) {
      tickets.push_back(queue.submit([this, &sons, &step](int worker) { make(step, sons, worker); }, false));
    }
    queue.wait(tickets, nullptr);
    stats.motionSteps += static_cast<int>(jobs.size());
    // In path order: a step whose father got a new witness in this round was made
    // from the old one, and is made again in the next.
    std::vector<char> rewitnessed(path.size(), 0);
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      if (rewitnessed[at[j] - 1]) continue;
      steps_[path[at[j]]] = std::move(jobs[j].made);
      if (!jobs[j].witness) continue;
      TreeNode& son = tree[path[at[j]]];
      son.q = jobs[j].witness->q;
      son.forces = jobs[j].witness->vertexForces;
      son.potential = potential_.value(son.q);
      rewitnessed[at[j]] = 1;
      ++stats.witnessesRepaired;
      for (auto it = steps_.begin(); it != steps_.end();) {  // the steps from it, made from the old witness
        it = tree[it->first].parent == path[at[j]] ? steps_.erase(it) : std::next(it);
      }
    }
    bool missing = false;
    for (std::size_t i = 1; i < path.size() && !missing; ++i) {
      const auto made = steps_.find(path[i]);
      if (made == steps_.end()) {
        missing = true;
      } else if (!made->second.ok) {
        ++stats.motionRefused;
        tree.kill(path[i]);
        spent();
        return false;
      }
    }
    if (!missing) break;
  }
  spent();
  return true;
}

std::vector<Transition> PathMotion::takeTransitionsAlong(const std::vector<int>& path) {
  std::vector<Transition> transitions;
  if (!active()) return transitions;
  for (std::size_t i = 1; i < path.size(); ++i) {
    transitions.push_back(std::move(steps_.at(path[i])));
    transitions.back().fromNode = static_cast<int>(i - 1);
    transitions.back().toNode = static_cast<int>(i);
  }
  return transitions;
}

}  // namespace stance::planner::detail
