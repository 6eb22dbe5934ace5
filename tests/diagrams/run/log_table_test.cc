#include "diagrams/run/log_table.h"

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "tests/scratch_dir.h"

namespace iac {
namespace {

/// Writes `text` to a file of this test process and returns its path.
std::string CsvFile(const std::string& name, const std::string& text) {
  static const testing::ScratchDir dir("log_table");
  const std::string path = (dir.path() / name).string();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

/// The message of the std::runtime_error ReadCsv throws for `text`.
std::string ReadError(const std::string& name, const std::string& text) {
  const std::string path = CsvFile(name, text);
  try {
    LogTable::ReadCsv(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "no error";
}

TEST(LogTableTest, ReadsNamesAndRows) {
  const LogTable table = LogTable::ReadCsv(CsvFile("rows.csv", "t,a,b\n0,1,2\n0.5,3,4\n"));
  EXPECT_EQ(table.names(), (std::vector<std::string>{"t", "a", "b"}));
  ASSERT_EQ(table.num_rows(), 2);
  EXPECT_EQ(table.num_columns(), 3);
  EXPECT_EQ(table.at(1, "t"), 0.5);
  EXPECT_EQ(table.at(1, 2), 4.0);
  EXPECT_EQ(table.row(0)[1], 1.0);
  EXPECT_TRUE(table.has("b"));
  EXPECT_FALSE(table.has("c"));
  EXPECT_THROW(table.index("c"), std::invalid_argument);
}

TEST(LogTableTest, ReadsShortestAndSeventeenDigitTextExactly) {
  const LogTable table = LogTable::ReadCsv(
      CsvFile("digits.csv",
              "t,x\n0.1,0.10000000000000001\n5e-324,4.9406564584124654e-324\n"
              "-0,1.7976931348623157e+308\n0.30000000000000004,0.30000000000000004\n"));
  EXPECT_EQ(table.at(0, 0), 0.1);
  EXPECT_EQ(table.at(0, 1), 0.1);
  EXPECT_EQ(table.at(1, 0), 5e-324);
  EXPECT_EQ(table.at(1, 1), 5e-324);
  EXPECT_TRUE(std::signbit(table.at(2, 0)));
  EXPECT_EQ(table.at(2, 1), 1.7976931348623157e+308);
  EXPECT_EQ(table.at(3, 0), 0.1 + 0.2);
}

TEST(LogTableTest, SkipsBlankLinesAndCarriageReturns) {
  const LogTable table = LogTable::ReadCsv(CsvFile("crlf.csv", "t,a\r\n0,1\r\n\n1,2\n"));
  ASSERT_EQ(table.num_rows(), 2);
  EXPECT_EQ(table.at(1, "a"), 2.0);
}

TEST(LogTableTest, BadRowsAreNamedByFileAndLine) {
  EXPECT_NE(ReadError("short.csv", "t,a,b\n0,1,2\n1,2\n")
                .find("short.csv' line 3: 2 values for 3 columns"),
            std::string::npos);
  EXPECT_NE(ReadError("text.csv", "t,a\n0,x\n").find("text.csv' line 2: a cell is not a number"),
            std::string::npos);
  EXPECT_NE(ReadError("empty.csv", "t,a\n0,\n").find("line 2: a cell is not a number"),
            std::string::npos);
  EXPECT_NE(ReadError("trail.csv", "t,a\n0,1x\n").find("line 2: a cell is not a number"),
            std::string::npos);
  try {
    LogTable::ReadCsv("/nonexistent/run.csv");
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "cannot read '/nonexistent/run.csv'");
  }
}

}  // namespace
}  // namespace iac
