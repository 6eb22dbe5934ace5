#include "diagrams/sweep/sweep_reader.h"

#include <filesystem>
#include <fstream>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/scenario/shipped_scenarios.h"
#include "diagrams/yaml/input_error.h"
#include "tests/diagrams/yaml/malformed_yaml.h"
#include "tests/scratch_dir.h"

namespace iac {
namespace {

using ::testing::HasSubstr;

SweepPlan ReadSweep(const std::string& text, const std::string& directory = ".") {
  return SweepReader::ReadText(text, "test.yaml", directory);
}

TEST(SweepReaderTest, TheShippedPayloadSweepIsLawTimesAdaptationTimesThirteenMasses) {
  const SweepPlan plan = SweepReader::ReadFile(ShippedScenarioDirectory() + "/sweeps/payload.yaml");
  EXPECT_EQ(plan.spec().name, "payload");
  EXPECT_EQ(plan.size(), 2 * 2 * 13);
  EXPECT_EQ(plan.keys(),
            (std::vector<std::string>{"controller.law", "adaptation.kind", "payloads[0].mass"}));
  EXPECT_EQ(plan.spec().grid[2].labels.front(), "0");
  EXPECT_EQ(plan.spec().grid[2].labels.back(), "600");
  EXPECT_EQ(plan.spec().retention, SweepSpec::Retention::kNone);
  EXPECT_EQ(plan.base().name, "fig4");
  const Scenario last = plan.ScenarioOf(plan.Point(plan.size() - 1));
  EXPECT_EQ(last.controller.law, ControlLaw::kExtended);
  EXPECT_EQ(last.adaptation.kind, AdaptationKind::kIntegrated);
  EXPECT_EQ(last.payloads[0].mass, 600.0);
}

TEST(SweepReaderTest, SetValuesAndOldFlatKeysApplyToEveryRun) {
  const SweepPlan plan = ReadSweep(
      "base: fig4\nset: {t_end: 0.5, 'controller.gains.kp[1]': 5}\n"
      "grid: {k0: [10, 100]}\nretention: failed\n");
  EXPECT_EQ(plan.spec().name, "test");  // the file's stem
  EXPECT_EQ(plan.base().duration, 0.5);
  EXPECT_EQ(plan.base().controller.kp, Eigen::Vector2d(4, 5));  // from the default [4, 4]
  EXPECT_EQ(plan.keys(), std::vector<std::string>{"k0"});
  EXPECT_EQ(plan.ScenarioOf(plan.Point(1)).adaptation.k0, 100.0);
  EXPECT_EQ(plan.ScenarioOf(plan.Point(1)).duration, 0.5);
  EXPECT_EQ(plan.spec().retention, SweepSpec::Retention::kFailed);
}

TEST(SweepReaderTest, RandomDrawsHaveSamplesSeedAndDistributions) {
  const SweepPlan plan = ReadSweep(
      "name: robust\nbase: fig4\nrandom:\n  samples: 8\n  seed: 18446744073709551615\n"
      "  draws:\n    payloads[0].mass: {normal: {mean: 200, sd: 50, min: 0}}\n"
      "    adaptation.k0: {log_uniform: [10, 1000]}\n");
  EXPECT_EQ(plan.spec().name, "robust");
  EXPECT_EQ(plan.size(), 8);
  EXPECT_EQ(plan.spec().seed, 18446744073709551615ull);
  ASSERT_EQ(plan.spec().draws.size(), 2u);
  EXPECT_EQ(plan.spec().draws[0].distribution.Text(), "normal(200, 50) on [0, inf]");
  EXPECT_EQ(plan.spec().draws[1].distribution.Text(), "log-uniform on [10, 1000]");
}

TEST(SweepReaderTest, ASweepOfMoreRunsThanAllowedIsRejectedBeforeAnyRunIsRead) {
  const std::string text = "base: fig4\ngrid: {k0: [10, 100]}\nrandom: {samples: 2}\n";
  EXPECT_EQ(SweepReader::ReadText(text, "test.yaml", ".", PathPolicy{}, 4).size(), 4);
  try {
    SweepReader::ReadText(text, "test.yaml", ".", PathPolicy{}, 3);
    FAIL() << "4 runs accepted with at most 3";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_THAT(e.message(), HasSubstr("more than 3 runs"));
  }
  EXPECT_THROW(SweepReader::ReadText(text, "test.yaml", ".", PathPolicy{}, 0),
               std::invalid_argument);
  EXPECT_THROW(
      SweepReader::ReadText(text, "test.yaml", ".", PathPolicy{}, SweepReader::kMaxRuns + 1),
      std::invalid_argument);
}

TEST(SweepReaderTest, ABaseFileIsReadRelativeToTheSweepFile) {
  static const iac::testing::ScratchDir dir("sweep_reader_base");
  std::filesystem::create_directories(dir.path() / "mine");
  std::filesystem::copy_file(ShippedScenarioDirectory() + "/fig2.yaml",
                             dir.path() / "mine" / "plain.yaml");
  const SweepPlan plan =
      ReadSweep("base: mine/plain.yaml\ngrid: {duration: [1, 2]}\n", dir.path().string());
  EXPECT_EQ(plan.base().name, "fig2");  // the file names itself
  EXPECT_EQ(plan.size(), 2);
}

using Malformed = testing::MalformedYaml;

class SweepReaderMalformedTest : public ::testing::TestWithParam<Malformed> {};

TEST_P(SweepReaderMalformedTest, NamesThePositionTheKeyAndWhatWasExpected) {
  const Malformed& m = GetParam();
  try {
    ReadSweep(m.text);
    FAIL() << "accepted:\n" << m.text;
  } catch (const InputError& e) {
    testing::ExpectErrorAsListed(e, m);
  }
}

const std::string kBase = "base: fig4\n";
/// A random section with one draw of `duration`.
std::string Draw(const std::string& distribution) {
  return kBase + "random:\n  samples: 3\n  draws:\n    duration: " + distribution + "\n";
}

const Malformed kMalformedSweeps[] = {
    {"unknown_top_key", "bsae: fig4\n", 1, 1, "bsae",
     "unknown key 'bsae'; valid keys: name, description, base, set, grid, random, retention"},
    {"missing_base", "grid: {duration: [1]}\n", 1, 1, "", "missing required key 'base'"},
    {"unknown_base", "base: nosuch\ngrid: {duration: [1]}\n", 1, 7, "base",
     "unknown scenario 'nosuch'; shipped scenarios: "},
    {"base_outside_folder", "base: ../fig4.yaml\ngrid: {duration: [1]}\n", 1, 7, "base",
     "outside the sweep file's folder"},
    {"missing_base_file", "base: none.yaml\ngrid: {duration: [1]}\n", 1, 7, "base",
     "cannot read the scenario file"},
    {"base_name_too_long", "base: " + std::string(300, 'a') + ".yaml\ngrid: {duration: [1]}\n", 1,
     7, "base", "cannot resolve 'aaa"},
    {"nothing_dispersed", kBase, 1, 1, "", "a sweep needs a grid, random draws or both"},
    {"grid_value_not_a_list", kBase + "grid:\n  duration: 5\n", 3, 13, "grid.duration",
     "expected a sequence"},
    {"grid_empty_list", kBase + "grid:\n  duration: []\n", 3, 13, "grid.duration",
     "at least 1 item"},
    {"grid_empty", kBase + "grid: {}\n", 2, 7, "grid", "at least one key path"},
    {"unknown_key_path", kBase + "grid:\n  controller.gain: [1]\n", 3, 3, "grid.controller.gain",
     "unknown key 'gain' in 'controller' (did you mean 'gains'?); valid keys: law"},
    {"unknown_first_key", kBase + "grid:\n  controler.law: [paper]\n", 3, 3, "grid.controler.law",
     "unknown key 'controler' (did you mean 'controller'?)"},
    {"malformed_key_path", kBase + "grid:\n  'payloads[x].mass': [1]\n", 3, 3,
     "grid.payloads[x].mass", "expected a key path like controller.gains.kp[1]"},
    {"index_past_the_end", kBase + "grid:\n  payloads[3].mass: [1]\n", 3, 3,
     "grid.payloads[3].mass", "index 3 is past the end of 'payloads' (1 items)"},
    {"value_out_of_range", kBase + "grid:\n  payloads[0].mass: [0, -50]\n", 3, 25,
     "grid.payloads[0].mass[1]", "payloads[0].mass: expected a number >= 0, got -50"},
    {"value_not_a_choice", kBase + "grid:\n  controller.law: [paper, magic]\n", 3, 27,
     "grid.controller.law[1]", "controller.law: expected one of paper, extended, got 'magic'"},
    {"value_with_unknown_key", kBase + "grid:\n  payloads[0]: [{mas: 3}]\n", 3, 17,
     "grid.payloads[0][0]", "payloads[0].mas: unknown key 'mas' in 'payloads[0]'"},
    {"dispersed_twice_by_alias", kBase + "grid:\n  payload_mass: [1]\n  payloads[0].mass: [2]\n", 4,
     3, "grid.payloads[0].mass",
     "'payloads[0].mass' is dispersed already at 3:3 (as 'payload_mass')"},
    {"set_and_dispersed", kBase + "set:\n  duration: 1\ngrid: {t_end: [1]}\n", 4, 8, "grid.t_end",
     "'t_end' is set already at 3:3 (as 'duration')"},
    {"set_value_rejected", kBase + "set:\n  duration: -1\ngrid: {k0: [1]}\n", 3, 13, "set.duration",
     "duration: expected a number > 0, got -1"},
    {"values_that_do_not_fit_together",
     kBase + "grid:\n  path.segments[0].line.accel: [0.7]\n  path.segments[0].line.decel: [0.45]\n",
     3, 3, "grid", "run 0 (path.segments[0].line.accel = 0.7, path.segments[0].line.decel = 0.45)"},
    {"uniform_low_above_high", Draw("{uniform: [2, 1]}"), 5, 25, "random.draws.duration.uniform",
     "expected [low, high] with low < high, got [2, 1]"},
    {"uniform_low_outside_scenario", Draw("{uniform: [-1, 2]}"), 5, 15, "random.draws.duration",
     "duration: expected a number > 0, got -1"},
    {"normal_zero_sd", Draw("{normal: {mean: 1, sd: 0}}"), 5, 38, "random.draws.duration.normal.sd",
     "expected a number > 0, got 0"},
    {"normal_min_above_max", Draw("{normal: {mean: 1, sd: 1, min: 2, max: 1}}"), 5, 24,
     "random.draws.duration.normal", "expected min < max"},
    {"normal_without_probability", Draw("{normal: {mean: 0, sd: 1, min: 50, max: 60}}"), 5, 24,
     "random.draws.duration.normal", "min and max leave almost no probability"},
    {"normal_without_mean", Draw("{normal: {sd: 1}}"), 5, 24, "random.draws.duration.normal",
     "missing required key 'mean'"},
    {"log_uniform_not_positive", Draw("{log_uniform: [0, 1]}"), 5, 30,
     "random.draws.duration.log_uniform[0]", "expected a number > 0, got 0"},
    {"two_distributions", Draw("{uniform: [1, 2], normal: {mean: 1, sd: 1}}"), 5, 15,
     "random.draws.duration", "expected exactly one of uniform, normal or log_uniform"},
    {"unknown_distribution", Draw("{gauss: [1, 2]}"), 5, 16, "random.draws.duration.gauss",
     "unknown key 'gauss'"},
    {"samples_zero", kBase + "random:\n  samples: 0\n", 3, 12, "random.samples",
     "expected an integer >= 1, got 0"},
    {"samples_missing", kBase + "random:\n  seed: 3\n", 3, 3, "random",
     "missing required key 'samples'"},
    {"seed_negative", kBase + "random:\n  samples: 2\n  seed: -1\n", 4, 9, "random.seed",
     "expected an integer from 0 to 18446744073709551615, got '-1'"},
    {"retention_unknown", kBase + "random: {samples: 2}\nretention: some\n", 3, 12, "retention",
     "expected one of none, failed, all, got 'some'"},
    {"too_many_runs",
     kBase + "random: {samples: 1000000}\ngrid: {k0: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11]}\n", 1, 1,
     "", "more than 1000000 runs"},
    {"bad_syntax", kBase + "grid: [\n", 3, 1, "", "invalid YAML"},
    {"duplicate_key", kBase + "grid: {k0: [1]}\ngrid: {k0: [2]}\n", 3, 1, "grid",
     "duplicate key 'grid'"},
};

INSTANTIATE_TEST_SUITE_P(AllCases, SweepReaderMalformedTest, ::testing::ValuesIn(kMalformedSweeps),
                         [](const ::testing::TestParamInfo<Malformed>& param) {
                           return param.param.name;
                         });

}  // namespace
}  // namespace iac
