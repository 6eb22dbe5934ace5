#include "diagrams/scenario/scenario_reader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "blocks/control/damped_least_squares.h"
#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/scenario/scenario_writer.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "diagrams/scenario/signal_groups.h"
#include "diagrams/yaml/input_error.h"
#include "plant/urdf/shipped_robots.h"
#include "tests/diagrams/shipped_scenario.h"
#include "tests/diagrams/yaml/malformed_yaml.h"
#include "tests/minimal_scenario.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using ::testing::HasSubstr;
using testing::ShippedScenario;

using testing::kMinimalScenario;  // a valid scenario of the paper's robot, the smallest

Scenario ReadScenario(const std::string& text, const std::vector<std::string>& sets = {}) {
  YamlOverrides overrides(ScenarioReader::Aliases());
  for (const std::string& set : sets) overrides.Add(set);
  return ScenarioReader::ReadText(text, "test.yaml", IAC_SOURCE_DIR "/scenarios", overrides);
}

TEST(ScenarioReaderTest, TheMinimalFileGetsEveryDefault) {
  const Scenario s = ReadScenario(kMinimalScenario);
  EXPECT_EQ(s.name, "scenario");
  EXPECT_EQ(s.robot.urdf, "paper");
  EXPECT_EQ(s.robot.initial_joints, Eigen::Vector2d::Zero());
  EXPECT_EQ(s.robot.initial_velocity, Eigen::VectorXd::Zero(5));
  EXPECT_EQ(s.task.kind, TaskKind::kPlanarPosition);
  EXPECT_EQ(s.controller.kp, Eigen::Vector2d(4, 4));  // the paper's Sec. VI gains
  EXPECT_EQ(s.controller.kv, Eigen::Vector2d(4, 4));
  EXPECT_EQ(s.controller.law, ControlLaw::kPaper);
  EXPECT_EQ(*s.controller.singular_threshold, DampedLeastSquares::Absolute().threshold);
  EXPECT_EQ(s.controller.q_rest, s.robot.initial_joints);
  EXPECT_EQ(s.adaptation.kind, AdaptationKind::kNone);
  EXPECT_EQ(s.adaptation.k0, 50.0);
  EXPECT_EQ(s.duration, 10.0);
  EXPECT_EQ(s.logging.signals, DefaultSignalGroups());
  EXPECT_EQ(s.path.segments.size(), 1u);
  EXPECT_EQ(s.path.segments[0].duration, 1.0);
}

TEST(ScenarioReaderTest, TheDefaultSignalsLeaveOutTheDiagnosticsThatComputeMoreAtEachRow) {
  const std::vector<std::string> costly = {"accelerations", "momentum", "loop_gain", "true_model",
                                           "innovation"};
  std::vector<std::string> rest;
  for (const std::string& group : SignalGroupNames()) {
    if (std::find(costly.begin(), costly.end(), group) == costly.end()) rest.push_back(group);
  }
  EXPECT_EQ(DefaultSignalGroups(), rest);  // every other group, in column order
  EXPECT_EQ(ReadScenario(kMinimalScenario, {"logging.signals=all"}).logging.signals,
            SignalGroupNames());
  EXPECT_EQ(ReadScenario(kMinimalScenario, {"logging.signals=default"}).logging.signals, rest);
  EXPECT_EQ(
      ReadScenario(kMinimalScenario, {"logging.signals=[loop_gain, tracking]"}).logging.signals,
      (std::vector<std::string>{"loop_gain", "tracking"}));
}

TEST(ScenarioReaderTest, EveryShippedScenarioLogsEveryGroup) {
  for (const std::string& name : ShippedScenarioNames()) {
    SCOPED_TRACE(name);
    EXPECT_EQ(ShippedScenario(name).logging.signals, SignalGroupNames());
  }
}

TEST(ScenarioReaderTest, TheExtendedLawHasItsOwnDampingDefaults) {
  const Scenario s = ReadScenario(kMinimalScenario, {"controller.law=extended"});
  EXPECT_EQ(*s.controller.singular_threshold, DampedLeastSquares::Relative().threshold);
  EXPECT_EQ(*s.controller.max_damping, DampedLeastSquares::Relative().max_damping);
}

TEST(ScenarioReaderTest, OldFlatKeysAreAliasesOfKeyPaths) {
  const Scenario s = ReadScenario(
      std::string(kMinimalScenario) + "payloads:\n  - {mass: 0}\n",
      {"t_end=2", "k0=100", "kp=[4, 5]", "payload_mass=300", "release_time=0.5", "law=extended",
       "adaptation=integrated", "plant=mujoco", "integrator=dopri5", "log_period=0.01"});
  EXPECT_EQ(s.duration, 2.0);
  EXPECT_EQ(s.adaptation.k0, 100.0);
  EXPECT_EQ(s.controller.kp, Eigen::Vector2d(4, 5));
  ASSERT_EQ(s.payloads.size(), 1u);
  EXPECT_EQ(s.payloads[0].mass, 300.0);
  EXPECT_EQ(*s.payloads[0].release_time, 0.5);
  EXPECT_EQ(s.controller.law, ControlLaw::kExtended);
  EXPECT_EQ(s.adaptation.kind, AdaptationKind::kIntegrated);
  EXPECT_EQ(s.plant, PlantEngine::kMujoco);
  EXPECT_EQ(s.integrator.integrator, IntegrationScheme::kDormandPrince54);
  EXPECT_EQ(s.logging.period, 0.01);
  // A key path that begins with an alias's name is a key path, not the alias.
  const Scenario t = ReadScenario(
      kMinimalScenario,
      {"adaptation.form=covariance", "plant.engine=mujoco", "integrator.scheme=dopri5"});
  EXPECT_EQ(t.adaptation.form, EstimatorForm::kCovariance);
  EXPECT_EQ(t.plant, PlantEngine::kMujoco);
  EXPECT_EQ(ReadScenario(kMinimalScenario, {"kp=9"}).controller.kp,
            Eigen::Vector2d(9, 9));  // every axis
}

// controller.model.engine defaults to the plant's engine, follows it when the plant's is
// changed, and is written back only where it differs from it.
TEST(ScenarioReaderTest, TheControllerModelEngineDefaultsToThePlants) {
  const Scenario plain = ReadScenario(kMinimalScenario, {});
  EXPECT_FALSE(plain.controller.model_engine.has_value());
  EXPECT_EQ(ControllerModelEngine(plain), PlantEngine::kSimbody);
  EXPECT_EQ(ControllerModelEngine(ReadScenario(kMinimalScenario, {"plant.engine=mujoco"})),
            PlantEngine::kMujoco);
  for (const char* plant : {"simbody", "mujoco"}) {
    for (const char* model : {"simbody", "mujoco"}) {
      const Scenario s = ReadScenario(
          kMinimalScenario,
          {std::string("plant.engine=") + plant, std::string("controller.model.engine=") + model});
      EXPECT_EQ(PlantEngineName(ControllerModelEngine(s)), std::string(model));
      const std::string text = WriteScenarioYaml(s);
      const Scenario again = ScenarioReader::ReadText(text, "shown.yaml", s.directory);
      EXPECT_EQ(ControllerModelEngine(again), ControllerModelEngine(s)) << plant << " " << model;
      EXPECT_EQ(WriteScenarioYaml(again), text);
      const bool written_back = YAML::Load(text)["controller"]["model"]["engine"].IsDefined();
      EXPECT_EQ(written_back, std::string(plant) != model) << plant << " " << model;
    }
  }
}

TEST(ScenarioReaderTest, AnIndexIntoADefaultedListStartsFromTheDefault) {
  EXPECT_EQ(ReadScenario(kMinimalScenario, {"controller.gains.kp[1]=5"}).controller.kp,
            Eigen::Vector2d(4, 5));
  const Scenario fig8 = ShippedScenario("fig8", {"payloads[0].release_time=~"});
  EXPECT_FALSE(fig8.payloads[0].release_time.has_value());  // ~: never released
  EXPECT_THROW(ReadScenario(kMinimalScenario, {"payloads[0].mass=3"}),
               InputError);  // no default payload
}

TEST(ScenarioReaderTest, EveryAliasNamesAKeyTheReaderKnows) {
  // Setting each alias to its value in fig8 (written by `iac show`) reads back unchanged.
  const Scenario fig8 = ShippedScenario("fig8");
  const YAML::Node resolved = YAML::Load(WriteScenarioYaml(fig8));
  const YamlOverrides lookup(ScenarioReader::Aliases());
  for (const auto& [alias, path] : ScenarioReader::Aliases()) {
    const YAML::Node value = lookup.Find(resolved, alias);
    ASSERT_TRUE(value.IsDefined()) << alias << " -> " << path;
    YAML::Emitter text;
    text << YAML::Flow << value;
    const Scenario again = ShippedScenario("fig8", {alias + "=" + text.c_str()});
    EXPECT_EQ(WriteScenarioYaml(again), WriteScenarioYaml(fig8)) << alias;
  }
}

TEST(ScenarioReaderTest, EveryShippedScenarioRoundTripsExactly) {
  const std::vector<std::string> names = ShippedScenarioNames();
  ASSERT_GE(names.size(), 10u);
  for (const std::string& name : names) {
    const Scenario s = ShippedScenario(name);
    EXPECT_EQ(s.name, name) << "a shipped file's name is its file's";
    EXPECT_FALSE(s.description.empty()) << name;
    const std::string text = WriteScenarioYaml(s);
    const Scenario again = ScenarioReader::ReadText(text, name + " (shown)", s.directory);
    EXPECT_EQ(WriteScenarioYaml(again), text) << name;
    EXPECT_EQ(again.path.start, s.path.start) << name;
    EXPECT_EQ(again.controller.kp, s.controller.kp) << name;
    EXPECT_EQ(again.adaptation.reset_period, s.adaptation.reset_period) << name;
  }
}

TEST(ScenarioReaderTest, APathWithoutStartStartsWhereTheTaskFrameIs) {
  const Scenario planar = ReadScenario(R"(robot:
  urdf: paper
  initial: {joints: [0.3, 2.0]}
path:
  segments:
    - line: {by: [0.1, -0.05], duration: 1}
    - line: {by: [0, 0.1], duration: 1}
)");
  const RobotModel paper = LoadScenarioRobot(planar);
  Eigen::VectorXd q = paper.DefaultQ();
  q.tail(2) << 0.3, 2.0;
  const Eigen::Vector3d tool =
      paper.base_pose().inverse() * paper.FramePose("tool", q).translation();
  EXPECT_EQ(planar.path.start, Eigen::Vector2d(tool.head<2>()));
  // `by` goes from where the path is.
  EXPECT_EQ(planar.path.segments[0].to, planar.path.start + Eigen::Vector2d(0.1, -0.05));
  EXPECT_EQ(planar.path.segments[1].to, planar.path.segments[0].to + Eigen::Vector2d(0, 0.1));
  // A pose task also starts at the task frame's attitude.
  const Scenario pose =
      ReadScenario(R"(robot: {urdf: ets7, initial: {joints: [0.1, 0.2, 0.3, 0, 0, 0]}}
task: {kind: pose}
path:
  segments:
    - hold: {duration: 1}
)");
  const RobotModel ets7 = LoadScenarioRobot(pose);
  Eigen::VectorXd q7 = ets7.DefaultQ();
  q7.tail(6) << 0.1, 0.2, 0.3, 0, 0, 0;
  const Eigen::Isometry3d X_WT = ets7.FramePose(ets7.end_effector_frame().name, q7);
  EXPECT_EQ(pose.path.start, Eigen::Vector3d(X_WT.translation()));
  const Eigen::Quaterniond attitude(pose.path.start_attitude[0], pose.path.start_attitude[1],
                                    pose.path.start_attitude[2], pose.path.start_attitude[3]);
  EXPECT_TRUE(attitude.toRotationMatrix().isApprox(X_WT.linear(), 1e-15));
  EXPECT_GE(pose.path.start_attitude[0], 0.0);
  // The resolved file states the start, and reads back to the same numbers.
  const std::string shown = WriteScenarioYaml(planar);
  EXPECT_EQ(WriteScenarioYaml(ScenarioReader::ReadText(shown, "shown.yaml", planar.directory)),
            shown);
  EXPECT_THAT(
      [] {
        ReadScenario(
            "robot: {urdf: paper}\npath:\n  segments:\n"
            "    - line: {to: [1, 1], by: [0, 1], duration: 1}\n");
      },
      ::testing::ThrowsMessage<InputError>(
          HasSubstr("test.yaml:4:13: path.segments[0].line: a line needs exactly one of to (where "
                    "it ends) or by (how far it goes)")));
}

TEST(ScenarioReaderTest, AMountBoltsTheArmOfAnyUrdfToASpacecraftOfTheScenario) {
  const std::string text = R"(robot:
  urdf: ../tests/data/world_fixed_arm.urdf
  mount:
    spacecraft: {mass: 500, inertia: [83.3, 83.3, 83.3], size: [1, 1.2, 0.8]}
    position: [0, 0, 0.5]
task: {kind: position}
path:
  segments:
    - hold: {duration: 1}
)";
  const PathPolicy any{true};
  const Scenario s = ScenarioReader::ReadText(text, "test.yaml", IAC_SOURCE_DIR "/scenarios",
                                              YamlOverrides(), any);
  ASSERT_TRUE(s.robot.mount.has_value());
  EXPECT_EQ(s.robot.mount->mass, 500.0);
  EXPECT_EQ(s.robot.mount->inertia, Eigen::Matrix3d(Eigen::Vector3d::Constant(83.3).asDiagonal()));
  EXPECT_EQ(s.robot.mount->size, Eigen::Vector3d(1, 1.2, 0.8));
  const RobotModel& robot = *s.loaded_robot.model;
  EXPECT_EQ(robot.base_kind(), BaseKind::kFree);
  EXPECT_EQ(robot.bodies()[0].name, "spacecraft");
  EXPECT_EQ(robot.bodies()[0].mass_properties.mass, 504.0);
  EXPECT_EQ(s.robot.initial_base.size(), 7);
  const std::string shown = WriteScenarioYaml(s);
  EXPECT_THAT(shown, HasSubstr("  mount:\n    spacecraft:\n      mass: 500\n"));
  EXPECT_EQ(WriteScenarioYaml(
                ScenarioReader::ReadText(shown, "shown.yaml", s.directory, YamlOverrides(), any)),
            shown);
  std::string planar_normal = text;
  planar_normal.replace(planar_normal.find("position: [0, 0, 0.5]"), 21,
                        "position: [0, 0, 0.5]\n    plane_normal: [0, 0, 1]");
  EXPECT_THAT(
      [&] {
        ScenarioReader::ReadText(planar_normal, "test.yaml", IAC_SOURCE_DIR "/scenarios",
                                 YamlOverrides(), any);
      },
      ::testing::ThrowsMessage<InputError>(
          HasSubstr("test.yaml:6:19: robot.mount.plane_normal: plane_normal needs base: planar")));
}

TEST(ScenarioReaderTest, PackagesNameMeshFoldersInsideTheScenariosFolder) {
  const std::string text = R"(robot:
  urdf: paper
  packages: {mine: sweeps, other: ../tests}
path:
  segments:
    - hold: {duration: 1}
)";
  EXPECT_THAT([&] { ReadScenario(text); },
              ::testing::ThrowsMessage<InputError>(HasSubstr(
                  "test.yaml:3:35: robot.packages.other: '../tests' is outside the scenario's "
                  "folder")));
  const Scenario s = ScenarioReader::ReadText(text, "test.yaml", IAC_SOURCE_DIR "/scenarios",
                                              YamlOverrides(), PathPolicy{true});
  EXPECT_EQ(s.robot.packages.at("mine"), "sweeps");
  EXPECT_EQ(s.robot.packages.at("other"), "../tests");
  const std::string shown = WriteScenarioYaml(s);
  EXPECT_THAT(shown, HasSubstr("  packages:\n    mine: sweeps\n    other: \"../tests\"\n"));
}

TEST(ScenarioReaderTest, AFileWithoutANameIsNamedAfterItself) {
  const testing::ScratchDir dir("scenario_reader");
  const std::string path = (dir.path() / "my-run.yaml").string();
  std::ofstream(path) << kMinimalScenario;
  EXPECT_EQ(ScenarioReader::ReadFile(path).name, "my-run");
}

TEST(ScenarioReaderTest, ARobotPathMustStayInTheScenariosFolder) {
  std::string text = kMinimalScenario;
  text.replace(text.find("paper"), 5, "../robots/paper.urdf");
  EXPECT_THROW(ScenarioReader::ReadText(text, "test.yaml", IAC_SOURCE_DIR "/scenarios"),
               InputError);
  const Scenario s = ScenarioReader::ReadText(text, "test.yaml", IAC_SOURCE_DIR "/scenarios",
                                              YamlOverrides(), PathPolicy{true});
  EXPECT_EQ(s.robot.urdf, "../robots/paper.urdf");
}

using Malformed = testing::MalformedYaml;

class ScenarioReaderMalformedTest : public ::testing::TestWithParam<Malformed> {};

TEST_P(ScenarioReaderMalformedTest, NamesThePositionTheKeyAndWhatWasExpected) {
  const Malformed& m = GetParam();
  try {
    ReadScenario(m.text);
    FAIL() << "accepted:\n" << m.text;
  } catch (const InputError& e) {
    testing::ExpectErrorAsListed(e, m);
  }
}

/// kMinimalScenario's robot and path with `extra` appended.
std::string With(const std::string& extra) { return kMinimalScenario + extra; }

/// kMinimalScenario with the segment list replaced by `segments` (lines at 4 spaces).
std::string WithSegments(const std::string& segments) {
  return "robot:\n  urdf: paper\npath:\n  start: [1.5, 1.7320508075688772]\n  segments:\n" +
         segments;
}

/// The ETS-VII on a pose task with `path` (its start at the tool's pose at q = 0).
std::string Ets7(const std::string& path) {
  return "robot:\n  urdf: ets7\ntask:\n  kind: pose\npath:\n" + path;
}

const Malformed kMalformedScenarios[] = {
    {"unknown_top_key", With("colour: red\n"), 7, 1, "colour",
     "unknown key 'colour'; valid keys: name, description, robot"},
    {"unknown_key_lists_valid", With("controller:\n  gain: 1\n"), 8, 3, "controller.gain",
     "(did you mean 'gains'?); valid keys: law, extended_form, gains"},
    {"duration_not_number", With("duration: fast\n"), 7, 11, "duration", "expected a number"},
    {"duration_negative", With("duration: -1\n"), 7, 11, "duration", "> 0"},
    {"duration_zero", With("duration: 0\n"), 7, 11, "duration", "> 0"},
    {"payload_negative_mass", With("payloads:\n  - {mass: -5}\n"), 8, 12, "payloads[0].mass",
     ">= 0"},
    {"payload_without_mass", With("payloads:\n  - {name: box}\n"), 8, 5, "payloads[0]", "mass"},
    {"payload_unknown_frame", With("payloads:\n  - {mass: 5, frame: hand}\n"), 8, 22,
     "payloads[0].frame", "hand"},
    {"payloads_same_name", With("payloads:\n  - {mass: 5}\n  - {mass: 6}\n"), 9, 5, "payloads[1]",
     "two payloads are named 'payload'"},
    {"empty_segments", WithSegments("    []\n"), 6, 5, "path.segments", "at least 1"},
    {"missing_path", "robot:\n  urdf: paper\n", 1, 1, "", "path"},
    {"missing_robot", "path:\n  start: [0, 0]\n", 1, 1, "", "robot"},
    {"unknown_robot", "robot:\n  urdf: nosuch\n", 2, 9, "robot.urdf", "nosuch"},
    {"bad_syntax", "robot: [paper\n", 2, 1, "", "invalid YAML"},
    {"duplicate_key", With("duration: 1\nduration: 2\n"), 8, 1, "duration",
     "duplicate key 'duration' (first at 7:1)"},
    {"tab_indentation", "robot:\n\turdf: paper\n", 2, 1, "", "tab character in the indentation"},
    {"kp_wrong_size", With("controller:\n  gains: {kp: [1, 2, 3]}\n"), 8, 15, "controller.gains.kp",
     "2 numbers"},
    {"kp_negative_item", With("controller:\n  gains: {kp: [4, -1]}\n"), 8, 19,
     "controller.gains.kp[1]", ">= 0"},
    {"law_unknown", With("controller:\n  law: magic\n"), 8, 8, "controller.law", "paper, extended"},
    {"controller_not_map", With("controller: 5\n"), 7, 13, "controller", "a map"},
    {"adaptation_kind_unknown", With("adaptation:\n  kind: sometimes\n"), 8, 9, "adaptation.kind",
     "none, integrated"},
    {"estimator_form_unknown", With("adaptation:\n  form: bogus\n"), 8, 9, "adaptation.form",
     "information"},
    {"k0_zero", With("adaptation:\n  k0: 0\n"), 8, 7, "adaptation.k0", "> 0"},
    {"reset_time_negative", With("adaptation:\n  reset_times: [1, -1]\n"), 8, 20,
     "adaptation.reset_times[1]", "> 0"},
    {"integrator_unknown", With("integrator:\n  scheme: euler\n"), 8, 11, "integrator.scheme",
     "rk4, dopri5"},
    {"step_longer_than_sample", With("integrator:\n  fixed_step: 0.01\n"), 1, 1, "",
     "must be <= controller.sample_period"},
    {"max_step_below_min", With("integrator:\n  min_step: 0.1\n  max_step: 0.01\n"), 8, 3,
     "integrator", "max_step must be >= min_step"},
    {"logging_signal_unknown", With("logging:\n  signals: [tracking, colours]\n"), 8, 23,
     "logging.signals[1]", "tracking"},
    {"logging_signals_unknown_set", With("logging:\n  signals: everything\n"), 8, 12,
     "logging.signals", "all, default"},
    {"logging_period_zero", With("logging:\n  period: 0\n"), 8, 11, "logging.period", "> 0"},
    {"segment_two_kinds",
     WithSegments("    - line: {to: [1.6, 1.8], duration: 1}\n      hold: {duration: 1}\n"), 6, 7,
     "path.segments[0]", "exactly one of line, arc or hold"},
    {"segment_empty", WithSegments("    - {}\n"), 6, 7, "path.segments[0]",
     "exactly one of line, arc or hold"},
    {"segment_unknown_kind", WithSegments("    - spiral: {duration: 1}\n"), 6, 7,
     "path.segments[0].spiral", "unknown key 'spiral'"},
    {"line_without_duration", WithSegments("    - line: {to: [1.6, 1.8]}\n"), 6, 13,
     "path.segments[0].line", "duration"},
    {"line_accel_decel",
     WithSegments("    - line: {to: [1.6, 1.8], duration: 1, accel: 0.7, "
                  "decel: 0.7}\n"),
     6, 13, "path.segments[0].line", "accel + decel must be <= 1"},
    {"line_from_elsewhere",
     WithSegments("    - line: {from: [0, 0], to: [1.6, 1.8], duration: 1}\n"), 6, 7,
     "path.segments[0]", "'from' is"},
    {"arc_zero_sweep", WithSegments("    - arc: {center: [1.6, 1.8], sweep: 0, duration: 1}\n"), 6,
     40, "path.segments[0].arc.sweep", "nonzero"},
    {"arc_at_its_centre",
     WithSegments("    - arc: {center: [1.5, 1.7320508075688772], sweep: 1, duration: 1}\n"), 6, 7,
     "path.segments[0]", "radius must be finite and > 0 m"},
    {"start_wrong_size", "robot:\n  urdf: paper\npath:\n  start: [1, 2, 3]\n", 4, 10, "path.start",
     "2 numbers"},
    {"attitude_on_planar_task", WithSegments("    - hold: {duration: 1, attitude: [1, 0, 0, 0]}\n"),
     6, 37, "path.segments[0].hold.attitude", "pose task"},
    {"task_kind_unknown", With("task:\n  kind: cube\n"), 8, 9, "task.kind", "planar_position"},
    {"task_frame_unknown", With("task:\n  frame: nose\n"), 8, 10, "task.frame", "nose"},
    {"initial_joints_wrong_size", "robot:\n  urdf: paper\n  initial: {joints: [0]}\n", 3, 21,
     "robot.initial.joints", "2 numbers"},
    {"base_mass_negative", "robot:\n  urdf: paper\n  base: {mass: -5}\n", 3, 16, "robot.base.mass",
     "> 0"},
    {"obstacle_radius_zero", With("  obstacles:\n    - {center: [1, 1], radius: 0}\n"), 8, 32,
     "path.obstacles[0].radius", "> 0"},
    {"divergence_error_zero", With("divergence: {error: 0}\n"), 7, 21, "divergence.error", "> 0"},
    {"engine_unknown", With("plant: {engine: ode}\n"), 7, 17, "plant.engine", "simbody, mujoco"},
    {"model_engine_unknown", With("controller:\n  model: {engine: ode}\n"), 8, 19,
     "controller.model.engine", "simbody, mujoco"},
    {"q_rest_wrong_size", With("controller:\n  null_space: {q_rest: [0, 0, 0]}\n"), 8, 24,
     "controller.null_space.q_rest", "2 numbers"},
    {"name_escapes_folder", With("name: ../evil\n"), 7, 7, "name", "file name"},
    {"too_few_joints_for_pose",
     "robot:\n  urdf: paper\ntask:\n  kind: pose\npath:\n  start: [0, 0, 0]\n  segments:\n"
     "    - hold: {duration: 1}\n",
     4, 3, "task", "the arm has 2, the pose task 6"},
    {"quaternion_not_unit",
     Ets7("  start: [0, 0, 0]\n  start_attitude: [1, 1, 0, 0]\n  segments:\n    - hold: "
          "{duration: 1}\n"),
     7, 19, "path.start_attitude", "unit quaternion"},
};

INSTANTIATE_TEST_SUITE_P(AllCases, ScenarioReaderMalformedTest,
                         ::testing::ValuesIn(kMalformedScenarios),
                         [](const ::testing::TestParamInfo<Malformed>& param) {
                           return param.param.name;
                         });

}  // namespace
}  // namespace iac
