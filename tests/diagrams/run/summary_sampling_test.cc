// A run's summary is sampled by the run itself at every controller sample
// (ExperimentDiagram::summary_logger), so it is the same number for number whatever the CSV
// logs: its period, its signal groups, or no CSV at all.

#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "diagrams/run/experiment_runner.h"
#include "diagrams/run/log_table.h"
#include "tests/diagrams/run/same_summary.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using testing::ExpectSameSummary;
using testing::ShippedScenario;

struct Case {
  std::string scenario;
  std::vector<std::string> sets;
};

TEST(SummarySampling, TheSummaryIsTheSameWhateverTheCsvLogs) {
  static const testing::ScratchDir dir("summary_sampling");
  const std::vector<Case> cases = {
      {"fig4-ext", {"duration=2"}},            // planar, IAC extended, obstacle
      {"fig8", {"duration=1"}},                // IAC, payload released at 0.5 s
      {"ets7-iac-composed", {"duration=1"}}};  // free base, pose task, composed estimate
  // Logging periods that are multiples of the controller's (1 ms): a CSV row falls where
  // the integrator's steps end anyway. The shipped scenarios log `all`; without the
  // loop_gain group, max_rho_G (a diagnostic, opted into) is null and the rest the same.
  const std::vector<std::vector<std::string>> loggings = {
      {"logging.period=0.1"},
      {"logging.period=0.01", "logging.signals=[tracking, loop_gain]"},
      {"logging.period=0.002", "logging.signals=[tracking]"},
      {"logging.signals=[state, momentum]"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.scenario);
    const ExperimentRun reference = RunExperiment(ShippedScenario(c.scenario, c.sets));  // no CSV
    EXPECT_TRUE(std::isfinite(reference.summary.actuator_work_J));
    EXPECT_GT(reference.summary.actuator_work_J, 0.0);
    EXPECT_TRUE(std::isfinite(reference.summary.max_rho_G));
    EXPECT_TRUE(std::isfinite(reference.summary.momentum_drift_rel));
    for (const std::vector<std::string>& logging : loggings) {
      SCOPED_TRACE(logging.back());
      std::vector<std::string> sets = c.sets;
      sets.insert(sets.end(), logging.begin(), logging.end());
      const ExperimentRun run =
          RunExperiment(ShippedScenario(c.scenario, sets), RunOptions::WritingTo(dir.path()));
      ASSERT_FALSE(run.csv_path.empty());
      RunSummary expected = reference.summary;
      const bool gain = logging.back().find("loop_gain") != std::string::npos ||
                        logging.back().find("signals") == std::string::npos;
      if (!gain) expected.max_rho_G = std::nan("");
      ExpectSameSummary(run.summary, expected);
    }
  }
}

TEST(SummarySampling, ALoggingPeriodOffTheSamplesMovesTheSummaryByRoundingOnly) {
  // A row at t = 3.7 ms ends an integration step there (the simulator steps to every timed
  // event), so the trajectory differs from the unlogged run's by rounding: the figures agree
  // to 1e-9, not bit for bit.
  static const testing::ScratchDir dir("summary_off_samples");
  const std::vector<std::string> sets = {"duration=2"};
  const RunSummary a = RunExperiment(ShippedScenario("fig4-ext", sets)).summary;
  const RunSummary b =
      RunExperiment(ShippedScenario("fig4-ext", {"duration=2", "logging.period=0.0037"}),
                    RunOptions::WritingTo(dir.path()))
          .summary;
  for (const auto& [x, y] : {std::pair{a.rms_error_m, b.rms_error_m},
                             {a.max_error_m, b.max_error_m},
                             {a.peak_torque_Nm, b.peak_torque_Nm},
                             {a.actuator_work_J, b.actuator_work_J}}) {
    EXPECT_NEAR(x, y, 1e-9 * std::abs(x));
  }
  EXPECT_GT(b.steps, a.steps);  // the extra step ends
}

TEST(SummarySampling, TheWorkIsTheHeldTorquesTimesTheAnglesTurnedAtEachSample) {
  // The CSV at the controller's period with the joint angles and torques: the same sum.
  static const testing::ScratchDir dir("summary_work");
  const ExperimentRun run = RunExperiment(
      ShippedScenario("fig4-ext", {"duration=1", "logging.signals=[tracking, torques, state]"}),
      RunOptions::WritingTo(dir.path()));
  const LogTable log = LogTable::ReadCsv(run.csv_path);
  double work = 0.0;
  for (int k = 1; k < log.num_rows(); ++k) {
    for (const char* joint : {"1", "2"}) {
      const std::string u = std::string("u_") + joint, q = std::string("q_") + joint;
      work += std::abs(log.at(k, u) * (log.at(k, q) - log.at(k - 1, q)));
    }
  }
  EXPECT_NEAR(run.summary.actuator_work_J, work, 1e-12 * work);
  EXPECT_GT(work, 1.0);  // J: the arm carries a 300 kg payload along the path
}

}  // namespace
}  // namespace iac
