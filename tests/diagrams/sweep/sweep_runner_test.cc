#include "diagrams/sweep/sweep_runner.h"

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/sweep/sweep_reader.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

namespace fs = std::filesystem;

SweepPlan ReadPlan(const std::string& text) {
  return SweepReader::ReadText(text, "test.yaml", ".");
}

/// The fields of a row.
std::vector<std::string> Fields(const SweepRow& row) { return *SweepTable::Split(row.line); }

TEST(SweepRunnerTest, ARunsRowHasItsValuesFiguresAndStatus) {
  const SweepPlan plan =
      ReadPlan("base: fig4\nset: {duration: 0.05}\ngrid: {divergence.error: [2, 1e-9]}\n");
  const SweepRunner runner(plan, "unused", nullptr, {});
  const SweepRow ok = runner.Run(0);
  EXPECT_EQ(ok.index, 0);
  EXPECT_EQ(ok.status, SweepStatus::kOk);
  EXPECT_GT(ok.wall_time_s, 0.0);
  std::vector<std::string> fields = Fields(ok);
  EXPECT_EQ(fields[2], "2");
  EXPECT_EQ(fields[fields.size() - 4], "0.05");  // end_time_s
  EXPECT_EQ(fields[fields.size() - 2], "ok");
  const SweepRow diverged = runner.Run(1);
  EXPECT_EQ(diverged.status, SweepStatus::kDiverged);
  fields = Fields(diverged);
  EXPECT_EQ(fields[fields.size() - 2], "diverged");
  EXPECT_THAT(fields.back(), HasSubstr("passed divergence.error"));
  EXPECT_FALSE(fs::exists("unused"));  // retention none writes nothing
}

TEST(SweepRunnerTest, RetentionFailedKeepsTheFilesOfTheRunsThatDidNotEndWell) {
  static const iac::testing::ScratchDir dir("sweep_runner_retention");
  const SweepPlan plan = ReadPlan(
      "base: fig4\nset: {duration: 0.05}\ngrid: {divergence.error: [2, 1e-9]}\n"
      "retention: failed\n");
  const SweepRunner runner(plan, dir.path().string(), nullptr, {});
  EXPECT_EQ(runner.RunDirectory(1), dir.path().string() + "/runs/0001");
  runner.Run(0);
  runner.Run(1);
  EXPECT_FALSE(fs::exists(dir.path() / "runs" / "0000"));
  EXPECT_TRUE(fs::exists(dir.path() / "runs" / "0001" / "fig4.csv"));
  EXPECT_TRUE(fs::exists(dir.path() / "runs" / "0001" / "fig4.summary.json"));
}

TEST(SweepRunnerTest, ARunThatCannotRunIsAFailedRowWithItsReason) {
  static const iac::testing::ScratchDir dir("sweep_runner_failed");
  { std::ofstream(dir.path() / "runs") << "a file where the runs' folder should go"; }
  const SweepPlan plan =
      ReadPlan("base: fig4\nset: {duration: 0.05}\ngrid: {k0: [10]}\nretention: all\n");
  const SweepRow row = SweepRunner(plan, dir.path().string(), nullptr, {}).Run(0);
  EXPECT_EQ(row.status, SweepStatus::kFailed);
  const std::vector<std::string> fields = Fields(row);
  EXPECT_EQ(fields[3], "");  // no figures
  EXPECT_EQ(fields[fields.size() - 2], "failed");
  EXPECT_THAT(fields.back(), HasSubstr("runs"));
}

TEST(SweepRunnerTest, AnInterruptedRunIsMarkedSoAndLeavesNoFiles) {
  static const iac::testing::ScratchDir dir("sweep_runner_interrupted");
  const SweepPlan plan = ReadPlan("base: fig4\ngrid: {k0: [10]}\nretention: all\n");
  const std::atomic<bool> interrupt{true};
  const SweepRow row = SweepRunner(plan, dir.path().string(), &interrupt, {}).Run(0);
  EXPECT_EQ(row.status, SweepStatus::kInterrupted);
  EXPECT_FALSE(fs::exists(dir.path() / "runs" / "0000"));
}

}  // namespace
}  // namespace iac
