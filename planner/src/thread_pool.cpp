#include "stance/planner/thread_pool.hpp"

#include <algorithm>

#include "job_queue.hpp"

namespace stance::planner {

ThreadPool& defaultThreadPool() {
  static CachedThreadPool pool;
  return pool;
}

CachedThreadPool::~CachedThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) t.join();
}

void CachedThreadPool::run(std::function<void()> task) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    tasks_.push_back(std::move(task));
    // Every waiting task gets a thread of its own: a run's workers last until it
    // ends, so a task must never wait for another to end.
    // A thread just started counts as idle: it will take a task as soon as it runs.
    if (static_cast<int>(tasks_.size()) > idle_ + starting_ + returning_) {
      ++starting_;
      threads_.emplace_back([this] { loop(); });
    }
  }
  changed_.notify_one();
}

void CachedThreadPool::expectReturns(int n) {
  std::lock_guard<std::mutex> lock(mutex_);
  returning_ += n;
}

int CachedThreadPool::threadCount() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(threads_.size());
}

void CachedThreadPool::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  --starting_;
  for (;;) {
    ++idle_;
    changed_.wait(lock, [&] { return stopping_ || !tasks_.empty(); });
    --idle_;
    if (tasks_.empty()) return;  // stopping, nothing left
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    lock.unlock();
    task();
    lock.lock();
    // Any task's end counts against the announced returns: a thread that ended before
    // its return was announced makes the count run low, which at worst starts a thread.
    if (returning_ > 0) --returning_;
  }
}

namespace detail {

int threadCount(int requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace detail

}  // namespace stance::planner
