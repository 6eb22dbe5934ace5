// The paper's Section VI claims, as far as our reconstruction reproduces them. Every
// experiment runs its full 10 s (about 1 s of wall time each in Release).

#include "diagrams/run/experiment_runner.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/experiment/experiment_diagram.h"
#include "diagrams/run/log_table.h"
#include "diagrams/run/run_summary_accumulator.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "framework/simulator.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/file_size_limit.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using testing::ShippedScenario;

/// A directory of this test process's own (ctest runs the tests in parallel processes).
std::string RunsDir() {
  static const testing::ScratchDir dir("iac_runs");
  return dir.path().string();
}

/// Runs each experiment once per test program and keeps its result.
const ExperimentRun& Cached(const std::string& name) {
  static std::map<std::string, ExperimentRun> runs;
  auto it = runs.find(name);
  if (it == runs.end()) {
    ExperimentRun run = RunExperiment(ShippedScenario(name), RunOptions::WritingTo(RunsDir()));
    const RunSummary& s = run.summary;
    std::printf(
        "%-10s rms %.4f max %.4f final %.4f clearance %.4f torque %.1f param %.3g rho %.3f %s\n",
        name.c_str(), s.rms_error_m, s.max_error_m, s.final_error_m, s.obstacle_clearance_m,
        s.peak_torque_Nm, s.param_error_final, s.max_rho_G,
        s.diverged ? ("diverged at " + std::to_string(s.diverged_at_s)).c_str() : "");
    it = runs.emplace(name, std::move(run)).first;
  }
  return it->second;
}

TEST(ExperimentRunnerTest, Fig2IsTheIdealPdResponse) {
  const RunSummary& s = Cached("fig2").summary;
  EXPECT_FALSE(s.diverged);
  // The path's velocity steps make even the ideal controller lag by a few centimetres.
  EXPECT_LT(s.max_error_m, 0.05);
  EXPECT_LT(s.final_error_m, 1e-3);
  EXPECT_GT(s.obstacle_clearance_m, 0.0);
  EXPECT_LT(s.momentum_drift_rel, 1e-9);
}

TEST(ExperimentRunnerTest, Fig3UnknownPayloadDegradesAndCollides) {
  const RunSummary& s = Cached("fig3").summary;
  EXPECT_GE(s.rms_error_m, 3.0 * Cached("fig2").summary.rms_error_m);
  EXPECT_LT(s.obstacle_clearance_m, 0.0);  // the paper: "a collision with the obstacle"
}

TEST(ExperimentRunnerTest, Fig4ExtendedAdaptiveIsCloseToIdeal) {
  // The extended law estimating A and d from the end-effector acceleration (the default,
  // extended_form=direct) stays within 5% of fig2's RMS from either initial estimate.
  const double ideal = Cached("fig2").summary.rms_error_m;
  for (const std::string name : {"fig4-ext", "fig4b-ext"}) {
    const RunSummary& s = Cached(name).summary;
    EXPECT_FALSE(s.diverged) << name;
    EXPECT_LE(s.rms_error_m, 1.05 * ideal) << name;
    EXPECT_GT(s.obstacle_clearance_m, 0.0) << name;
  }
  // The composed form (z = [qdd_m; xdd_s]) reaches only 1.44x: with the 200 kg payload
  // J_m M and J_s M_s are each ~20x A and cancel, so its row errors are amplified ~20x.
  Scenario composed = ShippedScenario("fig4-ext", {"controller.extended_form=composed"});
  composed.name = "fig4-ext-composed";
  const RunSummary c = RunExperiment(composed).summary;
  EXPECT_FALSE(c.diverged);
  EXPECT_GT(c.rms_error_m, 1.3 * ideal);
  EXPECT_LE(c.rms_error_m, 1.5 * ideal);
}

TEST(ExperimentRunnerTest, Fig4PaperFormDivergesThroughTheXddsLoop) {
  // Not the paper's claim: eq. 51's sampled spacecraft-acceleration loop has rho(G) near 1
  // with the 200 kg payload, and with IAC's early estimates it diverges on our path.
  const RunSummary& s = Cached("fig4").summary;
  EXPECT_GT(s.max_rho_G, 0.95);
  EXPECT_TRUE(s.diverged);
}

TEST(ExperimentRunnerTest, Fig7DroppedPayloadWithoutAdaptationIsUnstable) {
  const RunSummary& s = Cached("fig7").summary;
  EXPECT_TRUE(s.diverged || s.rms_error_m >= 5.0 * Cached("fig2").summary.rms_error_m);
}

TEST(ExperimentRunnerTest, Fig8ExtendedAdaptiveRecoversTheIdealTrajectory) {
  // Within 1 cm of the ideal response (fig2) from 2 s after the release on.
  const ExperimentRun& ideal = Cached("fig2");
  const ExperimentRun& run = Cached("fig8-ext");
  ASSERT_FALSE(run.summary.diverged);
  EXPECT_LE(run.summary.rms_error_m, 1.05 * ideal.summary.rms_error_m);
  const LogTable a = LogTable::ReadCsv(ideal.csv_path), b = LogTable::ReadCsv(run.csv_path);
  ASSERT_EQ(a.num_rows(), b.num_rows());
  double worst = 0.0;
  for (int k = 0; k < a.num_rows(); ++k) {
    if (a.at(k, "t") < 2.5) continue;
    worst = std::max(
        worst, std::hypot(a.at(k, "ee_x") - b.at(k, "ee_x"), a.at(k, "ee_y") - b.at(k, "ee_y")));
  }
  EXPECT_LT(worst, 0.01);
}

TEST(ExperimentRunnerTest, EveryExperimentRunsAndWritesItsFiles) {
  for (const std::string& name : ShippedScenarioNames()) {
    if (name.rfind("fig", 0) != 0) continue;  // the paper's planar runs
    const ExperimentRun& run = Cached(name);
    const Scenario& e = run.scenario;
    EXPECT_FALSE(run.csv_path.empty()) << name;
    EXPECT_FALSE(run.scenario_path.empty()) << name;
    const LogTable log = LogTable::ReadCsv(run.csv_path);
    EXPECT_GT(log.num_rows(), 10) << name;
    // A diverged run stops early but still writes its log up to the stop.
    EXPECT_NEAR(log.at(log.num_rows() - 1, "t"),
                run.summary.diverged ? run.summary.diverged_at_s : 10.0, e.logging.period)
        << name;
    // Total momentum of robot plus payload is conserved, released payload included (a
    // diverging run's huge torques leave RK4 a larger but still small error).
    EXPECT_LT(run.summary.momentum_drift_rel, run.summary.diverged ? 1e-4 : 1e-8) << name;
  }
}

TEST(ExperimentRunnerTest, SummaryIsRecomputedExactlyFromTheCsv) {
  // The CSV's numbers read back as exactly the logged doubles, so the summary from the
  // CSV equals the one accumulated while the run went, bit for bit.
  for (const std::string name : {"fig3", "fig4", "fig8-ext"}) {
    const ExperimentRun& run = Cached(name);
    const RunSummary again = RunSummaryAccumulator::FromLog(
        LogTable::ReadCsv(run.csv_path),
        SummarySpec::Of(run.scenario, TrueSetup(run.scenario, LoadScenarioRobot(run.scenario))));
    EXPECT_EQ(again.rms_error_m, run.summary.rms_error_m) << name;
    EXPECT_EQ(again.max_error_m, run.summary.max_error_m) << name;
    EXPECT_EQ(again.final_error_m, run.summary.final_error_m) << name;
    EXPECT_EQ(again.obstacle_clearance_m, run.summary.obstacle_clearance_m) << name;
    EXPECT_EQ(again.peak_torque_Nm, run.summary.peak_torque_Nm) << name;
    EXPECT_EQ(again.momentum_drift_rel, run.summary.momentum_drift_rel) << name;
    EXPECT_EQ(again.max_rho_G, run.summary.max_rho_G) << name;
    if (std::isfinite(run.summary.param_error_final)) {
      EXPECT_EQ(again.param_error_final, run.summary.param_error_final) << name;
    }
  }
}

/// Keeps every row, as the in-memory log did before the logger streamed.
struct RowRecorder : LogObserver {
  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override {
    Eigen::VectorXd row(values.size() + 1);
    row << t, values;
    rows.push_back(row);
  }
  std::vector<Eigen::VectorXd> rows;
};

TEST(ExperimentRunnerTest, TheStreamedCsvHoldsExactlyTheLoggedValues) {
  const ExperimentRun& run = Cached("fig2");
  const ExperimentDiagram experiment(run.scenario);
  Simulator simulator(experiment.diagram(), nullptr, run.scenario.integrator);
  RowRecorder memory;
  experiment.logger().AddObserver(simulator.mutable_context(), memory);
  ASSERT_TRUE(simulator.AdvanceTo(run.scenario.duration).reached_end());
  const LogTable csv = LogTable::ReadCsv(run.csv_path);
  ASSERT_EQ(csv.num_rows(), static_cast<int>(memory.rows.size()));
  ASSERT_EQ(csv.num_columns(), memory.rows[0].size());
  int different = 0;
  for (int k = 0; k < csv.num_rows(); ++k) {
    for (int c = 0; c < csv.num_columns(); ++c) different += csv.at(k, c) != memory.rows[k][c];
  }
  EXPECT_EQ(different, 0) << "of " << csv.num_rows() * csv.num_columns() << " values";
}

TEST(ExperimentRunnerTest, NoTemporaryFileIsLeft) {
  Cached("fig2");
  for (const auto& entry : std::filesystem::directory_iterator(RunsDir())) {
    EXPECT_EQ(entry.path().string().find(".partial-"), std::string::npos) << entry.path();
  }
}

TEST(ExperimentRunnerTest, AWriteErrorStopsTheRunAndNamesTheFile) {
  Scenario c = ShippedScenario("fig2");
  c.name = "fig2-disk-full";
  const std::string dir = RunsDir() + "/full";
  std::filesystem::create_directories(dir);
  try {
    const testing::FileSizeLimit limit(256 * 1024);  // about 0.3 s of rows
    RunExperiment(c, RunOptions::WritingTo(dir));
    FAIL() << "a run whose CSV could not be written succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("cannot write '" + dir + "/fig2-disk-full.csv'"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("File too large"));
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));  // neither file, no temporary
}

TEST(ExperimentRunnerTest, DivergenceStopsCleanlyWithAReport) {
  Scenario c = ShippedScenario("fig3", {"divergence_error=0.05"});
  c.name = "fig3-weak-bound";
  const ExperimentRun run = RunExperiment(c, RunOptions::WritingTo(RunsDir()));
  EXPECT_TRUE(run.summary.diverged);
  EXPECT_LT(run.summary.diverged_at_s, 10.0);
  EXPECT_NE(run.summary.stop_reason.find("passed divergence.error"), std::string::npos);
  EXPECT_NEAR(LogTable::ReadCsv(run.csv_path).at(0, "t"), 0.0, 0.0);
}

TEST(ExperimentRunnerTest, NumericalFailureStopsCleanlyWithAReport) {
  // The covariance form is stiff right after a reset (time constant ~ 1 / (k0 |c|^2), some
  // microseconds): the adaptive integrator cannot keep a 10 us minimum step there.
  Scenario c = ShippedScenario("fig4", {"integrator.scheme=dopri5", "adaptation.form=covariance",
                                        "integrator.min_step=1e-5", "duration=1"});
  c.name = "fig4-stiff-covariance";
  const ExperimentRun run = RunExperiment(c, RunOptions::WritingTo(RunsDir()));
  EXPECT_TRUE(run.summary.diverged);
  EXPECT_NE(run.summary.stop_reason.find("below min_step"), std::string::npos)
      << run.summary.stop_reason;
  EXPECT_GT(LogTable::ReadCsv(run.csv_path).num_rows(), 0);
}

}  // namespace
}  // namespace iac
