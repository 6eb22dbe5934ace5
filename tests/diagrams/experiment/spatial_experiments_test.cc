// The spatial experiments' claims (scenarios/ets7-*.yaml, planar3-*.yaml, ur5-servicer-*.yaml)
// as measured on Release builds (docs/results.md, "Spatial results"): each bound sits at the
// measured figure plus a margin, so that a regression in the spatial laws, the estimator or the
// pose PD law fails here. Runs that fail are asserted as failing, with why, rather than left out.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "diagrams/run/experiment_runner.h"
#include "diagrams/scenario/scenario_reader.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

/// Runs each experiment once per test program and keeps its summary.
const RunSummary& Summary(const std::string& name) {
  static const testing::ScratchDir dir("iac_spatial_runs");
  static std::map<std::string, RunSummary> summaries;
  auto it = summaries.find(name);
  if (it == summaries.end()) {
    const ExperimentRun run =
        RunExperiment(testing::ShippedScenario(name), RunOptions::WritingTo(dir.path().string()));
    it = summaries.emplace(name, run.summary).first;
  }
  return it->second;
}

TEST(SpatialExperiments, Ets7IdealTracksThePoseWhileTheBaseBarelyTurns) {
  const RunSummary& s = Summary("ets7-ideal");  // measured: 8.9 mm rms, 22.8 mm max
  EXPECT_FALSE(s.diverged);
  EXPECT_LT(s.rms_error_m, 0.011);
  EXPECT_LT(s.max_error_m, 0.025);
  EXPECT_LT(s.final_error_m, 1e-3);
  EXPECT_LT(s.orientation_max_deg, 0.01);
  EXPECT_LT(s.base_attitude_change_deg, 1.0);  // 0.60 deg: the 2550 kg chaser
  EXPECT_GT(s.obstacle_clearance_m, 0.03);
  EXPECT_LT(s.max_rho_G, 0.2);  // 0.15: the eq. (51) loop is harmless on the heavy base
  EXPECT_LT(s.momentum_drift_rel, 1e-9);
}

TEST(SpatialExperiments, Ets7UnknownTargetWithoutAdaptationIsClearlyWorse) {
  const RunSummary& s = Summary("ets7-payload");  // 182 mm rms, 23 deg attitude rms
  EXPECT_GT(s.rms_error_m, 15 * Summary("ets7-ideal").rms_error_m);
  EXPECT_GT(s.orientation_rms_deg, 10.0);
  EXPECT_LT(s.max_rho_G, 0.6);  // 0.53 with the 410 kg target
}

TEST(SpatialExperiments, Ets7ExtendedIacBringsTheUnknownTargetBackNearTheIdeal) {
  const double ideal = Summary("ets7-ideal").rms_error_m;
  const RunSummary& direct = Summary("ets7-iac-ext");         // 1.96x the ideal's rms
  const RunSummary& composed = Summary("ets7-iac-composed");  // 1.42x
  for (const RunSummary* s : {&direct, &composed}) {
    EXPECT_FALSE(s->diverged);
    EXPECT_LT(s->rms_error_m, 0.12 * Summary("ets7-payload").rms_error_m);
    EXPECT_LT(s->orientation_rms_deg, 0.5);
    EXPECT_LT(s->final_error_m, 0.015);
  }
  EXPECT_LT(direct.rms_error_m, 2.2 * ideal);
  EXPECT_LT(composed.rms_error_m, 1.6 * ideal);
}

TEST(SpatialExperiments, Ets7PaperFormIacDoesNotRecover) {
  // Measured: 232 mm rms, worse than no adaptation (182 mm), with rho(G) only 0.53: the
  // estimate of the 6 x 7 joint-space [M | b] stays poor off the path's excitation, and
  // eq. (51) inverts it. Not tuned away; README "Spatial results".
  const RunSummary& s = Summary("ets7-iac");
  EXPECT_GT(s.rms_error_m, Summary("ets7-payload").rms_error_m);
}

TEST(SpatialExperiments, Ets7ReleaseDivergesThroughEq51WithoutAdaptationNotWithIac) {
  // The model believes the 410 kg target after it left: through the held xdd_s input the
  // torques then grow about 8-fold per 1 ms sample (the loop gain of the wrong model, not
  // the true robot's rho(G) = 0.15), so the run diverges a few samples after the release.
  const RunSummary& blind = Summary("ets7-release");
  EXPECT_TRUE(blind.diverged);
  EXPECT_GT(blind.diverged_at_s, 2.0);
  EXPECT_LT(blind.diverged_at_s, 2.05);
  const RunSummary& iac = Summary("ets7-release-iac");  // 8.8 mm rms, the ideal's 8.9
  EXPECT_FALSE(iac.diverged);
  EXPECT_LT(iac.rms_error_m, 1.1 * Summary("ets7-ideal").rms_error_m);
  EXPECT_LT(iac.momentum_drift_rel, 1e-9);
}

TEST(SpatialExperiments, Planar3IdealAndUnknownPayload) {
  const RunSummary& ideal = Summary("planar3-ideal");  // 16.2 mm rms, base 3.9 deg
  EXPECT_FALSE(ideal.diverged);
  EXPECT_LT(ideal.rms_error_m, 0.018);
  EXPECT_LT(ideal.final_error_m, 1e-3);
  EXPECT_LT(ideal.base_attitude_change_deg, 5.0);
  const RunSummary& blind = Summary("planar3-payload");  // 154 mm rms
  EXPECT_GT(blind.rms_error_m, 8 * ideal.rms_error_m);
}

TEST(SpatialExperiments, Planar3ComposedIacFliesWhereTheDirectFormDiverges) {
  // The extended law's minimum-norm torque u = A^# r leaves the arm's self-motion to its
  // own dynamics (local torque minimization, known to build up joint velocity); with the
  // estimated A of the direct form it diverges, with or without the posture term (4.7 s,
  // 3.3 s), while the composed form (1.8x the ideal's rms) flies. README "Spatial results".
  const RunSummary& composed = Summary("planar3-iac-composed");
  EXPECT_FALSE(composed.diverged);
  EXPECT_LT(composed.rms_error_m, 2.0 * Summary("planar3-ideal").rms_error_m);
  EXPECT_TRUE(Summary("planar3-iac-ext").diverged);
  EXPECT_TRUE(Summary("planar3-iac-ext-posture").diverged);
}

// An arm that no one here wrote (robots/ur5.urdf, bolted to world in its file) mounted on
// a 500 kg servicer by the scenario (scenarios/ur5-servicer-*.yaml).
TEST(SpatialExperiments, Ur5MountedOnAServicerFliesAndIacRecoversAnUnknownBox) {
  const RunSummary& ideal = Summary("ur5-servicer-ideal");  // measured: 4.47 mm rms, 11.4 max
  EXPECT_FALSE(ideal.diverged);
  EXPECT_LT(ideal.rms_error_m, 0.005);
  EXPECT_LT(ideal.final_error_m, 1e-4);
  EXPECT_GT(ideal.obstacle_clearance_m, 0.02);
  EXPECT_LT(ideal.momentum_drift_rel, 1e-9);       // the mounted arm conserves momentum
  EXPECT_LT(ideal.base_attitude_change_deg, 1.0);  // 0.88 deg
  const RunSummary& payload = Summary("ur5-servicer-payload");  // 21.7 mm rms, 4.1 deg
  EXPECT_GT(payload.rms_error_m, 4.0 * ideal.rms_error_m);
  EXPECT_GT(payload.orientation_rms_deg, 3.0);
  // IAC, direct and composed: 1.27x and 1.26x the ideal's rms, attitude 0.5 deg rms.
  for (const char* name : {"ur5-servicer-iac", "ur5-servicer-iac-composed"}) {
    const RunSummary& iac = Summary(name);
    EXPECT_FALSE(iac.diverged) << name;
    EXPECT_LT(iac.rms_error_m, 1.4 * ideal.rms_error_m) << name;
    EXPECT_LT(iac.orientation_rms_deg, 0.7) << name;
    EXPECT_LT(iac.final_error_m, 1e-3) << name;
    EXPECT_LT(iac.momentum_drift_rel, 1e-9) << name;
  }
}

// Other people's arms (tests/data/robots/), each mounted on a 500 kg servicer, hold their
// tool's pose for 1 s with the ideal controller: the closed loop flies and conserves momentum.
TEST(SpatialExperiments, RealArmsMountedOnAServicerHoldTheirPose) {
  static const testing::ScratchDir dir("iac_real_arms");
  const std::vector<std::pair<std::string, std::string>> arms = {
      {"ur5_robot.urdf", "tool0"},
      {"panda.urdf", "panda_hand_tcp"},
      {"kinova.urdf", "j2s6s200_end_effector"}};
  for (const auto& [file, tool] : arms) {
    SCOPED_TRACE(file);
    const std::string text =
        "name: hold\nrobot:\n  urdf: ../tests/data/robots/" + file + "\n  end_effector: " + tool +
        "\n  mount:\n    spacecraft: {mass: 500}\n    position: [0, 0, 0.5]\n"
        "  initial: {velocity: " +
        std::string(file == "panda.urdf" ? "[0, 0, 0, 0, 0, 0, 0.1, 0, 0, 0, 0, 0, 0]"
                                         : "[0, 0, 0, 0, 0, 0, 0.1, 0, 0, 0, 0, 0]") +
        "}\ntask: {kind: pose}\npath:\n  segments:\n    - hold: {duration: 1}\n"
        "controller: {law: paper}\nduration: 1\nlogging: {signals: all}\n";
    const Scenario scenario = ScenarioReader::ReadText(
        text, "hold.yaml", IAC_SOURCE_DIR "/scenarios", YamlOverrides(), PathPolicy{true});
    const ExperimentRun run = RunExperiment(scenario, RunOptions::WritingTo(dir.path().string()));
    EXPECT_FALSE(run.summary.diverged);
    EXPECT_LT(run.summary.max_error_m, 0.05);  // the arm starts moving: it is brought back
    EXPECT_LT(run.summary.momentum_drift_rel, 1e-9);
  }
}

}  // namespace
}  // namespace iac
