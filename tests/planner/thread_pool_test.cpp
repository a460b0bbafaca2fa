// Thread pools given to the planner: the search borrows its workers from the pool it
// is handed, and its plan does not depend on which pool that is, nor on how late the
// pool starts the workers (even never).
#include <gtest/gtest.h>

#include <atomic>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "stance/formats/scenario_file.hpp"
#include "stance/planner/contact_planner.hpp"
#include "stance/planner/motion.hpp"
#include "stance/planner/posture_batch.hpp"
#include "stance/planner/thread_pool.hpp"

namespace stance::planner {
namespace {

Scenario scenario(const std::string& name) {
  return formats::loadScenario(std::string(STANCE_SOURCE_DIR) + "/scenarios/" + name + ".yaml");
}

// Counts the tasks it is given and runs them on a pool of its own.
class CountingPool final : public ThreadPool {
 public:
  void run(std::function<void()> task) override {
    ++tasks;
    threads.run(std::move(task));
  }
  std::atomic<int> tasks{0};
  CachedThreadPool threads;
};

// Holds every task until asked, as a busy executor would: the search must go on
// with the calling thread alone.
class HoldingPool final : public ThreadPool {
 public:
  void run(std::function<void()> task) override {
    std::lock_guard lock(mutex_);
    held_.push_back(std::move(task));
  }
  // Runs the held tasks, each on a thread of its own.
  int release() {
    std::vector<std::function<void()>> tasks;
    {
      std::lock_guard lock(mutex_);
      tasks.swap(held_);
    }
    std::vector<std::jthread> threads;
    for (auto& task : tasks) threads.emplace_back(std::move(task));
    return static_cast<int>(tasks.size());
  }

 private:
  std::mutex mutex_;
  std::vector<std::function<void()>> held_;
};

void expectTheSameMotion(const Motion& a, const Motion& b) {
  ASSERT_EQ(a.transitions.size(), b.transitions.size());
  for (std::size_t i = 0; i < a.transitions.size(); ++i) {
    ASSERT_EQ(a.transitions[i].samples.size(), b.transitions[i].samples.size()) << "transition " << i;
    for (std::size_t k = 0; k < a.transitions[i].samples.size(); ++k) {
      EXPECT_EQ(a.transitions[i].samples[k].q, b.transitions[i].samples[k].q) << "transition " << i << "/" << k;
    }
  }
}

void expectTheSamePlan(const Plan& a, const Plan& b) {
  ASSERT_TRUE(a.statistics.success);
  ASSERT_TRUE(b.statistics.success);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  EXPECT_EQ(a.statistics.postureGenerations, b.statistics.postureGenerations);
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ((a.nodes[i].q - b.nodes[i].q).cwiseAbs().maxCoeff(), 0.0) << "node " << i;
  }
  expectTheSameMotion(a.motion, b.motion);
}

// The stairs planned on `threads` threads, by the default pool and by `pool`: the same plan.
void expectTheSamePlanOn(ThreadPool& pool, int threads) {
  Scenario s = scenario("stairs");
  s.planner.threads = threads;
  const Plan byDefault = planContacts(s);
  PlanControl control;
  control.pool = &pool;
  expectTheSamePlan(byDefault, planContacts(s, control));
}

TEST(ThreadPool, ASearchBorrowsItsWorkersFromThePoolItIsGiven) {
  CountingPool pool;
  expectTheSamePlanOn(pool, 3);
  EXPECT_EQ(pool.tasks.load(), 2);  // threads - 1: the calling thread is the third
  EXPECT_GE(pool.threads.threadCount(), 1);
}

TEST(ThreadPool, APoolThatNeverStartsTheWorkersGivesTheSamePlan) {
  HoldingPool pool;
  expectTheSamePlanOn(pool, 2);
  // Started after the search has ended, the workers leave at once.
  EXPECT_EQ(pool.release(), 1);
}

TEST(ThreadPool, MotionAndPostureBatchesUseThePoolTheyAreGiven) {
  const Scenario s = scenario("stairs");
  const Plan plan = planContacts(s);
  ASSERT_TRUE(plan.statistics.success);
  MotionSettings settings;
  settings.threads = 2;
  CountingPool pool;
  const Motion own = planMotion(s, plan, settings, {}, &pool);
  const Motion byDefault = planMotion(s, plan, settings);
  EXPECT_EQ(pool.tasks.load(), 1);
  EXPECT_TRUE(own.complete);
  expectTheSameMotion(own, byDefault);

  std::vector<PostureRequest> requests(3);
  for (PostureRequest& r : requests) {
    r.contacts = s.startContacts;
    r.start = s.startPosture;
  }
  const std::vector<PostureResult> results = generatePostures(s.scene, s.posture, requests, 2, &pool);
  EXPECT_EQ(pool.tasks.load(), 2);
  for (const PostureResult& r : results) EXPECT_EQ(r.status, PostureStatus::Solved);
}

TEST(ThreadPool, AnOwnCachedPoolKeepsItsThreadsForTheNextSearch) {
  Scenario s = scenario("default");
  s.planner.threads = 2;
  CachedThreadPool pool;
  PlanControl control;
  control.pool = &pool;
  ASSERT_TRUE(planContacts(s, control).statistics.success);
  const int threads = pool.threadCount();
  EXPECT_EQ(threads, 1);
  for (int k = 0; k < 5; ++k) ASSERT_TRUE(planContacts(s, control).statistics.success);
  EXPECT_EQ(pool.threadCount(), threads);
}

}  // namespace
}  // namespace stance::planner
