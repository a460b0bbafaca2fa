#include "speculation.hpp"

#include <algorithm>

namespace stance::planner::detail {

namespace {

// How many fathers ahead of the round a guess may go.
constexpr std::size_t kGuessDepth = 16;
// How many speculative batches are kept, finished ones included.
constexpr std::size_t kKeptGuesses = 64;

}  // namespace

Speculation::Speculation(const Scenario& scenario, SearchTree& tree, SonGeneration& sons)
    : scenario_(scenario), tree_(tree), sons_(sons) {}

std::vector<std::unique_ptr<Batch>>::iterator Speculation::find(const TreeNode& father) {
  return std::find_if(ahead_.begin(), ahead_.end(),
                      [&](const std::unique_ptr<Batch>& b) { return sameNode(b->father, father); });
}

std::unique_ptr<Batch> Speculation::batchFor(const TreeNode& father, JobQueue& queue, bool& hit) {
  std::unique_ptr<Batch> batch;
  const auto known = find(father);
  hit = known != ahead_.end();
  if (hit) {
    batch = std::move(*known);  // started while an earlier round finished
    ahead_.erase(known);
    for (int ticket : batch->tickets) queue.promote(ticket);
  } else {
    abandonWaiting([](const Batch*) { return true; }, queue);
    batch = sons_.startBatch(father, false, tree_, queue);
  }
  while (ahead_.size() > kKeptGuesses) {  // the oldest guesses go
    queue.drop(ahead_.front()->tickets);
    abandoned_.push_back(std::move(ahead_.front()));
    ahead_.erase(ahead_.begin());
  }
  // A missed speculation's storage goes once no job of it can still run.
  abandoned_.erase(std::remove_if(abandoned_.begin(), abandoned_.end(),
                                  [&](const std::unique_ptr<Batch>& b) {
                                    return std::all_of(b->tickets.begin(), b->tickets.end(),
                                                       [&](int t) { return queue.settled(t); });
                                  }),
                   abandoned_.end());
  return batch;
}

// The round's finished sons are merged by the merge's own rules (in the open list,
// not duplicates of the tree or of each other), then the best open node expanded,
// through the speculative batches already finished.
std::vector<const Batch*> Speculation::guessPath(const Batch& round, OpenList open, JobQueue& queue) {
  std::vector<const TreeNode*> guessed;  // nodes beyond the tree: ids tree.size() + i
  auto duplicate = [&](const ContactSet& contacts, double slack) {
    return tree_.isDuplicate(contacts, slack) || std::any_of(guessed.begin(), guessed.end(), [&](const TreeNode* n) {
             return tooClose(n->contacts, contacts, scenario_.planner.minNodeDistance, slack);
           });
  };
  const double skipSlack = scenario_.posture.checkTolerance;  // as SearchTree::knownDuplicate
  auto merge = [&](const Batch& b) {  // true at the goal
    for (std::size_t k = 0; k < b.requests.size(); ++k) {
      if (!queue.finished(b.tickets[k]) || !b.sons[k]) continue;
      const ContactSet& contacts = b.requests[k].contacts;
      if (allFixed(contacts) && duplicate(contacts, skipSlack)) continue;  // skipped
      const TreeNode& son = *b.sons[k];
      if (duplicate(son.contacts, 0.0)) continue;
      guessed.push_back(&son);
      open.push({son.potential, static_cast<int>(tree_.size() + guessed.size() - 1)});
      if (tree_.reachesGoal(son)) return true;
    }
    return false;
  };
  std::vector<const Batch*> path;
  if (merge(round)) return path;
  while (!open.empty() && path.size() < kGuessDepth) {
    const int id = open.top().second;
    open.pop();
    if (id < tree_.size() && tree_[id].dead) continue;
    const TreeNode& father = id < tree_.size() ? tree_[id] : *guessed[static_cast<std::size_t>(id - tree_.size())];
    const auto known = find(father);
    if (known == ahead_.end()) {
      ahead_.push_back(sons_.startBatch(father, true, tree_, queue));
      path.push_back(ahead_.back().get());
      break;
    }
    const Batch& b = **known;
    path.push_back(&b);
    if (std::any_of(b.tickets.begin(), b.tickets.end(), [&](int t) { return queue.waiting(t); })) break;
    if (merge(b)) break;
  }
  return path;
}

void Speculation::abandonWaiting(const std::function<bool(const Batch*)>& which, JobQueue& queue) {
  for (auto it = ahead_.begin(); it != ahead_.end();) {
    if (which(it->get()) && queue.drop((*it)->tickets) > 0) {
      abandoned_.push_back(std::move(*it));
      it = ahead_.erase(it);
    } else {
      ++it;
    }
  }
}

void Speculation::guessAhead(const Batch& round, const OpenList& open, JobQueue& queue) {
  const std::vector<const Batch*> path = guessPath(round, open, queue);
  abandonWaiting([&](const Batch* b) { return std::find(path.begin(), path.end(), b) == path.end(); }, queue);
}

void Speculation::recordOutcome(const ContactSet& contacts, bool solved) {
  surfaceSetKey(contacts, key_);
  std::pair<int, int>& o = outcomes_[key_];
  ++(solved ? o.first : o.second);
}

bool Speculation::onlyFailed(const ContactSet& contacts) {
  surfaceSetKey(contacts, key_);
  const auto it = outcomes_.find(key_);
  return it != outcomes_.end() && it->second.first == 0;
}

}  // namespace stance::planner::detail
