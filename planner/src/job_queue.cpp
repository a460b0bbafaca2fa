#include "job_queue.hpp"

#include <algorithm>
#include <chrono>

#include "worker_pool.hpp"

namespace stance::planner::detail {

JobQueue::JobQueue(int threads, Job warmUp) : warmUp_(std::move(warmUp)), threads_(std::max(threads, 1)) {
  working_ = threads_ - 1;
  for (int i = 1; i < threads_; ++i) WorkerPool::instance().run([this, i] {
    if (warmUp_) warmUp_(i);
    work(i);
  });
}

JobQueue::~JobQueue() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    for (int t : round_) states_[static_cast<std::size_t>(t)] = State::Dropped;
    for (int t : speculation_) states_[static_cast<std::size_t>(t)] = State::Dropped;
    round_.clear();
    speculation_.clear();
  }
  changed_.notify_all();
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return working_ == 0; });
}

int JobQueue::submit(Job job, bool speculative) {
  int ticket;
  bool wake;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ticket = static_cast<int>(jobs_.size());
    jobs_.push_back(std::move(job));
    states_.push_back(State::Pending);
    speculative_.push_back(speculative);
    (speculative ? speculation_ : round_).push_back(ticket);
    // The first waiting round job is the calling thread's, which runs it in wait():
    // waking a worker for it would only hand it over (a chain-shaped search has one
    // job a round, and each hand-over costs two wake-ups).
    wake = speculative || round_.size() > 1;
  }
  if (wake) changed_.notify_all();
  return ticket;
}

void JobQueue::promote(int ticket) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto waiting = std::find(speculation_.begin(), speculation_.end(), ticket);
    if (waiting == speculation_.end()) return;
    speculation_.erase(waiting);
    round_.push_back(ticket);
  }
  changed_.notify_all();
}

void JobQueue::dropSpeculative() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (int t : speculation_) {
    states_[static_cast<std::size_t>(t)] = State::Dropped;
    jobs_[static_cast<std::size_t>(t)] = nullptr;
  }
  speculation_.clear();
}

bool JobQueue::finished(int ticket) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return states_[static_cast<std::size_t>(ticket)] == State::Done;
}

bool JobQueue::settled(int ticket) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const State state = states_[static_cast<std::size_t>(ticket)];
  return state == State::Done || state == State::Dropped;
}

int JobQueue::speculativeRuns() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return speculativeRuns_;
}

double JobQueue::busySeconds() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busySeconds_;
}

// Called with the lock held; runs the job without it.
void JobQueue::run(std::unique_lock<std::mutex>& lock, int ticket, int worker, bool roundJob) {
  const auto t = static_cast<std::size_t>(ticket);
  states_[t] = State::Running;
  Job job = std::move(jobs_[t]);
  lock.unlock();
  const auto start = std::chrono::steady_clock::now();
  job(worker);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  lock.lock();
  busySeconds_ += seconds;
  states_[t] = State::Done;
  speculativeRuns_ += speculative_[t] ? 1 : 0;
  changed_.notify_all();
  // This worker runs out of round jobs: the moment to speculate, with every result
  // of the round so far.
  if (roundJob && round_.empty()) callIdle(lock);
}

// Called with the lock held; calls idle_ without it.
void JobQueue::callIdle(std::unique_lock<std::mutex>& lock) {
  if (!idle_) return;
  const std::function<void()>* idle = idle_;
  ++idleCalls_;
  lock.unlock();
  {
    std::lock_guard<std::mutex> one(idleMutex_);
    (*idle)();
  }
  lock.lock();
  --idleCalls_;
  changed_.notify_all();
}

void JobQueue::work(int worker) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !round_.empty() || !speculation_.empty(); });
    if (stopping_) {
      --working_;
      changed_.notify_all();  // the destructor waits for the last one
      return;
    }
    const bool roundJob = !round_.empty();
    std::deque<int>& from = roundJob ? round_ : speculation_;
    const int ticket = from.front();
    from.pop_front();
    run(lock, ticket, worker, roundJob);
  }
}

void JobQueue::wait(const std::vector<int>& tickets, const std::function<void()>& idle) {
  std::unique_lock<std::mutex> lock(mutex_);
  auto allDone = [&] {
    return std::all_of(tickets.begin(), tickets.end(),
                       [&](int t) { return states_[static_cast<std::size_t>(t)] == State::Done; });
  };
  idle_ = idle ? &idle : nullptr;
  while (!allDone()) {
    if (!round_.empty()) {
      const int ticket = round_.front();
      round_.pop_front();
      run(lock, ticket, 0, true);
      continue;
    }
    callIdle(lock);
    if (!round_.empty() || allDone()) continue;
    if (!speculation_.empty()) {
      const int ticket = speculation_.front();
      speculation_.pop_front();
      run(lock, ticket, 0, false);
      continue;
    }
    changed_.wait(lock, [&] { return !round_.empty() || !speculation_.empty() || allDone(); });
  }
  idle_ = nullptr;  // no call starts after this
  changed_.wait(lock, [&] { return idleCalls_ == 0; });
}

}  // namespace stance::planner::detail
