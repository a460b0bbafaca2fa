#pragma once
// Worker threads running posture generations of two priorities: the round's own
// (the sons of the father being expanded) and speculative ones (the sons of the node
// that will probably be expanded next). Worker 0 is the calling thread; it runs only
// round jobs, so a speculation never delays the merge of a round, and a queue of one
// thread runs everything inline. A job's result must depend on the job alone (each
// worker owns its generator), so who runs it, and when, changes nothing.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace stance::planner::detail {

class JobQueue {
 public:
  using Job = std::function<void(int worker)>;

  explicit JobQueue(int threads);
  ~JobQueue();  // pending jobs never run; running ones are waited for
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }

  // Returns the job's ticket. Round jobs start before speculative ones.
  int submit(Job job, bool speculative);
  // A speculative job still waiting becomes a round job (no-op once it started).
  void promote(int ticket);
  // Speculative jobs still waiting never run.
  void dropSpeculative();
  bool finished(int ticket) const;
  // Finished, or dropped before it started: nothing will touch its data any more.
  bool settled(int ticket) const;
  // Runs round jobs on the calling thread until every ticket has finished. `idle`
  // is called, outside the lock, when the calling thread takes the last waiting
  // round job and whenever it finds none to start (the moments to submit a
  // speculation).
  void wait(const std::vector<int>& tickets, const std::function<void()>& idle);
  // Speculative jobs that ran to completion since construction.
  int speculativeRuns() const;

 private:
  enum class State { Pending, Running, Done, Dropped };
  void work(int worker);
  void run(std::unique_lock<std::mutex>& lock, int ticket, int worker);

  std::vector<std::thread> threads_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Job> jobs_;
  std::vector<State> states_;
  std::vector<bool> speculative_;
  std::deque<int> round_, speculation_;
  int speculativeRuns_ = 0;
  bool stopping_ = false;
};

}  // namespace stance::planner::detail
