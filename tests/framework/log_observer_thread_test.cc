#include "framework/log_observer_thread.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "framework/csv_log_writer.h"
#include "tests/file_size_limit.h"
#include "tests/file_text.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

/// Keeps every row it is given, and the thread that gave it.
struct RowRecorder : LogObserver {
  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override {
    cells.push_back(t);
    cells.insert(cells.end(), values.begin(), values.end());
    thread = std::this_thread::get_id();
  }
  std::vector<double> cells;
  std::thread::id thread;
};

/// Rows of three values that fill many batches, and a partial one.
int ManyRows() {
  const int rows_per_batch = static_cast<int>(LogObserverThread::kBatchBytes / (4 * 8));
  return 3 * LogObserverThread::kQueueBatches * rows_per_batch + 17;
}

Eigen::Vector3d Row(int k) { return Eigen::Vector3d(std::sin(1e-3 * k), -k, 1.0 / (k + 1)); }

std::string ThreadCsvPath(const std::string& name) {
  static const testing::ScratchDir dir("log_observer_thread");
  return (dir.path() / name).string();
}

TEST(LogObserverThreadTest, EveryRowReachesEveryObserverInOrderOnTheThread) {
  RowRecorder first, second;
  std::vector<double> expected;
  {
    LogObserverThread thread(3, {&first, &second});
    for (int k = 0; k < ManyRows(); ++k) {
      const Eigen::Vector3d row = Row(k);
      thread.OnRow(1e-3 * k, row);
      expected.push_back(1e-3 * k);
      expected.insert(expected.end(), row.begin(), row.end());
    }
    thread.Finish();
  }
  EXPECT_EQ(first.cells, expected);  // bit for bit: the rows are copied, never rounded
  EXPECT_EQ(second.cells, expected);
  EXPECT_NE(first.thread, std::this_thread::get_id());
}

TEST(LogObserverThreadTest, ACsvWrittenThroughTheThreadIsTheFileWrittenInPlace) {
  const std::vector<std::string> names = {"a", "b", "c"};
  CsvLogWriter in_place(ThreadCsvPath("in_place.csv"), names);
  CsvLogWriter threaded(ThreadCsvPath("threaded.csv"), names);
  LogObserverThread thread(3, {&threaded});
  for (int k = 0; k < ManyRows(); ++k) {
    in_place.OnRow(1e-3 * k, Row(k));
    thread.OnRow(1e-3 * k, Row(k));
  }
  thread.Finish();
  in_place.Commit();
  threaded.Commit();
  const std::string text = testing::FileText(ThreadCsvPath("threaded.csv"));
  EXPECT_GT(text.size(), 1000000u);
  EXPECT_EQ(text, testing::FileText(ThreadCsvPath("in_place.csv")));
}

/// Blocks in its first OnRow until `go` is set.
struct StuckObserver : LogObserver {
  void OnRow(double, const Eigen::Ref<const Eigen::VectorXd>&) override {
    while (!go.load()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ++rows;
  }
  std::atomic<bool> go{false};
  std::atomic<int> rows{0};
};

TEST(LogObserverThreadTest, OnRowWaitsWhenTheThreadIsAQueueBehind) {
  StuckObserver stuck;
  LogObserverThread thread(3, {&stuck});
  const int rows_per_batch = static_cast<int>(LogObserverThread::kBatchBytes / (4 * 8));
  // The thread holds one batch while it is stuck; the others fill, and OnRow then waits.
  const int bound = (LogObserverThread::kQueueBatches + 1) * rows_per_batch;
  std::atomic<int> given{0};
  std::thread producer([&] {
    for (int k = 0; k < 10 * bound; ++k) {
      thread.OnRow(k, Row(k));
      ++given;
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_LE(given.load(), bound);
  stuck.go = true;
  producer.join();
  thread.Finish();
  EXPECT_EQ(stuck.rows.load(), 10 * bound);
}

/// Throws at its row `at`.
struct ThrowingObserver : LogObserver {
  void OnRow(double, const Eigen::Ref<const Eigen::VectorXd>&) override {
    if (rows++ == at) throw std::runtime_error("observer failed at its row 5");
  }
  int at = 5;
  int rows = 0;
};

TEST(LogObserverThreadTest, AnObserversExceptionStopsItsRowsAndComesBackFromFinish) {
  ThrowingObserver throwing;
  RowRecorder after;
  LogObserverThread thread(3, {&throwing, &after});
  for (int k = 0; k < 100; ++k) thread.OnRow(k, Row(k));
  try {
    thread.Finish();
    FAIL() << "the observer's exception was lost";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "observer failed at its row 5");
  }
  EXPECT_EQ(throwing.rows, 6);
  EXPECT_EQ(after.cells.size(), 5u * 4u);  // rows 0-4; row 5 stopped before it got there
  thread.Finish();                         // once only
}

TEST(LogObserverThreadTest, ACsvWriteErrorIsSeenOnTheSimulationsThreadWithinAQueue) {
  const std::string path = ThreadCsvPath("full.csv");
  CsvLogWriter csv(path, {"a", "b", "c"}, 256);
  LogObserverThread thread(3, {&csv});
  const int rows_per_batch = static_cast<int>(LogObserverThread::kBatchBytes / (4 * 8));
  const int bound = (LogObserverThread::kQueueBatches + 1) * rows_per_batch;
  const testing::FileSizeLimit limit(10000);
  int rows = 0;
  for (; !csv.failed() && rows < 100 * bound; ++rows) thread.OnRow(rows, Row(rows));
  ASSERT_TRUE(csv.failed()) << rows << " rows";
  EXPECT_LE(rows, bound + 1000);
  thread.Finish();
  EXPECT_EQ(csv.error(), "write: File too large");
  EXPECT_THROW(csv.Commit(), std::runtime_error);
}

TEST(LogObserverThreadTest, MisuseIsRejected) {
  RowRecorder recorder;
  EXPECT_THROW(LogObserverThread(-1, {&recorder}), std::invalid_argument);
  EXPECT_THROW(LogObserverThread(2, {&recorder, nullptr}), std::invalid_argument);
  LogObserverThread thread(2, {&recorder});
  EXPECT_THROW(thread.OnRow(0.0, Eigen::Vector3d::Zero()), std::invalid_argument);
  thread.Finish();
  EXPECT_THROW(thread.OnRow(0.0, Eigen::Vector2d::Zero()), std::logic_error);  // not a hang
}

}  // namespace
}  // namespace iac
