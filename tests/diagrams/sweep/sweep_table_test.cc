#include "diagrams/sweep/sweep_table.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace iac {
namespace {

SweepPoint Point() {
  SweepPoint point;
  point.index = 3;
  point.seed = 12345;
  point.labels = {"paper", "[4, 5]"};
  return point;
}

TEST(SweepTableTest, TheHeaderNamesIndexSeedTheKeysAndTheFigures) {
  const SweepTable table({"controller.law", "controller.gains.kp"});
  EXPECT_THAT(table.Header(),
              ::testing::StartsWith("index,seed,controller.law,controller.gains.kp,rms_error_m,"));
  EXPECT_THAT(table.Header(), ::testing::EndsWith(",max_rho_G,end_time_s,steps,status,reason"));
  EXPECT_EQ(SweepTable::Split(table.Header())->size(), table.column_count());
}

TEST(SweepTableTest, ARowHasEveryColumnAndItsNumbersReadBackExactly) {
  const SweepTable table({"controller.law", "controller.gains.kp"});
  RunSummary summary;
  summary.rms_error_m = 0.1;
  summary.orientation_rms_deg = std::nan("");
  summary.end_time_s = 2.5;
  summary.steps = 2500;
  summary.stop_reason = "tracking error 2.1 m passed divergence.error";
  const auto fields = SweepTable::Split(table.Row(Point(), summary, SweepStatus::kDiverged));
  ASSERT_TRUE(fields);
  ASSERT_EQ(fields->size(), table.column_count());
  EXPECT_EQ((*fields)[0], "3");
  EXPECT_EQ((*fields)[1], "12345");
  EXPECT_EQ((*fields)[3], "[4, 5]");  // quoted in the line: it has a comma
  EXPECT_EQ((*fields)[4], "0.1");
  EXPECT_EQ((*fields)[7], "nan");
  EXPECT_EQ(fields->at(fields->size() - 4), "2.5");
  EXPECT_EQ(fields->at(fields->size() - 3), "2500");
  EXPECT_EQ(fields->at(fields->size() - 2), "diverged");
  EXPECT_EQ(fields->back(), summary.stop_reason);
  // An ok run has no reason.
  EXPECT_EQ(SweepTable::Split(table.Row(Point(), summary, SweepStatus::kOk))->back(), "");
}

TEST(SweepTableTest, AFailedRowHasEmptyFiguresAndItsReasonOnOneLine) {
  const SweepTable table({"controller.law", "controller.gains.kp"});
  const std::string line = table.FailedRow(Point(), "cannot write 'a,b':\n\"disk full\"");
  EXPECT_EQ(line.find('\n'), std::string::npos);
  const auto fields = SweepTable::Split(line);
  ASSERT_TRUE(fields);
  ASSERT_EQ(fields->size(), table.column_count());
  EXPECT_EQ((*fields)[4], "");
  EXPECT_EQ(fields->at(fields->size() - 2), "failed");
  EXPECT_EQ(fields->back(), "cannot write 'a,b': \"disk full\"");
}

TEST(SweepTableTest, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(SweepTable::Field("paper"), "paper");
  EXPECT_EQ(SweepTable::Field("a,b"), "\"a,b\"");
  EXPECT_EQ(SweepTable::Field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(SweepTable::Split("a,\"b,c\",\"d\"\"e\","),
            (std::vector<std::string>{"a", "b,c", "d\"e", ""}));
  EXPECT_FALSE(SweepTable::Split("a,\"b"));
}

}  // namespace
}  // namespace iac
