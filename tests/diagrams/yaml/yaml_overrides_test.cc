#include "diagrams/yaml/yaml_overrides.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_node.h"
#include "tests/diagrams/example_scenario.h"

namespace iac {
namespace {

using example::kController;
using example::Scenario;

/// Parses `yaml` as "test.yaml", applies `sets` and reads the example scenario.
Scenario ReadWith(const std::string& yaml, const std::vector<std::string>& sets,
                  const std::map<std::string, std::string>& aliases = {}) {
  YAML::Node tree = YamlNode::ParseText(yaml, "test.yaml");
  YamlOverrides overrides(aliases);
  for (const std::string& set : sets) overrides.Add(set);
  overrides.ApplyTo(tree);
  return example::ReadScenario(YamlNode(tree, "test.yaml"));
}

/// The InputError of Read, or a failure.
InputError ErrorOf(const std::string& yaml, const std::vector<std::string>& sets,
                   const std::map<std::string, std::string>& aliases = {}) {
  try {
    ReadWith(yaml, sets, aliases);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError("", 0, 0, "", "");
}

TEST(YamlOverridesTest, SetsExistingValuesAndCreatesMissingMaps) {
  const Scenario s = ReadWith("duration: 10\nspacecraft:\n" + kController,
                              {"duration=20", "spacecraft.mass=3", "name=fig2", "duration=30"});
  EXPECT_EQ(s.duration, 30.0);  // the last one wins
  EXPECT_EQ(s.spacecraft_mass, 3.0);
  EXPECT_EQ(s.name, "fig2");
  const Scenario t = ReadWith(
      kController, {"spacecraft.inertia=[[2, 0, 0], [0, 2, 0], [0, 0, 2]]", "spacecraft.mass=1e3"});
  EXPECT_EQ(t.inertia, 2 * Eigen::Matrix3d::Identity());
  EXPECT_EQ(t.spacecraft_mass, 1000.0);
}

TEST(YamlOverridesTest, IndexesIntoSequencesAndParsesValuesAsYaml) {
  const Scenario s = ReadWith(kController + "payloads: [{mass: 1}, {mass: 2}]\n",
                              {"controller.gains.kp[1]=7", "payloads[1].mass=5",
                               "payloads[0]={mass: 3, position: [1, 2, 3]}",
                               "controller.law=extended", "controller.gains.kv=[1, 2]"});
  EXPECT_EQ(s.controller.kp, Eigen::Vector2d(4, 7));
  EXPECT_EQ(s.controller.kv, Eigen::Vector2d(1, 2));
  EXPECT_EQ(s.controller.law, example::Law::kExtended);
  ASSERT_EQ(s.payloads.size(), 2u);
  EXPECT_EQ(s.payloads[0].mass, 3.0);
  EXPECT_EQ(s.payloads[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.payloads[1].mass, 5.0);
}

TEST(YamlOverridesTest, SetValuesAreCheckedLikeFileValuesAndReportedAsSet) {
  const InputError bound = ErrorOf(kController, {"duration=-3"});
  EXPECT_STREQ(bound.what(), "--set duration: expected a number > 0, got -3");
  EXPECT_EQ(bound.file(), "--set");
  EXPECT_EQ(bound.line(), 0);
  EXPECT_STREQ(ErrorOf(kController, {"payloads=[{mass: -1}]"}).what(),
               "--set payloads[0].mass: expected a number >= 0, got -1");
  EXPECT_STREQ(ErrorOf(kController, {"controller.gains.kp[0]=x"}).what(),
               "--set controller.gains.kp[0]: expected a number > 0, got 'x'");
  EXPECT_THAT(ErrorOf(kController, {"controller.gainz=1"}).what(),
              ::testing::StartsWith("--set controller.gainz: unknown key 'gainz' in 'controller' "
                                    "(did you mean 'gains'?)"));
  EXPECT_THAT(ErrorOf(kController, {"spacecraft.inertia=[[1, 0, 0], [0, 1, 0], [0, 0, 1]]"}).what(),
              ::testing::StartsWith("--set spacecraft: missing required key 'mass'"));
  // A file value next to a set one keeps its own position.
  EXPECT_STREQ(ErrorOf("spacecraft:\n  mass: -1\n" + kController, {"spacecraft.inertia=[]"}).what(),
               "test.yaml:2:9: spacecraft.mass: expected a number > 0, got -1");
}

TEST(YamlOverridesTest, PathsThatCannotBeSetNameThePath) {
  const auto what = [](const std::string& set) {
    return std::string(ErrorOf(kController + "payloads: [{mass: 1}]\n", {set}).what());
  };
  EXPECT_EQ(what("controller.gains.kp[2]=1"),
            "--set controller.gains.kp[2]: index 2 is past the end of 'controller.gains.kp' "
            "(2 items)");
  EXPECT_EQ(what("controller.law.x=1"),
            "--set controller.law.x: 'controller.law' is a scalar ('paper'), so it has no key 'x'");
  EXPECT_EQ(what("payloads.mass=1"),
            "--set payloads.mass: 'payloads' is a sequence, so it has no key 'mass'");
  EXPECT_EQ(what("controller[0]=1"),
            "--set controller[0]: 'controller' is a map, so it has no item [0]");
  EXPECT_EQ(what("spacecraft[0].mass=1"),
            "--set spacecraft[0].mass: 'spacecraft' does not exist, so it has no item [0]");
}

TEST(YamlOverridesTest, MalformedAssignmentsAreRejectedWhenAdded) {
  YamlOverrides overrides;
  const auto what = [&overrides](const std::string& set) {
    try {
      overrides.Add(set);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(what("duration"), "--set: expected KEY.PATH=VALUE, got 'duration'");
  for (const char* path : {"a..b", "[0]", "a[x]", "a[", "a]", "a.", "a[-1]", ""}) {
    EXPECT_EQ(
        what(std::string(path) + "=1"),
        "--set: expected a key path like gains.kp[1] before '=', got '" + std::string(path) + "'");
  }
  EXPECT_EQ(what("name="),
            "--set name: expected a value after '=' (write \"\" for an empty string)");
  EXPECT_THAT(
      what("kp=[1, 2"),
      ::testing::StartsWith("--set kp: invalid value '[1, 2': invalid YAML: end of sequence "
                            "flow not found"));
  EXPECT_THAT(what("gains={kp: 1, kp: 2}"),
              ::testing::HasSubstr("duplicate key 'kp' (first at 1:2)"));
  EXPECT_EQ(what(" duration = 5 "), "no error");  // spaces around the path are trimmed
}

TEST(YamlOverridesTest, AliasesRewriteOldFlatKeys) {
  const std::map<std::string, std::string> aliases = {
      {"t_end", "duration"}, {"kp", "controller.gains.kp"}, {"k", "nowhere"}};
  const Scenario s = ReadWith(kController, {"t_end=20", "kp[0]=9", "kp[1]=8"}, aliases);
  EXPECT_EQ(s.duration, 20.0);
  EXPECT_EQ(s.controller.kp, Eigen::Vector2d(9, 8));  // "k" did not match "kp"
  EXPECT_STREQ(ErrorOf(kController, {"t_end=0"}, aliases).what(),
               "--set duration: expected a number > 0, got 0");
}

TEST(YamlOverridesTest, EachTreeGetsItsOwnCopyOfTheValue) {
  YamlOverrides overrides;
  overrides.Add("gains={kp: [1, 2]}");
  YAML::Node a = YamlNode::ParseText("x: 1\n", "a");
  YAML::Node b;  // an empty tree becomes a map
  overrides.ApplyTo(a);
  overrides.ApplyTo(b);
  a["gains"]["kp"][0] = 5;
  EXPECT_EQ(b["gains"]["kp"][0].Scalar(), "1");
  EXPECT_TRUE(b["gains"].Mark().is_null());  // set nodes have no mark
  EXPECT_EQ(a["x"].Scalar(), "1");
}

TEST(YamlOverridesTest, TheDefaultsAreMadeOnlyWhenAnOverrideNeedsThemAndThenOnce) {
  int made = 0;
  const auto defaults = [&made] {
    ++made;
    return YAML::Load("gains: {kp: [4, 4], kv: [4, 4]}");
  };
  YamlOverrides plain;
  plain.Add("gains.kp=[1, 2]");
  plain.Add("k0=100");
  YAML::Node tree = YAML::Load("k0: 50");
  plain.ApplyTo(tree, defaults);
  EXPECT_EQ(made, 0);
  EXPECT_EQ(tree["gains"]["kp"][1].as<double>(), 2.0);
  YamlOverrides indexed;
  indexed.Add("gains.kp[1]=5");
  indexed.Add("gains.kv[0]=6");
  tree = YAML::Load("k0: 50");
  indexed.ApplyTo(tree, defaults);
  EXPECT_EQ(made, 1);
  EXPECT_EQ(tree["gains"]["kp"][0].as<double>(), 4.0);
  EXPECT_EQ(tree["gains"]["kp"][1].as<double>(), 5.0);
  EXPECT_EQ(tree["gains"]["kv"][0].as<double>(), 6.0);
  EXPECT_EQ(tree["gains"]["kv"][1].as<double>(), 4.0);
  tree = YAML::Load("gains: {kp: [1, 1], kv: [1, 1]}");  // the lists are there: no defaults
  indexed.ApplyTo(tree, defaults);
  EXPECT_EQ(made, 1);
  EXPECT_EQ(tree["gains"]["kp"][1].as<double>(), 5.0);
}

}  // namespace
}  // namespace iac
