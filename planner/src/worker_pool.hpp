#pragma once
// Threads kept for the life of the process and lent to the planner's job queues. A new
// thread's first posture generation costs several times a warm one (its malloc arena
// is faulted in page by page: about 2.5 ms against 0.2-0.5 on this host), and a plan of
// a short walk takes about 10 ms: starting the workers for every plan made two threads
// slower than one there. An idle pooled thread waits on a condition variable.
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace stance::planner::detail {

// Threads for a requested count: itself when positive, else every core (at least one).
int threadCount(int requested);

class WorkerPool {
 public:
  static WorkerPool& instance();

  WorkerPool() = default;
  ~WorkerPool();  // waits for the tasks under way; the threads end
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Runs `task` on a pooled thread, a new one when none is idle; returns at once.
  void run(std::function<void()> task);
  int threadCount() const;
  // `n` threads are finishing their tasks and will be idle soon: run() hands them new
  // tasks instead of starting threads (a new thread's first generation is slow).
  void expectReturns(int n);

 private:
  void loop();

  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  int idle_ = 0;      // waiting for a task
  int starting_ = 0;  // started, not yet waiting
  int returning_ = 0;  // announced by expectReturns, not yet back (a lower bound)
  bool stopping_ = false;
};

}  // namespace stance::planner::detail
