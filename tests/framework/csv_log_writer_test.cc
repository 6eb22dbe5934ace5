#include "framework/csv_log_writer.h"

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "framework/diagram_builder.h"
#include "framework/primitives/time_function_source.h"
#include "framework/signal_logger.h"
#include "framework/simulator.h"
#include "tests/file_size_limit.h"
#include "tests/file_text.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;

std::string TestPath(const std::string& name) {
  static const testing::ScratchDir dir("csv_log_writer");
  return (dir.path() / name).string();
}

/// Every cell of every line after the header, read back with strtod.
std::vector<double> ReadCells(const std::string& path) {
  std::istringstream lines(testing::FileText(path));
  std::string line, cell;
  std::getline(lines, line);
  std::vector<double> cells;
  while (std::getline(lines, line)) {
    std::istringstream row(line);
    while (std::getline(row, cell, ',')) cells.push_back(std::strtod(cell.c_str(), nullptr));
  }
  return cells;
}

bool SameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(CsvLogWriterTest, WritesTheHeaderAndShortestDigits) {
  const std::string path = TestPath("short.csv");
  CsvLogWriter csv(path, {"a", "b", "c"});
  csv.OnRow(0.0, Eigen::Vector3d(0.1, -0.0, 1e-12));
  csv.OnRow(0.001, Eigen::Vector3d(2.5e20, 1.0 / 3.0, -7.0));
  csv.Commit();
  EXPECT_EQ(testing::FileText(path),
            "t,a,b,c\n"
            "0,0.1,-0,1e-12\n"
            "0.001,2.5e+20,0.3333333333333333,-7\n");
}

TEST(CsvLogWriterTest, AwkwardDoublesReadBackExactlyAcrossBufferBoundaries) {
  std::vector<double> values{0.1 + 0.2,
                             1.0 / 3.0,
                             M_PI,
                             -2.2250738585072014e-308,
                             DBL_MAX,
                             -DBL_MIN,
                             5e-324,
                             DBL_EPSILON,
                             1e23,
                             9007199254740993.0,
                             -0.0,
                             123456789.00000001,
                             0.30000000000000004,
                             1e-7,
                             1e21,
                             std::nextafter(1.0, 2.0)};
  std::mt19937_64 bits(42);
  while (values.size() < 4000) {  // random bit patterns: every exponent, every mantissa
    const std::uint64_t word = bits();
    double v;
    std::memcpy(&v, &word, sizeof v);
    if (std::isfinite(v)) values.push_back(v);
  }
  const std::string path = TestPath("awkward.csv");
  const int columns = 7;  // lines of varying length against a 61-byte buffer
  std::vector<std::string> names(columns, "x");
  CsvLogWriter csv(path, names, 61);
  std::vector<double> expected;
  for (size_t k = 0; k + columns <= values.size(); k += columns + 1) {
    const Eigen::Map<const Eigen::VectorXd> row(values.data() + k + 1, columns);
    csv.OnRow(values[k], row);
    expected.insert(expected.end(), values.begin() + k, values.begin() + k + columns + 1);
  }
  csv.Commit();
  const std::vector<double> cells = ReadCells(path);
  ASSERT_EQ(cells.size(), expected.size());
  for (size_t i = 0; i < cells.size(); ++i)
    EXPECT_TRUE(SameBits(cells[i], expected[i])) << i << ": " << expected[i];
}

TEST(CsvLogWriterTest, ARowOfTheWrongSizeIsMisuse) {
  CsvLogWriter csv(TestPath("size.csv"), {"a", "b"});
  EXPECT_THROW(csv.OnRow(0.0, Eigen::Vector3d::Zero()), std::invalid_argument);
}

TEST(CsvLogWriterTest, AWriteErrorWaitsForCommit) {
  const std::string path = TestPath("full.csv");
  CsvLogWriter csv(path, {"a"}, 256);
  {
    const testing::FileSizeLimit limit(1000);
    for (int k = 0; k < 1000; ++k) csv.OnRow(k, Eigen::VectorXd::Constant(1, M_PI));
  }
  EXPECT_TRUE(csv.failed());
  EXPECT_EQ(csv.error(), "write: File too large");
  EXPECT_THROW(csv.Commit(), std::runtime_error);
  EXPECT_FALSE(fs::exists(path));
}

TEST(CsvLogWriterTest, StreamsALoggedRunAndCompletesAtCommit) {
  DiagramBuilder builder("logged");
  auto& ramp = builder.Add<TimeFunctionSource>(
      "ramp", 2, [](double t, Eigen::Ref<Eigen::VectorXd> y) { y << t, 0.1 * t; });
  auto& logger = builder.Add<SignalLogger>("log", std::vector<std::string>{"a", "b"}, 0.25);
  builder.Connect(ramp.output("y"), logger.input("u"));
  auto diagram = builder.Build();
  const std::string path = TestPath("run.csv");
  CsvLogWriter csv(path, logger.column_names());
  Simulator simulator(*diagram);
  logger.AddObserver(simulator.mutable_context(), csv);
  ASSERT_TRUE(simulator.AdvanceTo(1.0).reached_end());
  EXPECT_FALSE(fs::exists(path));
  csv.Commit();
  EXPECT_EQ(
      testing::FileText(path),
      "t,a,b\n0,0,0\n0.25,0.25,0.025\n0.5,0.5,0.05\n0.75,0.75,0.07500000000000001\n1,1,0.1\n");
}

}  // namespace
}  // namespace iac
