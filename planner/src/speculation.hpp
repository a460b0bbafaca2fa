#pragma once
// Speculation: with more than one thread, the sons of the node most likely to be
// expanded next are generated while the current round finishes. The search is
// played on as if every job still running failed, through the batches already
// finished, up to the first father whose sons have jobs not yet started, or none
// yet (guessAhead). A right guess is most of the next round's work done; a wrong
// one's waiting jobs are dropped. The merge of a round never looks at speculative
// results other than through the batch the round takes over, so the plan does not
// depend on the thread count.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <queue>
#include <utility>
#include <vector>

#include "job_queue.hpp"
#include "search_tree.hpp"
#include "son_generation.hpp"

namespace stance::planner::detail {

// (potential, id): the smallest first, ties by id.
using OpenList = std::priority_queue<std::pair<double, int>, std::vector<std::pair<double, int>>,
                                     std::greater<std::pair<double, int>>>;

class Speculation {
 public:
  // The batches it keeps outlive any queue that runs their jobs: declare it before
  // the queue (a speculative job still running when the search ends writes into its
  // batch until the queue's destructor joins it).
  Speculation(const Scenario& scenario, SearchTree& tree, SonGeneration& sons);

  // The batch of `father`'s sons: the speculative one when there is one (its jobs
  // promoted to the round's, `hit` set), else a new one. A miss means the guessed
  // path was wrong from its start: its jobs not yet started go; batches already
  // finished stay, in case their father comes up later. The oldest guesses beyond
  // those kept go too.
  std::unique_ptr<Batch> batchFor(const TreeNode& father, JobQueue& queue, bool& hit);
  // Starts the guessed path's next batch from the state of `round` and the open list;
  // drops the waiting jobs of the batches off that path. Called while the round runs.
  void guessAhead(const Batch& round, const OpenList& open, JobQueue& queue);

  // How the generations of each surface set ended so far: on the stairs one sole
  // alone on a tread fails from father after father, each a round of one 3 ms job.
  void recordOutcome(const ContactSet& contacts, bool solved);
  // Every generation of this surface set so far failed.
  bool onlyFailed(const ContactSet& contacts);

 private:
  // The batches on the guessed path; it ends at the first one with jobs not yet
  // started, which it starts when its father has none, or at the goal.
  std::vector<const Batch*> guessPath(const Batch& round, OpenList open, JobQueue& queue);
  // Drops the jobs not yet started of the kept batches `which` selects; those that
  // had one become abandoned.
  void abandonWaiting(const std::function<bool(const Batch*)>& which, JobQueue& queue);
  std::vector<std::unique_ptr<Batch>>::iterator find(const TreeNode& father);

  const Scenario& scenario_;
  SearchTree& tree_;
  SonGeneration& sons_;
  // Speculative batches: those of the guessed path, and finished ones kept in case
  // their father is expanded later. A batch with a dropped job is abandoned instead,
  // kept until none of its jobs can run.
  std::vector<std::unique_ptr<Batch>> ahead_, abandoned_;
  std::map<std::vector<std::uint64_t>, std::pair<int, int>> outcomes_;  // (solved, failed)
  std::vector<std::uint64_t> key_;
};

}  // namespace stance::planner::detail
