#pragma once
// Worker threads running posture generations of two priorities: the round's own
// (the sons of the father being expanded) and speculative ones (the sons of the node
// that will probably be expanded next). Worker 0 is the calling thread; it takes a
// speculative job only when no round job is waiting (it would otherwise idle until the
// round's last jobs finish on the other workers: a right guess is most of the next
// round's work, a wrong one delays the merge by at most one job), and a queue of one
// thread runs everything inline. A job's result must depend on the job alone (each
// worker owns its generator), so who runs it, and when, changes nothing.
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

#include "stance/planner/thread_pool.hpp"

namespace stance::planner::detail {

// Threads for a requested count: itself when positive, else every core (at least one).
int threadCount(int requested);

class JobQueue {
 public:
  using Job = std::function<void(int worker)>;

  // The threads besides the calling one are borrowed from `pool` (nullptr: the
  // process's, defaultThreadPool()). Each of them first runs `warmUp` (when given),
  // before any job, unless the queue has ended by the time it starts; it must not
  // touch what jobs write.
  explicit JobQueue(int threads, Job warmUp = nullptr, ThreadPool* pool = nullptr);
  // Pending jobs never run; running ones (and warm-ups) are waited for. Idle workers
  // return to the pool on their own, after it.
  ~JobQueue();
  JobQueue(const JobQueue&) = delete;
  JobQueue& operator=(const JobQueue&) = delete;

  int size() const { return threads_; }

  // Returns the job's ticket. Round jobs start before speculative ones. Workers never
  // take the first waiting round job while the calling thread is not running one: it
  // is expected to wait() for it and run it itself.
  int submit(Job job, bool speculative);
  // A speculative job still waiting becomes a round job (no-op once it started).
  void promote(int ticket);
  // The speculative jobs among `tickets` still waiting never run: how many there were.
  int drop(const std::vector<int>& tickets);
  // Not started yet, and not dropped.
  bool waiting(int ticket) const;
  bool finished(int ticket) const;
  // Finished, or dropped before it started: nothing will touch its data any more.
  bool settled(int ticket) const;
  // Runs round jobs on the calling thread, and speculative ones when no round job
  // waits, until every ticket has finished. `idle`
  // (the moment to submit a speculation) is called whenever a worker, this thread
  // included, finishes a round job and finds no other waiting, or another worker
  // finishes a speculative one and finds no job at all waiting, and whenever this
  // thread finds none to start: on any thread (an exception from it loses that call's
  // guess, nothing else), never two at once, outside the
  // queue's lock, and never after wait() has returned.
  void wait(const std::vector<int>& tickets, const std::function<void()>& idle);
  // Speculative jobs that ran to completion since construction.
  int speculativeRuns() const;
  // Seconds the workers spent running jobs since construction, summed over workers.
  double busySeconds() const;

 private:
  enum class State { Pending, Running, Done, Dropped };
  // The state, shared with the borrowed workers: an idle worker leaves after the
  // destructor has returned, and must not touch a destroyed mutex.
  struct Core;
  // Static: the workers reach the state through their own reference, not the queue's.
  static void run(Core& c, std::unique_lock<std::mutex>& lock, int ticket, int worker, bool roundJob);
  static void callIdle(Core& c, std::unique_lock<std::mutex>& lock, int worker);

  int threads_ = 1;  // the calling one included
  ThreadPool* pool_;
  std::shared_ptr<Core> core_;
};

}  // namespace stance::planner::detail
