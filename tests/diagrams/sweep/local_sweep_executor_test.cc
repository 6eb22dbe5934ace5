#include "diagrams/sweep/local_sweep_executor.h"

#include <atomic>
#include <set>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

namespace iac {
namespace {

SweepRow RowOf(int index) {
  SweepRow row;
  row.index = index;
  row.line = std::to_string(index);
  return row;
}

TEST(LocalSweepExecutorTest, RunsEveryPendingIndexOnceAndHandsRowsOverOneAtATime) {
  std::vector<int> pending;
  for (int i = 0; i < 40; i += 2) pending.push_back(i);
  std::atomic<int> inside{0};
  std::multiset<int> seen;
  std::set<std::thread::id> threads;
  LocalSweepExecutor executor(3, nullptr);
  executor.Execute(
      pending,
      [&](int index) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        return RowOf(index);
      },
      [&](const SweepRow& row) {
        EXPECT_EQ(++inside, 1) << "finished called concurrently";
        seen.insert(row.index);
        threads.insert(std::this_thread::get_id());
        --inside;
      });
  EXPECT_EQ(seen, std::multiset<int>(pending.begin(), pending.end()));
  EXPECT_GE(threads.size(), 2u);  // the work was shared
}

TEST(LocalSweepExecutorTest, StartsNoRunOnceInterrupted) {
  std::atomic<bool> interrupt{false};
  std::atomic<int> started{0};
  LocalSweepExecutor executor(2, &interrupt);
  executor.Execute(
      std::vector<int>(100, 0),
      [&](int index) {
        ++started;
        return RowOf(index);
      },
      [&](const SweepRow&) { interrupt.store(true); });
  EXPECT_LE(started.load(), 3);  // the first row, and at most one run per thread under way
}

TEST(LocalSweepExecutorTest, AnErrorInFinishedStopsTheRunsAndIsRethrown) {
  std::atomic<int> started{0};
  LocalSweepExecutor executor(2, nullptr);
  EXPECT_THROW(executor.Execute(
                   std::vector<int>(100, 0),
                   [&](int index) {
                     ++started;
                     return RowOf(index);
                   },
                   [](const SweepRow&) { throw std::runtime_error("disk full"); }),
               std::runtime_error);
  EXPECT_LE(started.load(), 3);
}

}  // namespace
}  // namespace iac
