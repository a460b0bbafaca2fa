#include "job_queue.hpp"

#include <algorithm>
#include <chrono>


namespace stance::planner::detail {

// Two condition variables: workers sleep on `work` (jobs to take, or the end), the
// calling thread on `progress` (a worker finished a job or its idle call, or left).
// A chain-shaped search, whose rounds have one job that the calling thread runs,
// then wakes no worker at all: with one condition variable for both, every job the
// calling thread finished would wake the sleeping worker for nothing, tens of
// microseconds a round against jobs of a quarter of a millisecond.
struct JobQueue::Core {
  Job warmUp;
  mutable std::mutex mutex;
  std::condition_variable work, progress;
  std::vector<Job> jobs;
  std::vector<State> states;
  std::vector<bool> speculative;
  std::deque<int> round, speculation;
  const std::function<void()>* idle = nullptr;  // wait()'s, while it runs
  int idleCalls = 0;                            // calls of idle under way
  std::mutex idleMutex;                         // one call of idle at a time
  int working = 0;      // borrowed workers that have not yet left the queue
  int busyWorkers = 0;  // of them, those inside a job or the warm-up (which use the caller's data)
  bool callerRunning = false;  // the calling thread runs a job inside wait()
  // The first waiting round job is the calling thread's, which runs it in wait(),
  // unless that thread is running one already. A worker that took it would only hand
  // it over: in a chain-shaped search (one job a round) the calling thread would then
  // wait for a generation run on another core, in another thread's cold workspace.
  // (A worker borrowed from the pool checks for work as it starts, without a wake-up:
  // on the walks it would otherwise take the second round's job almost every time.)
  bool roundJobForWorkers() const { return round.size() > (callerRunning ? 0u : 1u); }
  int speculativeRuns = 0;
  double busySeconds = 0.0;
  bool stopping = false;
};

JobQueue::JobQueue(int threads, Job warmUp, ThreadPool* pool)
    : threads_(std::max(threads, 1)), pool_(pool ? pool : &defaultThreadPool()), core_(std::make_shared<Core>()) {
  core_->warmUp = std::move(warmUp);
  core_->working = threads_ - 1;
  for (int i = 1; i < threads_; ++i) {
    pool_->run([core = core_, i] {
      std::unique_lock<std::mutex> lock(core->mutex);
      if (!core->stopping && core->warmUp) {
        ++core->busyWorkers;
        lock.unlock();
        core->warmUp(i);
        lock.lock();
        --core->busyWorkers;
        if (core->stopping) core->progress.notify_all();
      }
      for (;;) {
        core->work.wait(lock, [&] { return core->stopping || core->roundJobForWorkers() || !core->speculation.empty(); });
        if (core->stopping) break;
        const bool roundJob = core->roundJobForWorkers();
        std::deque<int>& from = roundJob ? core->round : core->speculation;
        const int ticket = from.front();
        from.pop_front();
        run(*core, lock, ticket, i, roundJob);
      }
      --core->working;
    });
  }
}

JobQueue::~JobQueue() {
  std::unique_lock<std::mutex> lock(core_->mutex);
  core_->stopping = true;
  for (int t : core_->round) core_->states[static_cast<std::size_t>(t)] = State::Dropped;
  for (int t : core_->speculation) core_->states[static_cast<std::size_t>(t)] = State::Dropped;
  core_->round.clear();
  core_->speculation.clear();
  core_->work.notify_all();
  // Only the workers inside a job or the warm-up are waited for: an idle one needs a
  // wake-up to leave, which on virtual cores can take a third of a millisecond at the
  // end of every two-thread plan, a few percent of a walk. It leaves on its own; the
  // state it still touches is shared, and the pool counts it as returning.
  core_->progress.wait(lock, [&] { return core_->busyWorkers == 0; });
  pool_->expectReturns(core_->working);
}

int JobQueue::submit(Job job, bool speculative) {
  Core& c = *core_;
  int ticket;
  bool wake;
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    ticket = static_cast<int>(c.jobs.size());
    c.jobs.push_back(std::move(job));
    c.states.push_back(State::Pending);
    c.speculative.push_back(speculative);
    (speculative ? c.speculation : c.round).push_back(ticket);
    wake = speculative || c.roundJobForWorkers();
  }
  if (wake) c.work.notify_all();
  c.progress.notify_all();  // a worker's idle call may submit while the caller waits
  return ticket;
}

void JobQueue::promote(int ticket) {
  Core& c = *core_;
  {
    std::lock_guard<std::mutex> lock(c.mutex);
    const auto waiting = std::find(c.speculation.begin(), c.speculation.end(), ticket);
    if (waiting == c.speculation.end()) return;
    c.speculation.erase(waiting);
    c.round.push_back(ticket);
    if (!c.roundJobForWorkers()) return;
  }
  c.work.notify_all();
}

int JobQueue::drop(const std::vector<int>& tickets) {
  Core& c = *core_;
  std::lock_guard<std::mutex> lock(c.mutex);
  int dropped = 0;
  for (int ticket : tickets) {
    const auto t = static_cast<std::size_t>(ticket);
    if (c.states[t] != State::Pending || !c.speculative[t]) continue;
    const auto waiting = std::find(c.speculation.begin(), c.speculation.end(), ticket);
    if (waiting == c.speculation.end()) continue;  // promoted: a round job now
    c.speculation.erase(waiting);
    c.states[t] = State::Dropped;
    c.jobs[t] = nullptr;
    ++dropped;
  }
  return dropped;
}

bool JobQueue::waiting(int ticket) const {
  std::lock_guard<std::mutex> lock(core_->mutex);
  return core_->states[static_cast<std::size_t>(ticket)] == State::Pending;
}

bool JobQueue::finished(int ticket) const {
  std::lock_guard<std::mutex> lock(core_->mutex);
  return core_->states[static_cast<std::size_t>(ticket)] == State::Done;
}

bool JobQueue::settled(int ticket) const {
  std::lock_guard<std::mutex> lock(core_->mutex);
  const State state = core_->states[static_cast<std::size_t>(ticket)];
  return state == State::Done || state == State::Dropped;
}

int JobQueue::speculativeRuns() const {
  std::lock_guard<std::mutex> lock(core_->mutex);
  return core_->speculativeRuns;
}

double JobQueue::busySeconds() const {
  std::lock_guard<std::mutex> lock(core_->mutex);
  return core_->busySeconds;
}

// Called with the lock held; runs the job without it.
void JobQueue::run(Core& c, std::unique_lock<std::mutex>& lock, int ticket, int worker, bool roundJob) {
  const auto t = static_cast<std::size_t>(ticket);
  c.states[t] = State::Running;
  Job job = std::move(c.jobs[t]);
  const bool wakeWorkers = worker == 0 && !c.round.empty();  // they are theirs now
  if (worker == 0) {
    c.callerRunning = true;
  } else {
    ++c.busyWorkers;
  }
  lock.unlock();
  if (wakeWorkers) c.work.notify_all();
  const auto start = std::chrono::steady_clock::now();
  job(worker);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  lock.lock();
  if (worker == 0) {
    c.callerRunning = false;
  } else {
    --c.busyWorkers;
  }
  c.busySeconds += seconds;
  c.states[t] = State::Done;
  c.speculativeRuns += c.speculative[t] ? 1 : 0;
  if (worker != 0) c.progress.notify_all();  // the calling thread may wait for it
  // This worker runs out of round jobs (or, away from the calling thread, which
  // calls it in wait() anyway, of any job): the moment to speculate, with every
  // result so far.
  if (c.round.empty() && (roundJob || (worker != 0 && c.speculation.empty()))) callIdle(c, lock, worker);
}

// Called with the lock held; calls the idle hook without it.
void JobQueue::callIdle(Core& c, std::unique_lock<std::mutex>& lock, int worker) {
  if (!c.idle) return;
  const std::function<void()>* idle = c.idle;
  ++c.idleCalls;
  lock.unlock();
  {
    std::lock_guard<std::mutex> one(c.idleMutex);
    try {
      (*idle)();
    } catch (...) {
      // A guess that could not be made (out of memory): the search goes on without it.
    }
  }
  lock.lock();
  --c.idleCalls;
  if (worker != 0) c.progress.notify_all();  // wait() returns only once none is under way
}

void JobQueue::wait(const std::vector<int>& tickets, const std::function<void()>& idle) {
  Core& c = *core_;
  std::unique_lock<std::mutex> lock(c.mutex);
  auto allDone = [&] {
    return std::all_of(tickets.begin(), tickets.end(),
                       [&](int t) { return c.states[static_cast<std::size_t>(t)] == State::Done; });
  };
  c.idle = idle ? &idle : nullptr;
  while (!allDone()) {
    if (!c.round.empty()) {
      const int ticket = c.round.front();
      c.round.pop_front();
      run(c, lock, ticket, 0, true);
      continue;
    }
    callIdle(c, lock, 0);
    if (!c.round.empty() || allDone()) continue;
    if (!c.speculation.empty()) {
      const int ticket = c.speculation.front();
      c.speculation.pop_front();
      run(c, lock, ticket, 0, false);
      continue;
    }
    c.progress.wait(lock, [&] { return !c.round.empty() || !c.speculation.empty() || allDone(); });
  }
  c.idle = nullptr;  // no call starts after this
  c.progress.wait(lock, [&] { return c.idleCalls == 0; });
}

}  // namespace stance::planner::detail
