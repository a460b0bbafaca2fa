// The planner's job queue: round jobs before speculative ones, promotion, dropping,
// the calling thread guessing only when no round job waits, every job run exactly once.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <latch>
#include <thread>
#include <vector>

#include "../../planner/src/job_queue.hpp"
#include "stance/planner/thread_pool.hpp"

namespace stance::planner::detail {
namespace {

TEST(JobQueue, OneThreadRunsRoundJobsInlineAndNeverASpeculation) {
  JobQueue queue(1);
  std::vector<int> order;
  const int speculative = queue.submit([&](int) { order.push_back(99); }, true);
  std::vector<int> tickets;
  for (int i = 0; i < 3; ++i) tickets.push_back(queue.submit([&order, i](int worker) {
    EXPECT_EQ(worker, 0);
    order.push_back(i);
  }, false));
  int idleCalls = 0;
  queue.wait(tickets, [&] { ++idleCalls; });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
  EXPECT_FALSE(queue.finished(speculative));
  EXPECT_GE(idleCalls, 1);  // after the last round job
  queue.promote(speculative);
  queue.wait({speculative}, nullptr);
  EXPECT_EQ(order.back(), 99);
  EXPECT_EQ(queue.speculativeRuns(), 1);  // counted as speculative though promoted late
}

TEST(JobQueue, DroppedSpeculationsNeverRunAndAreSettled) {
  JobQueue queue(1);
  bool ran = false;
  const int t = queue.submit([&](int) { ran = true; }, true);
  EXPECT_FALSE(queue.settled(t));
  EXPECT_EQ(queue.drop({t}), 1);
  EXPECT_TRUE(queue.settled(t));
  EXPECT_FALSE(queue.finished(t));
  queue.promote(t);  // too late: stays dropped
  EXPECT_TRUE(queue.settled(t));
  EXPECT_FALSE(ran);
}

// The planner drops the guesses off its guessed path one batch at a time.
TEST(JobQueue, DroppingSomeSpeculationsLeavesTheOthers) {
  JobQueue queue(1);
  std::vector<int> ran;
  const int a = queue.submit([&](int) { ran.push_back(0); }, true);
  const int b = queue.submit([&](int) { ran.push_back(1); }, true);
  const int c = queue.submit([&](int) { ran.push_back(2); }, true);
  const int d = queue.submit([&](int) { ran.push_back(3); }, true);
  EXPECT_TRUE(queue.waiting(a));
  EXPECT_EQ(queue.drop({a, c}), 2);
  EXPECT_EQ(queue.drop({a}), 0);  // dropped already
  EXPECT_FALSE(queue.waiting(a));
  EXPECT_TRUE(queue.settled(a));
  EXPECT_TRUE(queue.settled(c));
  queue.promote(d);
  EXPECT_TRUE(queue.waiting(d));     // a round job now, not started
  EXPECT_EQ(queue.drop({d}), 0);     // and not droppable
  // Waiting for b walks the speculations left, in order: b; d ran first as a round job.
  queue.wait({b}, nullptr);
  EXPECT_FALSE(queue.waiting(b));
  EXPECT_EQ(queue.drop({b, d}), 0);  // finished: nothing to drop
  EXPECT_TRUE(queue.finished(b));
  EXPECT_TRUE(queue.finished(d));
  EXPECT_FALSE(queue.finished(a));
  EXPECT_EQ(ran, (std::vector<int>{3, 1}));
}

// A worker that finishes a speculative job and finds nothing waiting calls the hook
// (the planner then guesses a step further), while the calling thread is busy.
TEST(JobQueue, AWorkerOutOfSpeculationsCallsIdle) {
  JobQueue queue(2);
  const auto deadline = [] { return std::chrono::steady_clock::now() + std::chrono::seconds(20); };
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> roundStarted{false}, calledOffCaller{false};
  // The round job is the calling thread's; it ends once a worker has called the hook.
  const int round = queue.submit([&](int) {
    roundStarted = true;
    for (const auto end = deadline(); !calledOffCaller && std::chrono::steady_clock::now() < end;)
      std::this_thread::yield();
  }, false);
  // The speculation is the worker's, and ends once the hook is in place (inside wait()).
  const int guess = queue.submit([&](int worker) {
    EXPECT_NE(worker, 0);
    for (const auto end = deadline(); !roundStarted && std::chrono::steady_clock::now() < end;)
      std::this_thread::yield();
  }, true);
  queue.wait({round}, [&] {
    if (std::this_thread::get_id() != caller) calledOffCaller = true;
  });
  EXPECT_TRUE(calledOffCaller.load());
  EXPECT_TRUE(queue.finished(guess));
}

TEST(JobQueue, TwoThreadsRunEveryJobOnceAndTheCallerGuessesOnlyWhenNoRoundJobWaits) {
  JobQueue queue(2);
  constexpr int kJobs = 200;
  std::vector<std::atomic<int>> runs(kJobs);
  std::atomic<int> roundStarted{0}, guessesOnCallerEarly{0}, guessesOnCaller{0};
  std::atomic<bool> firstWait{true};
  std::vector<int> round, speculative;
  for (int i = 0; i < kJobs; ++i) {
    const bool guess = i % 3 == 0;
    const int t = queue.submit([&, i, guess](int worker) {
      runs[i].fetch_add(1);
      if (!guess) roundStarted.fetch_add(1);
      if (guess && worker == 0) {
        guessesOnCaller.fetch_add(1);
        // During the first wait every round job is submitted: a guess on the caller
        // means none was still waiting (the other worker may have taken the last one
        // and not yet counted it).
        if (firstWait.load() && roundStarted.load() < kJobs - (kJobs + 2) / 3 - 1) guessesOnCallerEarly.fetch_add(1);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(50));
    }, guess);
    (guess ? speculative : round).push_back(t);
  }
  queue.wait(round, nullptr);
  firstWait = false;
  // Half of the guesses were right: they become round jobs; the rest are dropped.
  std::vector<int> promoted;
  for (std::size_t k = 0; k < speculative.size(); k += 2) {
    queue.promote(speculative[k]);
    promoted.push_back(speculative[k]);
  }
  queue.wait(promoted, nullptr);
  queue.drop(speculative);
  for (int i = 0; i < kJobs; ++i) {
    if (i % 3 != 0) EXPECT_EQ(runs[i].load(), 1) << i;
    else EXPECT_LE(runs[i].load(), 1) << i;
  }
  for (int t : promoted) EXPECT_TRUE(queue.finished(t));
  // A guess already running when dropped finishes; none stays pending for ever.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  auto allSettled = [&] {
    for (int t : speculative)
      if (!queue.settled(t)) return false;
    return true;
  };
  while (!allSettled() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(allSettled());
  for (std::size_t k = 0; k < speculative.size(); ++k) {
    const int i = 3 * static_cast<int>(k);
    EXPECT_EQ(runs[i].load(), queue.finished(speculative[k]) ? 1 : 0) << i;
  }
  EXPECT_EQ(guessesOnCallerEarly.load(), 0);
  std::printf("guesses run on the calling thread: %d\n", guessesOnCaller.load());
  EXPECT_GT(queue.busySeconds(), 0.0);
}

// A chain-shaped search has one job a round; handing it to a worker would make the
// calling thread wait for it. A borrowed worker checks for work as it starts, without
// a wake-up, so the job waits long enough here for a worker to see it.
TEST(JobQueue, ALoneRoundJobIsTheCallingThreadsAndASecondOneAWorkers) {
  JobQueue queue(2);
  for (int round = 0; round < 3; ++round) {
    std::atomic<int> ranOn{-1};
    const int t = queue.submit([&](int worker) { ranOn = worker; }, false);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_FALSE(queue.finished(t));
    queue.wait({t}, nullptr);
    EXPECT_EQ(ranOn.load(), 0);
  }
  // Two jobs: the calling thread runs one and waits for the other, so the worker,
  // which is the only one able to run it, must be given it.
  std::atomic<int> onWorker{0};
  std::vector<int> tickets;
  for (int i = 0; i < 2; ++i) {
    tickets.push_back(queue.submit([&](int worker) {
      if (worker != 0) ++onWorker;
      const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
      while (std::chrono::steady_clock::now() < until) {
      }
    }, false));
  }
  queue.wait(tickets, nullptr);
  EXPECT_EQ(onWorker.load(), 1);
}

// The idle hook: called by the worker that finishes a round job while none waits
// (here the other thread, while the calling thread still runs its job), one call at
// a time, none after wait() returns; a speculation it submits runs on that worker.
// (A lone round job wakes no worker, hence two.)
TEST(JobQueue, IdleIsCalledByTheWorkerThatRunsOutOfRoundJobs) {
  JobQueue queue(2);
  const auto deadline = [] { return std::chrono::steady_clock::now() + std::chrono::seconds(20); };
  for (int trial = 0; trial < 5; ++trial) {
    std::atomic<bool> callerStarted{false}, calledOffCaller{false}, returned{false};
    std::atomic<int> inside{0}, overlaps{0}, lateCalls{0};
    const std::thread::id caller = std::this_thread::get_id();
    // Two round jobs: the second wakes the worker, so the calling thread (in wait())
    // and the worker take one each. The worker's ends once the caller's has started;
    // the caller's ends once the worker has called the hook.
    auto job = [&](int worker) {
      if (worker == 0) {
        callerStarted = true;
        for (const auto end = deadline(); !calledOffCaller && std::chrono::steady_clock::now() < end;)
          std::this_thread::yield();
      } else {
        for (const auto end = deadline(); !callerStarted && std::chrono::steady_clock::now() < end;)
          std::this_thread::yield();
      }
    };
    const int a = queue.submit(job, false);
    const int b = queue.submit(job, false);
    int speculation = -1;
    queue.wait({a, b}, [&] {
      if (returned) lateCalls.fetch_add(1);
      if (inside.fetch_add(1) != 0) overlaps.fetch_add(1);
      if (speculation < 0) speculation = queue.submit([](int worker) { EXPECT_NE(worker, 0); }, true);
      std::this_thread::sleep_for(std::chrono::microseconds(100));
      inside.fetch_sub(1);
      if (std::this_thread::get_id() != caller) calledOffCaller = true;
    });
    returned = true;
    EXPECT_TRUE(calledOffCaller.load());
    EXPECT_EQ(overlaps.load(), 0);
    EXPECT_EQ(lateCalls.load(), 0);
    ASSERT_GE(speculation, 0);
    for (const auto end = deadline(); !queue.finished(speculation) && std::chrono::steady_clock::now() < end;)
      std::this_thread::yield();
    EXPECT_TRUE(queue.finished(speculation));
  }
}

// A queue borrows its workers from a pool: one queue after another
// reuses the same threads (warm ones), two alive at once get a thread each, and a
// worker runs the warm-up before any job (it skips it when the queue has already
// ended by the time it starts).
TEST(CachedThreadPool, QueuesReuseItsThreadsAndRunTheWarmUpFirst) {
  CachedThreadPool pool;
  std::atomic<int> warmUps{0}, workerJobs{0}, jobsBeforeTheWarmUp{0};
  // `together`: both queues exist at once before either submits (on a loaded host a
  // thread may otherwise start only after the other's queue has ended).
  auto runOneQueue = [&](std::latch* together) {
    std::atomic<bool> warmed{false};
    JobQueue queue(
        2,
        [&](int worker) {
          EXPECT_EQ(worker, 1);
          std::this_thread::sleep_for(std::chrono::microseconds(300));
          warmed = true;
          warmUps.fetch_add(1);
        },
        &pool);
    if (together) together->arrive_and_wait();
    std::atomic<int> ran{0};
    std::vector<int> tickets;
    for (int i = 0; i < 8; ++i) tickets.push_back(queue.submit([&](int worker) {
      ran.fetch_add(1);
      if (worker != 0) {
        workerJobs.fetch_add(1);
        if (!warmed) jobsBeforeTheWarmUp.fetch_add(1);
      }
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }, false));
    queue.wait(tickets, nullptr);
    EXPECT_EQ(ran.load(), 8);
  };
  runOneQueue(nullptr);
  const int threads = pool.threadCount();
  EXPECT_GE(threads, 1);
  // A queue's end does not wait for its idle worker to leave, so that worker may not
  // be back among the idle when the next queue asks: the pool counts it as returning
  // and starts no thread.
  for (int k = 0; k < 20; ++k) runOneQueue(nullptr);
  EXPECT_EQ(pool.threadCount(), threads);
  EXPECT_LE(warmUps.load(), 21);
  // Queues that end at once, before their worker has started or warmed up.
  for (int k = 0; k < 50; ++k) JobQueue queue(2, [&](int) { warmUps.fetch_add(1); }, &pool);
  EXPECT_EQ(pool.threadCount(), threads);
  // Two queues at once, each from its own thread.
  std::latch together(2);
  std::thread other(runOneQueue, &together);
  runOneQueue(&together);
  other.join();
  EXPECT_LE(warmUps.load(), 73);
  EXPECT_GE(pool.threadCount(), 2);
  EXPECT_EQ(jobsBeforeTheWarmUp.load(), 0);
  std::printf("warm-ups %d of 73 queues, jobs on workers %d\n", warmUps.load(), workerJobs.load());
  EXPECT_GT(warmUps.load(), 0);  // 1.6 ms of jobs a queue: workers do get going
}

}  // namespace
}  // namespace stance::planner::detail
