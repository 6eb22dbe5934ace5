// The files of `iac run`: the same scenario gives the same bytes every time and with any
// number of jobs; an interrupt (SIGINT, SIGTERM) stops the run with its files written and
// its summary marked; a SIGKILL at any moment leaves no incomplete file under a final name.
//
// "Complete", for the files of a run NAME in DIR: DIR/NAME.csv holds every row the run
// logged, from t = 0 to the time the run ended (its duration, or where it diverged or was
// interrupted), each row whole and ending in a newline; DIR/NAME.scenario.yaml is the whole
// resolved scenario; DIR/NAME.summary.json is written last, so when it exists the CSV and
// the scenario beside it are the complete files of the same run, and the CSV's last time is
// the summary's end_time_s. Files being written are DIR/NAME.*.partial-<pid>-<k>; a killed
// run may leave those behind, never a final name.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/cli/iac_process.h"
#include "tests/file_text.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;
using testing::FileText;
using ::testing::HasSubstr;
using testing::IacOutput;
using testing::IacProcess;

const testing::ScratchDir& RunScratch() {
  static const testing::ScratchDir dir("run_files_test");
  return dir;
}

fs::path Dir(const std::string& name) { return RunScratch().path() / name; }

IacOutput RunToTheEnd(const std::vector<std::string>& args) {
  const IacOutput output = testing::RunIac(args, RunScratch().path());
  EXPECT_EQ(output.status, 0) << output.err;
  return output;
}

/// The summary JSON without its wall_time_s line, the one value that measures the machine
/// rather than the run.
std::string WithoutWallTime(const std::string& json) {
  std::istringstream lines(json);
  std::string kept;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("\"wall_time_s\"") == std::string::npos) kept += line + "\n";
  }
  return kept;
}

/// Expects the files of run `name` in `a` and `b` to be the same bytes (the summaries but
/// for their wall_time_s).
void ExpectSameFiles(const fs::path& a, const fs::path& b, const std::string& name) {
  SCOPED_TRACE(name);
  const std::string csv = FileText(a / (name + ".csv"));
  ASSERT_GT(csv.size(), 1000u);
  EXPECT_TRUE(csv == FileText(b / (name + ".csv"))) << "the CSVs differ";
  EXPECT_EQ(FileText(a / (name + ".scenario.yaml")), FileText(b / (name + ".scenario.yaml")));
  const std::string summary = FileText(a / (name + ".summary.json"));
  ASSERT_THAT(summary, HasSubstr("\"wall_time_s\""));
  EXPECT_EQ(WithoutWallTime(summary), WithoutWallTime(FileText(b / (name + ".summary.json"))));
}

TEST(RunFiles, TheSameScenarioTwiceGivesTheSameBytes) {
  for (const char* dir : {"twice_a", "twice_b"}) {
    RunToTheEnd({"run", "fig8-ext", "--set", "t_end=1", "--out", Dir(dir).string(), "--jobs", "1"});
  }
  ExpectSameFiles(Dir("twice_a"), Dir("twice_b"), "fig8-ext");
}

TEST(RunFiles, OneOrTwoJobsGiveTheSameBytes) {
  const std::vector<std::string> names{"fig3", "fig4b", "fig7-ext"};
  for (const std::string jobs : {"1", "2"}) {
    std::vector<std::string> args{"run"};
    args.insert(args.end(), names.begin(), names.end());
    const std::vector<std::string> rest{"--set", "t_end=0.6", "--jobs",
                                        jobs,    "--out",     Dir("jobs_" + jobs).string()};
    args.insert(args.end(), rest.begin(), rest.end());
    RunToTheEnd(args);
  }
  for (const std::string& name : names) ExpectSameFiles(Dir("jobs_1"), Dir("jobs_2"), name);
}

/// The lines of `text`.
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

/// The time (first column) of the CSV's last row.
double LastTime(const std::string& csv) {
  const std::vector<std::string> lines = Lines(csv);
  return lines.size() < 2 ? -1.0 : std::stod(lines.back().substr(0, lines.back().find(',')));
}

/// The number after `"key": ` in a summary JSON (NaN if absent or not a number).
double JsonNumber(const std::string& json, const std::string& key) {
  const std::size_t at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  try {
    return std::stod(json.substr(at + key.size() + 4));
  } catch (const std::exception&) {
    return std::nan("");
  }
}

/// Expects the files of run `name` in `dir` to be complete, as defined at the top.
/// `end_time`: the time the run must have reached if it was not interrupted.
void ExpectCompleteOrAbsent(const fs::path& dir, const std::string& name, double end_time) {
  const fs::path csv = dir / (name + ".csv"), summary = dir / (name + ".summary.json");
  if (fs::exists(csv)) {
    const std::string text = FileText(csv);
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << csv << " does not end with a whole row";
    const std::vector<std::string> lines = Lines(text);
    const auto columns = [](const std::string& line) {
      return std::count(line.begin(), line.end(), ',');
    };
    for (const std::string& line : lines) ASSERT_EQ(columns(line), columns(lines[0])) << line;
    EXPECT_NEAR(LastTime(text), end_time, 1e-9) << csv << " stops early";
  }
  if (fs::exists(summary)) {
    EXPECT_TRUE(fs::exists(csv)) << "a summary without its CSV";
    EXPECT_TRUE(fs::exists(dir / (name + ".scenario.yaml"))) << "a summary without its scenario";
    EXPECT_NEAR(JsonNumber(FileText(summary), "end_time_s"), LastTime(FileText(csv)), 1e-9);
  }
}

/// The names of the files in `dir`.
std::vector<std::string> FileNames(const fs::path& dir) {
  std::vector<std::string> names;
  if (!fs::is_directory(dir)) return names;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  return names;
}

/// Waits (up to a minute) until a partial CSV in `dir` holds more than `bytes` bytes: the
/// run is then well inside its loop, streaming rows.
bool WaitForPartialCsv(const fs::path& dir, std::uintmax_t bytes) {
  for (int tries = 0; tries < 600; ++tries) {
    for (const std::string& name : FileNames(dir)) {
      std::error_code error;
      if (name.find(".csv.partial-") != std::string::npos &&
          fs::file_size(dir / name, error) > bytes) {
        return true;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

TEST(RunFiles, SigtermStopsAtTheNextStepWithTheFilesSoFar) {
  const fs::path dir = Dir("sigterm");
  IacProcess run({"run", "fig2", "--set", "t_end=600", "--out", dir.string()}, RunScratch().path());
  ASSERT_TRUE(run.started());
  ASSERT_TRUE(WaitForPartialCsv(dir, 100000)) << "the run wrote no rows";
  run.Signal(SIGTERM);
  const IacOutput output = run.Wait();
  EXPECT_EQ(output.status, 143) << output.err;
  EXPECT_THAT(output.out, HasSubstr("fig2: rms "));
  EXPECT_THAT(output.out, HasSubstr("interrupted at "));
  const std::string summary = FileText(dir / "fig2.summary.json");
  EXPECT_THAT(summary, HasSubstr("\"interrupted\": true"));
  const double reached = JsonNumber(summary, "end_time_s");
  EXPECT_GT(reached, 0.0);
  EXPECT_LT(reached, 600.0);
  ExpectCompleteOrAbsent(dir, "fig2", reached);
  for (const std::string& name : FileNames(dir)) {
    EXPECT_EQ(name.find(".partial-"), std::string::npos) << "left behind: " << name;
  }
}

TEST(RunFiles, SigkillMidRunLeavesNoFileUnderAFinalName) {
  const fs::path dir = Dir("sigkill");
  IacProcess run({"run", "fig2", "--set", "t_end=600", "--out", dir.string()}, RunScratch().path());
  ASSERT_TRUE(run.started());
  ASSERT_TRUE(WaitForPartialCsv(dir, 100000)) << "the run wrote no rows";
  run.Signal(SIGKILL);
  EXPECT_EQ(run.Wait().signal, SIGKILL);
  for (const std::string& name : FileNames(dir)) {
    EXPECT_NE(name.find(".partial-"), std::string::npos) << "a final name: " << name;
  }
}

TEST(RunFiles, SigkillMidRunKeepsTheCompleteFilesOfTheRunBefore) {
  const fs::path dir = Dir("sigkill_over");
  RunToTheEnd({"run", "fig2", "--set", "t_end=0.2", "--out", dir.string()});
  std::vector<std::string> before;
  for (const std::string suffix : {".csv", ".scenario.yaml", ".summary.json"}) {
    before.push_back(FileText(dir / ("fig2" + suffix)));
  }
  IacProcess run({"run", "fig2", "--set", "t_end=600", "--out", dir.string()}, RunScratch().path());
  ASSERT_TRUE(WaitForPartialCsv(dir, 100000)) << "the run wrote no rows";
  run.Signal(SIGKILL);
  run.Wait();
  int k = 0;
  for (const std::string suffix : {".csv", ".scenario.yaml", ".summary.json"}) {
    EXPECT_TRUE(FileText(dir / ("fig2" + suffix)) == before[k++]) << suffix << " changed";
  }
  ExpectCompleteOrAbsent(dir, "fig2", 0.2);
}

TEST(RunFiles, SigkillAtAnyMomentLeavesOnlyCompleteFiles) {
  // Short runs killed after 0, 25, 50, ... ms: before, during and after their loop and the
  // writing of their files. Whatever has a final name must be complete.
  for (int k = 0; k < 16; ++k) {
    SCOPED_TRACE("killed after " + std::to_string(25 * k) + " ms");
    const fs::path dir = Dir("kill_" + std::to_string(k));
    IacProcess run({"run", "fig2", "--set", "t_end=0.3", "--out", dir.string()},
                   RunScratch().path());
    std::this_thread::sleep_for(std::chrono::milliseconds(25 * k));
    run.Signal(SIGKILL);
    run.Wait();
    ExpectCompleteOrAbsent(dir, "fig2", 0.3);
  }
}

}  // namespace
}  // namespace iac
