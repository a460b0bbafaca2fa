#pragma once
/// @file
/// Where the planner's worker threads come from. A search, a motion or a batch of
/// posture generations run with n threads (PlannerSettings::threads) hands n - 1 tasks
/// to a ThreadPool; each task is one worker of that run and returns when the run ends.
/// By default they go to the process's pool (defaultThreadPool); an application that
/// owns its threads (real-time priorities, CPU affinity, its own executor, a pool it
/// destroys when it wants) passes its own through PlanControl::pool or the `pool`
/// argument of planMotion and generatePostures.
///
/// The thread that calls the planner does the run's work itself whenever no worker is
/// free, so a pool may start the tasks late, or run fewer of them at once than asked:
/// the run is only slower, and its result is the same (it never depends on which
/// thread ran what). A pool must not run a task inline on the calling thread, since a
/// task blocks until its run ends.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace stance::planner {

class ThreadPool {
 public:
  virtual ~ThreadPool() = default;
  /// Runs `task` on another thread, now or later; returns at once.
  virtual void run(std::function<void()> task) = 0;
  /// A hint: `n` tasks are ending and their threads will be free soon.
  virtual void expectReturns(int n) { (void)n; }
};

/// A pool that starts a thread whenever no idle one can take a task, and keeps its
/// threads, waiting on a condition variable, until it is destroyed. Reusing threads
/// matters: a new thread's first posture generation costs several times a warm one
/// (its malloc arena is faulted in page by page), and a short walk plans in about
/// 10 ms, so starting the workers for every plan would make two threads slower than one.
class CachedThreadPool final : public ThreadPool {
 public:
  CachedThreadPool() = default;
  /// Waits for the tasks under way (destroy it after the runs that use it have
  /// returned); its threads end.
  ~CachedThreadPool() override;
  CachedThreadPool(const CachedThreadPool&) = delete;
  CachedThreadPool& operator=(const CachedThreadPool&) = delete;

  void run(std::function<void()> task) override;
  void expectReturns(int n) override;
  /// Threads started so far.
  int threadCount() const;

 private:
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  int idle_ = 0;       ///< waiting for a task
  int starting_ = 0;   ///< started, not yet waiting
  int returning_ = 0;  ///< announced by expectReturns, not yet back (a lower bound)
  bool stopping_ = false;
};

/// The process's pool, a CachedThreadPool made on first use and kept until exit.
ThreadPool& defaultThreadPool();

}  // namespace stance::planner
