// The MuJoCo plant against the Simbody plant in the closed loop: every planar experiment
// of the paper run to its full 10 s (or its divergence) on either engine (about 1 s of wall
// time per pair in Release), its logged end-effector positions (1 ms) compared sample by
// sample (their distance in the task's x, y and z); and the controller's model on either
// engine with the plant on MuJoCo.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "diagrams/run/experiment_runner.h"
#include "diagrams/run/log_table.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

constexpr double kTolerance = 1e-6;  // m

/// A directory of this test process's own, one folder per engine.
std::string OutDir(const std::string& engine) {
  static const testing::ScratchDir dir("iac_engines");
  const std::filesystem::path path = dir.path() / engine;
  std::filesystem::create_directories(path);
  return path.string();
}

/// Two runs of one experiment and how far apart their end effectors went.
struct Agreement {
  ExperimentRun reference, other;
  int rows = 0;             // the samples both logged
  double max_distance = 0;  // m, max over them of |p_other - p_reference|
  /// s, the time of the first sample more than kTolerance apart (the last sample if none).
  double horizon = 0;
};

/// Runs `reference` into OutDir("reference") and `other` into OutDir(label) and compares
/// their logged end-effector positions.
Agreement Compare(const Scenario& reference, const Scenario& other, const std::string& label) {
  Agreement a;
  a.reference = RunExperiment(reference, RunOptions::WritingTo(OutDir("reference")));
  a.other = RunExperiment(other, RunOptions::WritingTo(OutDir(label)));
  const LogTable r = LogTable::ReadCsv(a.reference.csv_path);
  const LogTable o = LogTable::ReadCsv(a.other.csv_path);
  a.rows = std::min(r.num_rows(), o.num_rows());
  a.horizon = r.at(a.rows - 1, "t");
  bool apart = false;
  for (int k = 0; k < a.rows; ++k) {
    EXPECT_EQ(r.at(k, "t"), o.at(k, "t")) << other.name << " row " << k;
    const double dz = r.has("ee_z") ? o.at(k, "ee_z") - r.at(k, "ee_z") : 0.0;
    const double d =
        std::hypot(o.at(k, "ee_x") - r.at(k, "ee_x"), o.at(k, "ee_y") - r.at(k, "ee_y"), dz);
    a.max_distance = std::max(a.max_distance, d);
    if (!apart && d > kTolerance) {
      apart = true;
      a.horizon = r.at(k, "t");
    }
  }
  const RunSummary &rs = a.reference.summary, &os = a.other.summary;
  std::printf(
      "[ measured ] %-9s %-7s %5d samples, max |dp| %.3g m, within %.0e m until %.3f s, "
      "wall %.3f s vs %.3f s, diverged %d %d at %.3f %.3f s\n",
      other.name.c_str(), label.c_str(), a.rows, a.max_distance, kTolerance, a.horizon,
      rs.wall_time_s, os.wall_time_s, rs.diverged, os.diverged, rs.diverged_at_s, os.diverged_at_s);
  return a;
}

/// The shipped experiment `name` on Simbody against the same on MuJoCo.
Agreement CompareEngines(const std::string& name) {
  return Compare(testing::ShippedScenario(name, {"plant=simbody"}),
                 testing::ShippedScenario(name, {"plant=mujoco"}), "mujoco");
}

void ExpectTheSameVerdict(const Agreement& a) {
  EXPECT_EQ(a.other.summary.diverged, a.reference.summary.diverged);
  EXPECT_EQ(a.other.summary.diverged_at_s, a.reference.summary.diverged_at_s);
  EXPECT_EQ(a.other.summary.steps, a.reference.summary.steps);
}

class EngineAgreement : public ::testing::TestWithParam<const char*> {};

TEST_P(EngineAgreement, TheEndEffectorFollowsSimbodysWithinAMicrometreAndTheVerdictIsTheSame) {
  const Agreement a = CompareEngines(GetParam());
  ExpectTheSameVerdict(a);
  EXPECT_LE(a.max_distance, kTolerance);  // over the whole run (or up to its divergence)
}

// fig4b is left out: see below.
INSTANTIATE_TEST_SUITE_P(Planar, EngineAgreement,
                         ::testing::Values("fig2", "fig3", "fig4", "fig4-ext", "fig4b-ext", "fig7",
                                           "fig7-ext", "fig8", "fig8-ext"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

// fig4b cannot agree to 1e-6 m over its 10 s on any two engines, nor on Simbody with
// itself: just after the 4.5 s covariance reset its estimate M_hat passes through a
// singular matrix (det M_hat goes +2e-4, -1e-5, +8e-5 over 4.500-4.504 s) and the law's
// inverse of it (u_1 = -928 N m at 4.504 s) multiplies differences of a few ulps by about
// 1e3 in 2 ms; the sampled loop is marginal (rho(G) = 0.98) and grows them on to 1e-6 m by
// 5.9 s and 0.2 m by 6.6 s. Measured: MuJoCo within 1e-6 m of Simbody until 5.945 s, max
// 0.20 m; Simbody with the base mass one ulp heavier (500 + 5.7e-14 kg) likewise until
// 5.945 s, max 0.21 m. So the test asks for agreement over the first 5.5 s, and shows that
// Simbody departs from itself as much as MuJoCo does.
TEST(EngineAgreement, Fig4bAgreesUntilItsEstimatePassesASingularityAsSimbodyWithItself) {
  constexpr double kAgreedPrefix = 5.5;  // s
  const Agreement engines = CompareEngines("fig4b");
  ExpectTheSameVerdict(engines);
  EXPECT_GE(engines.horizon, kAgreedPrefix);
  Scenario heavier = testing::ShippedScenario("fig4b", {"plant=simbody"});
  heavier.robot.base_mass = std::nextafter(*heavier.robot.base_mass, 1e3);
  const Agreement ulp =
      Compare(testing::ShippedScenario("fig4b", {"plant=simbody"}), heavier, "ulp");
  EXPECT_GE(ulp.horizon, kAgreedPrefix);
  EXPECT_LT(ulp.horizon, 9.0);        // Simbody leaves itself too, at about the same time
  EXPECT_GT(ulp.max_distance, 1e-2);  // and by as much
  EXPECT_LT(engines.max_distance, 2.0 * ulp.max_distance);
}

// The controller's model on MuJoCo (controller.model.engine) against the same on Simbody,
// the plant on MuJoCo in both: the laws' geometry, the nominal model and xbar(0) differ by
// round-off alone, and the runs agree as the two plants do.
class ControllerModelAgreement : public ::testing::TestWithParam<const char*> {};

TEST_P(ControllerModelAgreement, TheEndEffectorFollowsTheSimbodyModelsRunWithinAMicrometre) {
  const Agreement a = Compare(
      testing::ShippedScenario(GetParam(), {"plant=mujoco", "controller.model.engine=simbody"}),
      testing::ShippedScenario(GetParam(), {"plant=mujoco", "controller.model.engine=mujoco"}),
      "model");
  ExpectTheSameVerdict(a);
  EXPECT_LE(a.max_distance, kTolerance);
}

// The paper's law with the nominal model (fig3, ets7-ideal) and with IAC (fig4,
// ur5-servicer-iac), the extended law with the nominal model (fig7-ext, composed from it),
// and with IAC in the composed form (ur5-servicer-iac-composed). Left out: the runs whose
// verdict is chance on any engine (planar3-iac-composed diverges on the MuJoCo plant at
// 5.5-6.0 s whichever model; ets7-iac-composed leaves itself at 3.8 s by 2.2 cm with the
// model swapped, by 2.2 mm with the target one ulp heavier, by 1.7 cm with the plant
// swapped).
INSTANTIATE_TEST_SUITE_P(Closed, ControllerModelAgreement,
                         ::testing::Values("fig3", "fig4", "fig7-ext", "ets7-ideal",
                                           "ur5-servicer-iac", "ur5-servicer-iac-composed"),
                         [](const ::testing::TestParamInfo<const char*>& param) {
                           std::string name = param.param;
                           std::replace(name.begin(), name.end(), '-', '_');
                           return name;
                         });

}  // namespace
}  // namespace iac
