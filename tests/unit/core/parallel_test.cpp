// parallel_test.cpp — the one thread pool (core/parallel.hpp).
#include "vbi/core/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace vbi {
namespace {

TEST(ParallelFor, RunsEveryTaskOnceWhateverTheWorkerCount) {
  for (int threads : {0, 1, 2, 3, 64}) {
    std::vector<std::atomic<int>> hits(1000);
    ParallelFor(1000, threads, [&](int i) { ++hits[static_cast<std::size_t>(i)]; });
    for (const auto& h : hits) ASSERT_EQ(h.load(), 1) << threads << " threads";
  }
  int calls = 0;
  ParallelFor(0, 4, [&](int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(ParallelFor, RethrowsTheFirstErrorAndStartsNoNewTask) {
  // One worker: the tasks after the failing one never start (deterministic).
  int started = 0;
  EXPECT_THROW(ParallelFor(10000, 1,
                           [&](int i) {
                             ++started;
                             if (i == 3) throw std::runtime_error("task 3");
                           }),
               std::runtime_error);
  EXPECT_EQ(started, 4);
  // Several workers: the error is rethrown once every worker has stopped (which tasks the
  // others took meanwhile depends on the scheduler, so no count is asserted).
  std::atomic<int> running{0};
  EXPECT_THROW(ParallelFor(10000, 3,
                           [&](int i) {
                             ++running;
                             if (i == 3) {
                               --running;
                               throw std::runtime_error("task 3");
                             }
                             --running;
                           }),
               std::runtime_error);
  EXPECT_EQ(running.load(), 0);  // nothing still running when it returned
}

TEST(ParallelFor, WorkerCountIsAtLeastOneAndAtMostTheTasks) {
  EXPECT_EQ(WorkerCount(8, 3), 3);
  EXPECT_EQ(WorkerCount(1, 100), 1);
  EXPECT_GE(WorkerCount(0, 100), 1);
  EXPECT_EQ(WorkerCount(4, 0), 1);
}

}  // namespace
}  // namespace vbi
