#include "stance/planner/contact_planner.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "stance/planner/potential.hpp"
#include "job_queue.hpp"
#include "path_motion.hpp"
#include "plan_extraction.hpp"
#include "search_tree.hpp"
#include "son_generation.hpp"
#include "speculation.hpp"

// The search in named parts: the tree and its duplicate test (search_tree.hpp), the
// sons of a node and their posture generations (son_generation.hpp), the sons
// generated ahead of time (speculation.hpp), the motion of a path to the goal
// (path_motion.hpp), and the plan made from the tree (plan_extraction.hpp). This
// file holds the loop that ties them: expand the best open node, merge its sons.

namespace stance::planner {

const char* toString(StopReason reason) {
  switch (reason) {
    case StopReason::NotRun: return "not run";
    case StopReason::GoalReached: return "goal reached";
    case StopReason::NodeLimit: return "node limit";
    case StopReason::TimeLimit: return "time limit";
    case StopReason::TreeExhausted: return "tree exhausted";
    case StopReason::Cancelled: return "cancelled";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;

// Requests `halt` at `until`, unless destroyed first.
std::jthread deadlineThread(std::stop_source& halt, Clock::time_point until) {
  return std::jthread([&halt, until](std::stop_token finished) {
    std::mutex mutex;
    std::condition_variable_any wake;
    std::unique_lock lock(mutex);
    wake.wait_until(lock, finished, until, [] { return false; });
    if (!finished.stop_requested()) halt.request_stop();
  });
}

}  // namespace

Plan planContacts(const Scenario& scenario, const PlanControl& control) {
  const auto started = Clock::now();
  const auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - started).count(); };
  if (const std::string wrong = scenario.validate(); !wrong.empty())
    throw std::invalid_argument((scenario.path.empty() ? std::string("scenario") : scenario.path) + ": " + wrong);
  const PlannerSettings& settings = scenario.planner;
  // Every generation of the search (and of its motion) watches `halt`: the caller's
  // stop, or the deadline, interrupts those under way instead of waiting for them.
  std::stop_source halt;
  const std::stop_callback cancelled(control.stop, [&halt] { halt.request_stop(); });
  std::jthread deadline;
  if (settings.maxSeconds < 1e9) {  // else no limit worth a thread
    deadline = deadlineThread(halt, started + std::chrono::duration_cast<Clock::duration>(
                                                  std::chrono::duration<double>(settings.maxSeconds)));
  }
  const GuidePotential potential(scenario.robot->model, scenario.guide, scenario.potential);
  const int threads = detail::threadCount(settings.threads);

  // Declared before the queue, which their jobs use until its destructor joins them.
  detail::SonGeneration sons(scenario, potential, threads, halt.get_token());
  detail::SearchTree tree(scenario);
  detail::Speculation speculation(scenario, tree, sons);
  detail::PathMotion pathMotion(scenario, potential, threads, halt.get_token());
  // Each worker first generates the root too, result unused, while this thread does:
  // a thread's first generation is slow (thread_pool.hpp), and this keeps that off the
  // first round in a process's first plan.
  detail::JobQueue queue(
      threads, [&sons](int worker) { sons.generate(sons.rootRequest(), worker); }, control.pool);

  Plan plan;
  plan.scenario = scenario.name;
  PlanStatistics& stats = plan.statistics;
  stats.threads = queue.size();
  stats.seed = settings.seed;
  stats.bodyFields = scenario.potential.useBodyFields;

  // The root: the start contacts held where the start posture puts them.
  {
    const PostureResult root = sons.generate(sons.rootRequest(), 0);
    ++stats.postureGenerations;
    if (root.status == PostureStatus::Interrupted) {
      stats.stopReason = control.stop.stop_requested() ? StopReason::Cancelled : StopReason::TimeLimit;
      stats.seconds = elapsed();
      return plan;
    }
    if (root.status != PostureStatus::Solved) {
      throw std::runtime_error(scenario.path + ": the start posture cannot hold the start contacts (" +
                               std::string(toString(root.status)) + ": " + root.message + ")");
    }
    ++stats.postureSuccesses;
    tree.add({sons.rootRequest().contacts, root.q, root.vertexForces, potential.value(root.q), -1});
  }
  detail::OpenList open;
  open.push({tree[0].potential, 0});
  stats.bestPotential = tree[0].potential;
  int goal = tree.reachesGoal(tree[0]) ? 0 : -1;

  while (goal < 0) {
    if (open.empty()) {
      stats.stopReason = StopReason::TreeExhausted;
      break;
    }
    if (stats.nodesGenerated >= settings.maxNodes) {
      stats.stopReason = StopReason::NodeLimit;
      break;
    }
    if (control.stop.stop_requested()) {
      stats.stopReason = StopReason::Cancelled;
      break;
    }
    if (halt.stop_requested() || elapsed() >= settings.maxSeconds) {
      stats.stopReason = StopReason::TimeLimit;
      break;
    }
    const int fatherId = open.top().second;
    open.pop();
    const detail::TreeNode father = tree[fatherId];
    if (father.dead) continue;

    bool hit = false;
    const std::unique_ptr<detail::Batch> batch = speculation.batchFor(father, queue, hit);
    stats.speculationHits += hit ? 1 : 0;
    // When a worker runs out of jobs, it starts on the sons of the node most likely to
    // be expanded next (Speculation::guessAhead). Not before a son of the round has
    // finished: a guess from the open list alone is mostly wrong in a chain-shaped
    // search, whose sons mostly hold; unless every son's surface set has only ever
    // failed (then at once). Not once every son has finished either: the merge comes
    // next and the calling thread starts the next round at once. As jobs finish the
    // guess may change: the waiting jobs of batches off the new path are dropped.
    const std::vector<PostureRequest>& requests = batch->requests;
    if (queue.size() > 1 && std::all_of(requests.begin(), requests.end(), [&](const PostureRequest& r) {
          return speculation.onlyFailed(r.contacts);
        })) {
      speculation.guessAhead(*batch, open, queue);
    }
    queue.wait(batch->tickets, [&] {
      if (queue.size() < 2) return;
      const auto finished = std::count_if(batch->tickets.begin(), batch->tickets.end(),
                                          [&](int t) { return queue.finished(t); });
      if (finished == 0 || finished == static_cast<long>(batch->tickets.size())) return;
      speculation.guessAhead(*batch, open, queue);
    });
    // A speculative batch was made with fewer nodes in the tree: its sons that are
    // known duplicates by now are skipped as if never generated, so the statistics do
    // not depend on the thread count either. (A removal son cannot duplicate a son of
    // its own round: their surface sets differ.)
    std::vector<char> skipped(requests.size());
    for (std::size_t k = 0; k < requests.size(); ++k) skipped[k] = tree.knownDuplicate(requests[k].contacts);
    const int skips = static_cast<int>(std::count(skipped.begin(), skipped.end(), 1));
    stats.duplicatesSkipped += batch->knownDuplicates + skips;
    stats.postureGenerations += static_cast<int>(requests.size()) - skips;

    // Merge in request order: identical for any number of threads.
    for (std::size_t k = 0; k < requests.size() && goal < 0 && !tree[fatherId].dead; ++k) {
      if (skipped[k]) continue;
      speculation.recordOutcome(requests[k].contacts, batch->sons[k].has_value());
      if (batch->refused[k]) {  // no transition posture
        if (batch->results[k].status == PostureStatus::Solved) ++stats.postureSuccesses;
        ++stats.transitionsRefused;
        continue;
      }
      if (!batch->sons[k]) continue;  // not solved, or not reachable
      ++stats.postureSuccesses;
      detail::TreeNode son = std::move(*batch->sons[k]);
      son.parent = fatherId;
      const bool duplicate = tree.isDuplicate(son.contacts, 0.0);
      if (settings.recordExploration) plan.exploration.push_back({son.q.head<3>(), !duplicate});
      if (duplicate) {
        ++stats.discardedTooClose;
        continue;
      }
      const int id = tree.add(std::move(son));
      ++stats.nodesGenerated;
      stats.bestPotential = std::min(stats.bestPotential, tree[id].potential);
      open.push({tree[id].potential, id});
      // (A repair may give the goal node another witness: the goal is tested again.)
      if (tree.reachesGoal(tree[id]) && pathMotion.pathMade(id, tree, sons, queue, stats) &&
          tree.reachesGoal(tree[id])) {
        goal = id;
      }
    }
    if (control.progress) {
      control.progress({stats.nodesGenerated, tree.size(), stats.postureGenerations, stats.bestPotential, elapsed()});
    }
  }
  stats.treeSize = tree.size();
  stats.speculativeGenerations = queue.speculativeRuns();
  stats.workerSeconds = queue.busySeconds();
  stats.seconds = elapsed();
  if (goal >= 0) {
    stats.success = true;
    stats.stopReason = StopReason::GoalReached;
    detail::extractPlan(scenario, tree, goal, pathMotion.takeTransitionsAlong(tree.pathTo(goal)),
                        pathMotion.seconds(), plan);
  } else if (control.partialOnStop) {
    detail::extractPartialPlan(scenario, tree, plan);
  }
  return plan;
}

}  // namespace stance::planner
