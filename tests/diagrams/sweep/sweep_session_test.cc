#include "diagrams/sweep/sweep_session.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/sweep/local_sweep_executor.h"
#include "diagrams/sweep/split_mix64.h"
#include "diagrams/sweep/sweep_reader.h"
#include "diagrams/sweep/sweep_table.h"
#include "tests/file_text.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;

/// 8 short runs: two laws x two masses x two random k0.
const char* const kSweep =
    "base: fig4\nset: {duration: 0.1}\n"
    "grid:\n  controller.law: [paper, extended]\n  payloads[0].mass: [0, 300]\n"
    "random: {samples: 2, seed: 11, draws: {adaptation.k0: {uniform: [10, 100]}}}\n";

class SweepSessionTest : public ::testing::Test {
 protected:
  /// Runs the sweep in folder `name` on `threads` threads; `interrupt` may stop it.
  SweepOutcome Run(const std::string& name, int threads, bool resume = false,
                   std::atomic<bool>* interrupt = nullptr,
                   const std::function<void(const SweepRow&)>& on_row = {}) {
    SweepSession session(plan_, {Folder(name), resume, interrupt, {}});
    LocalSweepExecutor executor(threads, interrupt);
    return session.Run(executor, on_row);
  }
  std::string Folder(const std::string& name) const { return (dir_.path() / name).string(); }
  std::string Table(const std::string& name) const {
    return testing::FileText(fs::path(Folder(name)) / "sweep.csv");
  }

  iac::testing::ScratchDir dir_{
      "sweep_session_" +
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
  SweepPlan plan_ = SweepReader::ReadText(kSweep, "test.yaml", ".");
};

TEST_F(SweepSessionTest, WritesOneRowPerRunByIndexAndTheFilesBeside) {
  const SweepOutcome outcome = Run("one", 1);
  EXPECT_TRUE(outcome.complete);
  EXPECT_EQ(outcome.runs, 8);
  EXPECT_EQ(outcome.ran, 8);
  std::istringstream lines(Table("one"));
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line.substr(0, 58), "index,seed,controller.law,payloads[0].mass,adaptation.k0,r");
  for (int i = 0; i < 8; ++i) {  // the grid's order, last key fastest, then the samples
    ASSERT_TRUE(std::getline(lines, line));
    const std::vector<std::string> fields = *SweepTable::Split(line);
    EXPECT_EQ(fields[0], std::to_string(i));
    EXPECT_EQ(fields[1], std::to_string(SplitMix64::Derive(11, static_cast<std::uint64_t>(i))));
    EXPECT_EQ(fields[2], i < 4 ? "paper" : "extended") << line;
    EXPECT_EQ(fields[3], i / 2 % 2 == 0 ? "0" : "300") << line;
    EXPECT_EQ(fields[fields.size() - 2], "ok") << line;
  }
  EXPECT_FALSE(std::getline(lines, line));
  EXPECT_TRUE(fs::exists(fs::path(Folder("one")) / "wall_times.csv"));
  EXPECT_THAT(testing::FileText(fs::path(Folder("one")) / "base.scenario.yaml"),
              ::testing::HasSubstr("duration: 0.1\n"));
}

TEST_F(SweepSessionTest, TheTableIsTheSameOnOneAndTwoThreads) {
  Run("one", 1);
  Run("two", 2);
  EXPECT_EQ(Table("one"), Table("two"));
  EXPECT_NE(
      testing::FileText(fs::path(Folder("one")) / "journal.csv"),
      testing::FileText(fs::path(Folder("two")) / "journal.csv"));  // wall times, perhaps order
}

TEST_F(SweepSessionTest, AnInterruptedSweepResumedGivesTheUninterruptedTable) {
  Run("whole", 2);
  std::atomic<bool> interrupt{false};
  int rows = 0;
  const SweepOutcome first = Run("resumed", 2, false, &interrupt, [&](const SweepRow&) {
    if (++rows == 3) interrupt.store(true);  // SIGINT after the third row
  });
  EXPECT_FALSE(first.complete);
  EXPECT_GE(first.finished, 3);
  EXPECT_LT(first.finished, 8);
  EXPECT_FALSE(fs::exists(fs::path(Folder("resumed")) / "sweep.csv"));
  interrupt.store(false);
  const SweepOutcome second = Run("resumed", 2, true, &interrupt);
  EXPECT_TRUE(second.complete);
  EXPECT_EQ(second.ran, 8 - first.finished);  // the finished runs are not run again
  EXPECT_EQ(Table("resumed"), Table("whole"));
}

TEST_F(SweepSessionTest, AJournalCutMidRowResumesToTheUninterruptedTable) {
  Run("whole", 2);
  const fs::path journal = fs::path(Folder("whole")) / "journal.csv";
  const std::string text = testing::FileText(journal);
  std::size_t cut = 0;  // after the header lines and three rows, and half of the fourth
  for (int line = 0; line < 5; ++line) cut = text.find('\n', cut) + 1;
  cut += (text.find('\n', cut) - cut) / 2;
  fs::create_directories(Folder("cut"));
  std::ofstream(fs::path(Folder("cut")) / "journal.csv") << text.substr(0, cut);
  const SweepOutcome outcome = Run("cut", 1, true);
  EXPECT_EQ(outcome.ran, 5);
  EXPECT_EQ(Table("cut"), Table("whole"));
  const std::string resumed = testing::FileText(fs::path(Folder("cut")) / "journal.csv");
  EXPECT_EQ(std::count(resumed.begin(), resumed.end(), '\n'), 2 + 8);  // no duplicates
}

TEST_F(SweepSessionTest, ResumingAFinishedSweepRunsNothing) {
  Run("done", 2);
  const std::string table = Table("done");
  const SweepOutcome again = Run("done", 2, true);
  EXPECT_TRUE(again.complete);
  EXPECT_EQ(again.ran, 0);
  EXPECT_EQ(Table("done"), table);
}

TEST_F(SweepSessionTest, AFolderWithASweepNeedsResume) {
  Run("taken", 1);
  EXPECT_THROW(Run("taken", 1), std::invalid_argument);
}

}  // namespace
}  // namespace iac
