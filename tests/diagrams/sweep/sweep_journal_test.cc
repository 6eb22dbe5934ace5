#include "diagrams/sweep/sweep_journal.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/file_text.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

const std::string kHeader = "index,seed,k,rms_error_m,status,reason";

SweepRow Row(int index, SweepStatus status = SweepStatus::kOk) {
  SweepRow row;
  row.index = index;
  row.status = status;
  row.wall_time_s = 0.25 * (index + 1);
  row.line = std::to_string(index) + ",7,v" + std::to_string(index) + ",0.5," +
             SweepStatusName(status) + ",";
  return row;
}

class SweepJournalTest : public ::testing::Test {
 protected:
  std::string Path(const std::string& name) const { return (dir_.path() / name).string(); }
  iac::testing::ScratchDir dir_{
      "sweep_journal_" +
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name())};
};

TEST_F(SweepJournalTest, RowsWrittenInAnyOrderMakeATableByIndex) {
  {
    SweepJournal journal(Path("journal.csv"), 0xABC, kHeader, 3, false);
    journal.Append(Row(2));
    journal.Append(Row(0, SweepStatus::kDiverged));
    journal.Append(Row(1, SweepStatus::kFailed));
    EXPECT_EQ(journal.finished_count(), 3);
    EXPECT_EQ(journal.count(SweepStatus::kFailed), 1);
    journal.WriteTable(Path("sweep.csv"), Path("times.csv"));
  }
  EXPECT_EQ(testing::FileText(Path("sweep.csv")),
            kHeader + "\n" + Row(0, SweepStatus::kDiverged).line + "\n" +
                Row(1, SweepStatus::kFailed).line + "\n" + Row(2).line + "\n");
  EXPECT_EQ(testing::FileText(Path("times.csv")), "index,wall_time_s\n0,0.25\n1,0.5\n2,0.75\n");
  EXPECT_THAT(testing::FileText(Path("journal.csv")),
              HasSubstr("# iac sweep journal 1, fingerprint 0000000000000abc\nwall_time_s," +
                        kHeader + "\n0.75,2,7,v2,"));
}

TEST_F(SweepJournalTest, ResumingReadsTheFinishedRowsAndDropsAPartialLastLine) {
  {
    SweepJournal journal(Path("journal.csv"), 1, kHeader, 4, false);
    journal.Append(Row(3));
    journal.Append(Row(1));
  }
  {
    std::ofstream cut(Path("journal.csv"), std::ios::app);
    cut << "0.5,2,7,v2,0.";  // killed in the middle of a write
  }
  SweepJournal journal(Path("journal.csv"), 1, kHeader, 4, true);
  EXPECT_EQ(journal.finished_count(), 2);
  EXPECT_TRUE(journal.finished(1));
  EXPECT_TRUE(journal.finished(3));
  EXPECT_FALSE(journal.finished(2));
  journal.Append(Row(2));
  journal.Append(Row(0));
  journal.WriteTable(Path("sweep.csv"), Path("times.csv"));
  EXPECT_EQ(testing::FileText(Path("sweep.csv")), kHeader + "\n" + Row(0).line + "\n" +
                                                      Row(1).line + "\n" + Row(2).line + "\n" +
                                                      Row(3).line + "\n");
}

TEST_F(SweepJournalTest, AJournalKilledBeforeItsHeaderWasCompleteStartsAgain) {
  { std::ofstream(Path("journal.csv")) << "# iac sweep jour"; }
  SweepJournal journal(Path("journal.csv"), 1, kHeader, 1, true);
  EXPECT_EQ(journal.finished_count(), 0);
  journal.Append(Row(0));
  EXPECT_EQ(SweepJournal(Path("journal.csv"), 1, kHeader, 1, true).finished_count(), 1);
}

TEST_F(SweepJournalTest, AnExistingJournalNeedsResumeAndTheSameSweep) {
  { SweepJournal(Path("journal.csv"), 1, kHeader, 2, false).Append(Row(0)); }
  EXPECT_THAT([&] { SweepJournal(Path("journal.csv"), 1, kHeader, 2, false); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("pass --resume")));
  EXPECT_THAT([&] { SweepJournal(Path("journal.csv"), 2, kHeader, 2, true); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("another sweep")));
  EXPECT_THAT([&] { SweepJournal(Path("journal.csv"), 1, kHeader + ",x", 2, true); },
              ::testing::ThrowsMessage<std::invalid_argument>(HasSubstr("another table's header")));
}

TEST_F(SweepJournalTest, CorruptRowsAreNamedByLine) {
  { SweepJournal(Path("journal.csv"), 1, kHeader, 2, false).Append(Row(0)); }
  { std::ofstream(Path("journal.csv"), std::ios::app) << Row(0).Message() << "\n"; }
  EXPECT_THAT([&] { SweepJournal(Path("journal.csv"), 1, kHeader, 2, true); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("journal.csv:4: not a row")));
  { SweepJournal(Path("twice.csv"), 1, kHeader, 2, false).Append(Row(0)); }
  { std::ofstream(Path("twice.csv"), std::ios::app) << "0.1," << Row(0).line << "\n"; }
  EXPECT_THAT([&] { SweepJournal(Path("twice.csv"), 1, kHeader, 2, true); },
              ::testing::ThrowsMessage<std::runtime_error>(
                  HasSubstr("twice.csv:4: run 0 is recorded twice")));
}

TEST_F(SweepJournalTest, InterruptedRowsAreNeverRecorded) {
  SweepJournal journal(Path("journal.csv"), 1, kHeader, 2, false);
  EXPECT_THROW(journal.Append(Row(0, SweepStatus::kInterrupted)), std::logic_error);
  journal.Append(Row(0));
  EXPECT_THROW(journal.Append(Row(0)), std::logic_error);
  EXPECT_THROW(journal.WriteTable(Path("sweep.csv"), Path("times.csv")), std::logic_error);
  EXPECT_FALSE(std::filesystem::exists(Path("sweep.csv")));
}

}  // namespace
}  // namespace iac
