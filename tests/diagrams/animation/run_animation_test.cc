#include "diagrams/animation/run_animation.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/animation/animation_json.h"
#include "diagrams/run/experiment_runner.h"
#include "diagrams/run/log_table.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/yaml/input_error.h"
#include "tests/diagrams/json_reader.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string AnimationsDir() {
  static const testing::ScratchDir dir("run_animation");
  return dir.path().string();
}

/// fig8 for 0.8 s: past its release at 0.5 s.
const ExperimentRun& Fig8() {
  static const ExperimentRun run = RunExperiment(testing::ShippedScenario("fig8", {"duration=0.8"}),
                                                 RunOptions::WritingTo(AnimationsDir()));
  return run;
}

/// ets7-release-iac for 3 s: past its release at 2 s.
const ExperimentRun& Ets7() {
  static const ExperimentRun run =
      RunExperiment(testing::ShippedScenario("ets7-release-iac", {"duration=3"}),
                    RunOptions::WritingTo(AnimationsDir()));
  return run;
}

Eigen::Vector3d Vec(const AnimationScene::Vec3& v) { return {v[0], v[1], v[2]}; }

/// A copy of `run`'s CSV and scenario as DIR/NAME.csv and NAME.scenario.yaml in a folder of
/// their own, with `edit` applied to the CSV's lines (line 1 the header); the CSV's path.
template <typename Edit>
std::string CopiedRun(const ExperimentRun& run, const std::string& folder, Edit edit) {
  const fs::path dir = fs::path(AnimationsDir()) / folder;
  fs::create_directories(dir);
  const fs::path csv = dir / fs::path(run.csv_path).filename();
  fs::copy_file(run.scenario_path, dir / fs::path(run.scenario_path).filename(),
                fs::copy_options::overwrite_existing);
  std::ifstream in(run.csv_path);
  std::ofstream out(csv);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) out << edit(number, line) << "\n";
  return csv.string();
}

/// `line` with its cell `column` (0-based) replaced by `value`.
std::string WithCell(const std::string& line, int column, const std::string& value) {
  std::vector<std::string> cells;
  std::stringstream fields(line);
  for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
  cells.at(column) = value;
  std::string joined;
  for (const std::string& cell : cells) joined += (joined.empty() ? "" : ",") + cell;
  return joined;
}

TEST(RunAnimationTest, ScenarioBesideTheCsv) {
  EXPECT_EQ(RunAnimation::ScenarioPathFor("out/fig8.csv"), "out/fig8.scenario.yaml");
}

TEST(RunAnimationTest, PlanarFramesFollowTheLoggedBaseJointsAndTool) {
  const AnimationScene scene = RunAnimation::Read(Fig8().csv_path);
  const LogTable log = LogTable::ReadCsv(Fig8().csv_path);
  EXPECT_TRUE(scene.planar);
  EXPECT_THAT(scene.title, HasSubstr("fig8: "));
  ASSERT_EQ(scene.bodies.size(), 4u);
  EXPECT_EQ(scene.bodies[3].name, "payload");
  ASSERT_EQ(static_cast<int>(scene.frames.size()), log.num_rows());
  for (int k = 0; k < log.num_rows(); k += 50) {
    const AnimationScene::Frame& frame = scene.frames[k];
    EXPECT_EQ(frame.t, log.at(k, "t"));
    const Eigen::Vector3d ee = Vec(frame.end_effector);
    EXPECT_NEAR(ee.x(), log.at(k, "ee_x"), RunAnimation::kEndEffectorTolerance);
    EXPECT_NEAR(ee.y(), log.at(k, "ee_y"), RunAnimation::kEndEffectorTolerance);
    EXPECT_NEAR(ee.z(), 0.0, 1e-12);
    const double theta = log.at(k, "theta_s");
    EXPECT_LT(
        (Vec(frame.poses[0].position) - Eigen::Vector3d(log.at(k, "x_s"), log.at(k, "y_s"), 0))
            .norm(),
        1e-12);
    EXPECT_NEAR(frame.poses[0].rotation[0], std::cos(theta / 2), 1e-12);
    EXPECT_NEAR(frame.poses[0].rotation[3], std::sin(theta / 2), 1e-12);
    EXPECT_DOUBLE_EQ(frame.tracking_error, std::hypot(log.at(k, "ee_x") - log.at(k, "ee_x_des"),
                                                      log.at(k, "ee_y") - log.at(k, "ee_y_des")));
    // The point mass sits on the tool until its release at 0.5 s, then flies off.
    const double apart = (Vec(frame.poses[3].position) - ee).norm();
    if (frame.t < 0.5) {
      EXPECT_LT(apart, 1e-9) << "t = " << frame.t;
    }
  }
  EXPECT_GT(
      (Vec(scene.frames.back().poses[3].position) - Vec(scene.frames.back().end_effector)).norm(),
      1e-3);
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_NEAR(scene.obstacles[0].centre[0], 1.8210853608370117, 1e-15);
  EXPECT_EQ(scene.obstacles[0].radius, 0.08);
  ASSERT_EQ(scene.markers.size(), 3u);  // arc, line, release
  EXPECT_EQ(scene.markers[0].name, "arc");
  EXPECT_EQ(scene.markers[0].t, 3.0);
  EXPECT_EQ(scene.markers[2].name, "release");
  EXPECT_EQ(scene.markers[2].t, 0.5);
}

TEST(RunAnimationTest, SpatialFramesFollowTheLoggedBaseQuaternionAndTool) {
  const AnimationScene scene = RunAnimation::Read(Ets7().csv_path);
  const LogTable log = LogTable::ReadCsv(Ets7().csv_path);
  EXPECT_FALSE(scene.planar);
  ASSERT_EQ(scene.bodies.size(), 8u);  // base, 6 links, the target
  EXPECT_EQ(scene.bodies[7].name, "target");
  ASSERT_EQ(static_cast<int>(scene.frames.size()), log.num_rows());
  for (int k = 0; k < log.num_rows(); k += 100) {
    const AnimationScene::Frame& frame = scene.frames[k];
    const Eigen::Vector3d logged(log.at(k, "ee_x"), log.at(k, "ee_y"), log.at(k, "ee_z"));
    EXPECT_LE((Vec(frame.end_effector) - logged).norm(), RunAnimation::kEndEffectorTolerance);
    const Eigen::Vector4d q(log.at(k, "qw_s"), log.at(k, "qx_s"), log.at(k, "qy_s"),
                            log.at(k, "qz_s"));
    const Eigen::Vector4d drawn(frame.poses[0].rotation.data());
    EXPECT_NEAR(std::abs(drawn.dot(q.normalized())), 1.0, 1e-12);  // q and -q: one rotation
    const Eigen::Vector3d base(log.at(k, "x_s"), log.at(k, "y_s"), log.at(k, "z_s"));
    EXPECT_LT((Vec(frame.poses[0].position) - base).norm(), 1e-12);
  }
  // The chaser drifts and turns as the arm moves.
  const Eigen::Vector3d drift =
      Vec(scene.frames.back().poses[0].position) - Vec(scene.frames.front().poses[0].position);
  EXPECT_GT(drift.norm(), 1e-4);
  EXPECT_EQ(scene.markers.back().name, "release");
  EXPECT_EQ(scene.markers.back().t, 2.0);
}

TEST(RunAnimationTest, JsonCarriesTheBodiesFramesAndMarkers) {
  const AnimationScene scene = RunAnimation::Read(Ets7().csv_path);
  const JsonValue json = JsonReader::Parse(AnimationJson::Write(scene, 60));
  EXPECT_FALSE(json["planar"].boolean);
  EXPECT_EQ(json["bodies"].items.size(), 8u);
  EXPECT_EQ(json["bodies"][0]["name"].text, "base");
  EXPECT_EQ(json["bodies"][7]["name"].text, "target");
  EXPECT_EQ(json["frames_in_run"].number, static_cast<double>(scene.frames.size()));
  const size_t kept = json["t"].items.size();
  // 3 s at no more than 60 Hz: every 17th 1 ms row (16.7 ms apart at least), and the last.
  EXPECT_EQ(kept, 3000 / 17 + 2);
  EXPECT_EQ(json["poses"][0].items.size(), 8 * 7u);
  EXPECT_EQ(json["visible"][0].text, "11111111");
  EXPECT_EQ(json["obstacles"][0]["r"].number, 0.05);
  EXPECT_EQ(json["markers"].items.back()["name"].text, "release");
  EXPECT_NEAR(json["t"].items.back().number, scene.frames.back().t, 1e-6);
}

TEST(RunAnimationTest, ARowOffTheKinematicsIsNamedByFileLineAndTime) {
  const std::string csv = CopiedRun(Fig8(), "tampered", [](int number, const std::string& line) {
    return number == 7 ? WithCell(line, 1, "1.5000001") : line;  // ee_x at t = 0.005 s
  });
  try {
    RunAnimation::Read(csv);
    FAIL() << "accepted a tampered ee_x";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), csv);
    EXPECT_THAT(e.message(), HasSubstr("line 7 (t = 0.005 s): the task position by forward "
                                       "kinematics of the logged base pose and joint angles"));
    EXPECT_THAT(e.message(), HasSubstr("more than 1e-09 m"));
    EXPECT_THAT(e.message(), HasSubstr("scenario 'fig8' (robot 'paper')"));
  }
}

TEST(RunAnimationTest, AScenarioOfAnotherTaskPointFailsAtTheFirstRow) {
  Scenario scenario = testing::ShippedScenario("fig8");
  scenario.task.offset_position = Eigen::Vector3d(0.01, 0, 0);
  const LogTable log = LogTable::ReadCsv(Fig8().csv_path);
  try {
    RunAnimation::FromLog(scenario, LoadScenarioRobot(scenario), log, "fig8.csv");
    FAIL() << "accepted a task point 1 cm off";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fig8.csv: line 2 (t = 0 s)"));
    EXPECT_THAT(e.what(), HasSubstr(" m apart, more than 1e-09 m"));
  }
}

TEST(RunAnimationTest, MissingFilesAreNamed) {
  try {
    RunAnimation::Read(AnimationsDir() + "/nosuch.csv");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), AnimationsDir() + "/nosuch.csv");
    EXPECT_THAT(e.message(), HasSubstr("no such file"));
  }
  const fs::path lonely = fs::path(AnimationsDir()) / "lonely";
  fs::create_directories(lonely);
  fs::copy_file(Fig8().csv_path, lonely / "fig8.csv", fs::copy_options::overwrite_existing);
  try {
    RunAnimation::Read((lonely / "fig8.csv").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (lonely / "fig8.scenario.yaml").string());
    EXPECT_THAT(e.message(), HasSubstr("no such file (`iac run` writes it beside"));
  }
}

TEST(RunAnimationTest, ABadCsvRowIsNamedByLogTable) {
  const std::string csv = CopiedRun(Fig8(), "short_row", [](int number, const std::string& line) {
    return number == 4 ? std::string("0.002,1") : line;
  });
  EXPECT_THROW(
      {
        try {
          RunAnimation::Read(csv);
        } catch (const std::invalid_argument& e) {
          EXPECT_THAT(e.what(), HasSubstr(csv + "' line 4"));
          throw;
        }
      },
      std::invalid_argument);
}

TEST(RunAnimationTest, ANonFiniteRowEndsTheFrames) {
  const std::string csv = CopiedRun(Fig8(), "diverged", [](int number, const std::string& line) {
    return number == 5 ? WithCell(line, 1, "nan") : line;
  });
  EXPECT_EQ(RunAnimation::Read(csv).frames.size(), 3u);
}

}  // namespace
}  // namespace iac
