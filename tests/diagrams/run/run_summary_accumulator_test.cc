#include "diagrams/run/run_summary_accumulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagrams/run/experiment_runner.h"
#include "diagrams/run/log_table.h"
#include "diagrams/scenario/scenario_setup.h"
#include "tests/diagrams/run/same_summary.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using testing::ExpectSame;
using testing::ShippedScenario;

/// The summary spec of a shipped scenario.
SummarySpec SpecOf(const Scenario& scenario) {
  return SummarySpec::Of(scenario, TrueSetup(scenario, LoadScenarioRobot(scenario)));
}

/// RunSummary's figures computed directly from a whole table, the way they were before
/// they were accumulated: the reference the accumulator must equal bit for bit.
RunSummary ReferenceSummary(const LogTable& log, const SummarySpec& spec) {
  const double total_mass = spec.total_mass, reach = spec.reach;
  RunSummary s;
  const int rows = log.num_rows();
  const Eigen::Vector2d center = spec.obstacles.at(0).center;
  const double radius = spec.obstacles.at(0).radius;
  double sum_squares = 0.0, max_speed = 0.0, drift_p = 0.0, drift_l = 0.0;
  s.obstacle_clearance_m = std::numeric_limits<double>::infinity();
  for (int k = 0; k < rows; ++k) {
    const Eigen::Vector2d ee(log.at(k, "ee_x"), log.at(k, "ee_y"));
    const double e = (ee - Eigen::Vector2d(log.at(k, "ee_x_des"), log.at(k, "ee_y_des"))).norm();
    sum_squares += e * e;
    s.max_error_m = std::max(s.max_error_m, e);
    s.obstacle_clearance_m = std::min(s.obstacle_clearance_m, (ee - center).norm() - radius);
    for (int i = 1; log.has("u_" + std::to_string(i)); ++i)
      s.peak_torque_Nm = std::max(s.peak_torque_Nm, std::abs(log.at(k, "u_" + std::to_string(i))));
    max_speed = std::max(max_speed, std::hypot(log.at(k, "ee_vx"), log.at(k, "ee_vy")));
    drift_p = std::max(drift_p, std::hypot(log.at(k, "p_x") - log.at(0, "p_x"),
                                           log.at(k, "p_y") - log.at(0, "p_y")));
    drift_l = std::max(drift_l, std::abs(log.at(k, "L_z") - log.at(0, "L_z")));
    if (log.has("rho_G")) s.max_rho_G = std::max(s.max_rho_G, log.at(k, "rho_G"));
  }
  const int last = rows - 1;
  s.rms_error_m = std::sqrt(sum_squares / rows);
  s.final_error_m = std::hypot(log.at(last, "ee_x") - log.at(last, "ee_x_des"),
                               log.at(last, "ee_y") - log.at(last, "ee_y_des"));
  const double scale = total_mass * std::max(max_speed, 1e-12);
  s.momentum_drift_rel = std::max(drift_p / scale, drift_l / (scale * reach));
  s.param_error_final = std::numeric_limits<double>::quiet_NaN();
  if (spec.adaptive) {
    double err = 0.0, norm = 0.0;
    for (const std::string& name : log.names()) {
      const bool m = name.rfind("M_hat_", 0) == 0, b = name.rfind("b_hat_", 0) == 0;
      if (!m && !b) continue;
      const double x = log.at(last, (m ? "M_" : "b_") + name.substr(6));
      err += (log.at(last, name) - x) * (log.at(last, name) - x);
      norm += x * x;
    }
    s.param_error_final = std::sqrt(err / norm);
  }
  return s;
}

void ExpectSameFigures(const RunSummary& a, const RunSummary& b) {
  ExpectSame(a.rms_error_m, b.rms_error_m, "rms_error_m");
  ExpectSame(a.max_error_m, b.max_error_m, "max_error_m");
  ExpectSame(a.final_error_m, b.final_error_m, "final_error_m");
  ExpectSame(a.obstacle_clearance_m, b.obstacle_clearance_m, "obstacle_clearance_m");
  ExpectSame(a.peak_torque_Nm, b.peak_torque_Nm, "peak_torque_Nm");
  ExpectSame(a.param_error_final, b.param_error_final, "param_error_final");
  ExpectSame(a.momentum_drift_rel, b.momentum_drift_rel, "momentum_drift_rel");
  ExpectSame(a.max_rho_G, b.max_rho_G, "max_rho_G");
}

TEST(RunSummaryAccumulatorTest, EqualsTheComputationFromTheWholeTable) {
  static const testing::ScratchDir dir_scratch("accumulator");
  const std::string dir = dir_scratch.path().string();
  for (const std::string name : {"fig3", "fig4b", "fig8"}) {  // fixed, adaptive, release
    const Scenario scenario = ShippedScenario(name, {"t_end=1"});
    const ExperimentRun run =
        RunExperiment(scenario, RunOptions::WritingTo(dir));  // the accumulator, streamed
    const LogTable table = LogTable::ReadCsv(run.csv_path);
    const SummarySpec spec = SpecOf(scenario);
    SCOPED_TRACE(name);
    EXPECT_TRUE(std::isfinite(run.summary.param_error_final) || name == "fig3");
    ExpectSameFigures(run.summary, ReferenceSummary(table, spec));
    ExpectSameFigures(RunSummaryAccumulator::FromLog(table, spec), ReferenceSummary(table, spec));
  }
}

/// The columns the accumulator reads, for a two-joint run without adaptation.
const std::vector<std::string> kColumns{"ee_x", "ee_y", "ee_x_des", "ee_y_des", "u_1",   "u_2",
                                        "p_x",  "p_y",  "L_z",      "ee_vx",    "ee_vy", "rho_G"};

TEST(RunSummaryAccumulatorTest, FiguresOfTwoRowsByHand) {
  const SummarySpec spec = SpecOf(ShippedScenario("fig3"));
  RunSummaryAccumulator accumulator(kColumns, spec);
  Eigen::VectorXd row(12);
  row << 1, 2, 1, 2, -3, 1, 1, 1, 1, 3, 4, 0.5;
  accumulator.OnRow(0.0, row);
  row << 4, 6, 1, 2, 2, -0.5, 4, 5, -1, 0, 0, 0.25;
  accumulator.OnRow(0.001, row);
  const RunSummary s = accumulator.summary();
  EXPECT_EQ(s.rms_error_m, std::sqrt(25.0 / 2.0));  // errors 0 and 5 m
  EXPECT_EQ(s.max_error_m, 5.0);
  EXPECT_EQ(s.final_error_m, 5.0);
  EXPECT_EQ(s.peak_torque_Nm, 3.0);
  EXPECT_EQ(s.max_rho_G, 0.5);
  const Eigen::Vector2d center = spec.obstacles.at(0).center;
  EXPECT_EQ(s.obstacle_clearance_m, std::min((Eigen::Vector2d(1, 2) - center).norm(),
                                             (Eigen::Vector2d(4, 6) - center).norm()) -
                                        spec.obstacles.at(0).radius);
  // The paper's robot with the 200 kg payload: 500 + 2 x 25 + 200 kg, two 2 m links.
  const double mass = 750.0, reach = 4.0;
  EXPECT_DOUBLE_EQ(spec.total_mass, mass);
  EXPECT_DOUBLE_EQ(spec.reach, reach);
  // |p - p(0)| = 5, |L_z - L_z(0)| = 2, max speed 5 m/s.
  EXPECT_EQ(s.momentum_drift_rel, std::max(5.0 / (mass * 5.0), 2.0 / (mass * 5.0 * reach)));
  EXPECT_TRUE(std::isnan(s.param_error_final));  // no adaptation
}

TEST(RunSummaryAccumulatorTest, NoRowsGiveZeros) {
  const RunSummary s = RunSummaryAccumulator(kColumns, SpecOf(ShippedScenario("fig3"))).summary();
  EXPECT_EQ(s.rms_error_m, 0.0);
  EXPECT_EQ(s.obstacle_clearance_m, 0.0);
  EXPECT_EQ(s.param_error_final, 0.0);
}

TEST(RunSummaryAccumulatorTest, AMissingColumnIsNamed) {
  std::vector<std::string> columns = kColumns;
  columns.erase(std::find(columns.begin(), columns.end(), "ee_y_des"));
  try {
    RunSummaryAccumulator accumulator(columns, SpecOf(ShippedScenario("fig3")));
    FAIL() << "accepted a log without ee_y_des";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the log has no column 'ee_y_des'");
  }
}

}  // namespace
}  // namespace iac
