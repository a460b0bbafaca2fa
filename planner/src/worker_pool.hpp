#pragma once
// A fixed pool of worker threads running index-parallel loops: run(n, f) calls
// f(i, worker) for i in [0, n) and returns when all are done. Worker 0 is the
// calling thread, so a pool of one thread runs everything inline.
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace stance::planner::detail {

class WorkerPool {
 public:
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int size() const { return static_cast<int>(threads_.size()) + 1; }
  void run(int count, const std::function<void(int index, int worker)>& task);

 private:
  void work(int worker);
  void drain(int worker);

  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int, int)>* task_ = nullptr;
  int count_ = 0, next_ = 0, finished_ = 0, generation_ = 0;
  bool stopping_ = false;
};

}  // namespace stance::planner::detail
