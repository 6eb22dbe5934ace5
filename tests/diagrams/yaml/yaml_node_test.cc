#include "diagrams/yaml/yaml_node.h"

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/diagrams/example_scenario.h"

namespace iac {
namespace {

using example::kController;
using example::ReadScenarioText;

/// One malformed input: where the error must be and words its message must contain.
struct Malformed {
  const char* name;
  std::string yaml;
  int line;
  int column;
  std::string path;
  std::vector<std::string> words;
};

std::ostream& operator<<(std::ostream& out, const Malformed& c) { return out << c.name; }

std::vector<Malformed> KeysAndTypes() {
  // clang-format off
  return {
      // Unknown keys at several depths, with suggestions.
      {"unknown_root_key", "durration: 10\n" + kController, 1, 1, "durration",
       {"unknown key 'durration' (did you mean 'duration'?); ",
        "valid keys: name, duration, steps, adapt, controller, spacecraft, payloads"}},
      {"unknown_key_depth_2", "controller:\n  law: paper\n  gain: {}\n", 3, 3, "controller.gain",
       {"unknown key 'gain' in 'controller'", "did you mean 'gains'",
        "valid keys: law, gains, sample_period"}},
      {"unknown_key_depth_3",
       "controller:\n  law: paper\n  gains:\n    kp: [4, 4]\n    kv: [4, 4]\n    ki: [1, 1]\n",
       6, 5, "controller.gains.ki", {"unknown key 'ki' in 'controller.gains'; valid keys: kp, kv"}},
      {"unknown_key_in_item", kController + "payloads:\n  - mass: 1\n    mas: 2\n", 6, 5,
       "payloads[0].mas", {"unknown key 'mas' in 'payloads[0]'", "did you mean 'mass'"}},
      // Missing required keys: at the map, listing the valid keys.
      {"missing_key", "controller:\n  gains: {kp: [4, 4], kv: [4, 4]}\n", 2, 3, "controller",
       {"missing required key 'law'; valid keys: law, gains, sample_period"}},
      {"missing_root_key", "name: x\n", 1, 1, "", {"missing required key 'controller'"}},
      // Wrong node types.
      {"map_for_string", "name: {a: 1}\n", 1, 7, "name", {"expected a string, got a map"}},
      {"sequence_for_map", "controller: [1, 2]\n", 1, 13, "controller",
       {"expected a map, got a sequence"}},
      {"scalar_for_map", "controller: paper\n", 1, 13, "controller",
       {"expected a map, got the scalar 'paper'"}},
      {"sequence_root", "- 1\n- 2\n", 1, 1, "", {"expected a map, got a sequence"}},
      {"scalar_root", "hello\n", 1, 1, "", {"expected a map, got the scalar 'hello'"}},
      {"non_scalar_key", "? [a, b]\n: 1\n", 1, 3, "", {"expected a key name, got a sequence"}},
  };
  // clang-format on
}

std::vector<Malformed> Scalars() {
  // clang-format off
  return {
      // Numbers: not numbers, out of bounds, not finite.
      {"text_for_number", "duration: ten\n", 1, 11, "duration",
       {"expected a number > 0, got 'ten'"}},
      {"negative_number", "duration: -3\n", 1, 11, "duration", {"expected a number > 0, got -3"}},
      {"zero_for_positive", "duration: 0\n", 1, 11, "duration", {"expected a number > 0, got 0"}},
      {"infinity", "duration: .inf\n", 1, 11, "duration",
       {"expected a finite number > 0, got .inf"}},
      {"not_a_number", "duration: .nan\n", 1, 11, "duration", {"finite number", "got .nan"}},
      {"overflow", "duration: 1e999\n", 1, 11, "duration",
       {"expected a number within the range of a double, got 1e999"}},
      {"hexadecimal", "duration: 0x10\n", 1, 11, "duration", {"expected a number", "'0x10'"}},
      {"quoted_number", "duration: \"10\"\n", 1, 11, "duration",
       {"expected a number > 0, got the string '10' (remove the quotes)"}},
      {"empty_value_at_key", "duration:\nname: x\n", 1, 1, "duration",
       {"expected a number > 0, got an empty value"}},
      {"fraction_for_integer", "steps: 2.5\n", 1, 8, "steps",
       {"expected an integer >= 1, got 2.5"}},
      {"integer_below_bound", "steps: 0\n", 1, 8, "steps", {"expected an integer >= 1, got 0"}},
      {"yes_for_bool", "adapt: yes\n", 1, 8, "adapt", {"expected true or false, got 'yes'"}},
      {"quoted_bool", "adapt: \"true\"\n", 1, 8, "adapt",
       {"expected true or false, got the string 'true'"}},
      {"negative_mass", kController + "payloads:\n  - mass: -1\n", 5, 11, "payloads[0].mass",
       {"expected a number >= 0, got -1"}},
      {"zero_spacecraft_mass", kController + "spacecraft:\n  mass: 0\n", 5, 9, "spacecraft.mass",
       {"expected a number > 0, got 0"}},
      // Choices.
      {"unknown_choice", "controller:\n  law: papr\n", 2, 8, "controller.law",
       {"expected one of paper, extended, got 'papr' (did you mean 'paper'?)"}},
      {"map_for_choice", "controller:\n  law: {a: 1}\n", 2, 8, "controller.law",
       {"expected one of paper, extended, got a map"}},
  };
  // clang-format on
}

std::vector<Malformed> SequencesAndMatrices() {
  // clang-format off
  return {
      // Vectors and matrices.
      {"non_numeric_entry", "controller:\n  law: paper\n  gains: {kp: [4, x], kv: [4, 4]}\n",
       3, 19, "controller.gains.kp[1]", {"expected a number > 0, got 'x'"}},
      {"short_vector", "controller:\n  law: paper\n  gains: {kp: [4], kv: [4, 4]}\n", 3, 15,
       "controller.gains.kp", {"expected 2 numbers, got 1"}},
      {"long_vector", "controller:\n  law: paper\n  gains: {kp: [4, 4, 4], kv: [4, 4]}\n", 3, 15,
       "controller.gains.kp", {"expected 2 numbers, got 3"}},
      {"scalar_for_vector", "controller:\n  law: paper\n  gains: {kp: 4, kv: [4, 4]}\n", 3, 15,
       "controller.gains.kp", {"expected a sequence of 2 numbers, got the scalar 4"}},
      {"negative_gain", "controller:\n  law: paper\n  gains: {kp: [4, 4], kv: [4, -1]}\n", 3, 31,
       "controller.gains.kv[1]", {"expected a number > 0, got -1"}},
      {"empty_sequence", kController + "payloads: []\n", 4, 11, "payloads",
       {"expected at least 1 item, got 0"}},
      {"map_for_sequence", kController + "payloads: {mass: 1}\n", 4, 11, "payloads",
       {"expected a sequence, got a map"}},
      {"matrix_two_rows",
       kController + "spacecraft:\n  mass: 5\n  inertia: [[1, 0, 0], [0, 1, 0]]\n", 6, 12,
       "spacecraft.inertia", {"expected a 3x3 matrix (3 rows of 3 numbers), got 2 items"}},
      {"matrix_short_row",
       kController + "spacecraft:\n  mass: 5\n  inertia: [[1, 0, 0], [0, 1], [0, 0, 1]]\n", 6, 24,
       "spacecraft.inertia[1]", {"expected 3 numbers, got 2"}},
      {"matrix_flat", kController + "spacecraft:\n  mass: 5\n  inertia: [1, 0, 0]\n", 6, 13,
       "spacecraft.inertia[0]", {"expected a sequence of 3 numbers, got the scalar 1"}},
      {"matrix_entry",
       kController + "spacecraft:\n  mass: 5\n  inertia:\n    - [1, 0, 0]\n    - [0, one, 0]\n"
                     "    - [0, 0, 1]\n",
       8, 11, "spacecraft.inertia[1][1]", {"expected a number, got 'one'"}},
  };
  // clang-format on
}

std::vector<Malformed> SyntaxAndDocuments() {
  // clang-format off
  return {
      // YAML syntax.
      {"unclosed_bracket", "name: x\nduration: [1, 2\ncontroller: {}\n", 3, 11, "",
       {"invalid YAML: end of sequence flow not found", "'[' is not closed by ']'"}},
      {"unclosed_brace", "controller: {law: paper\n", 2, 1, "",
       {"invalid YAML", "'{' is not closed by '}'"}},
      {"stray_bracket", "duration: [1]]\n", 1, 14, "",
       {"invalid YAML", "']' or '}' without its opening bracket"}},
      {"unclosed_quote_at_end", "name: \"fig2\n" + kController, 1, 7, "name",
       {"invalid YAML: a quote is not closed"}},
      {"unclosed_single_quote", "name: 'it''s\n", 1, 7, "name",
       {"invalid YAML: a quote is not closed"}},
      {"unclosed_quote_eof", "name: \"fig2", 1, 12, "",
       {"invalid YAML: illegal EOF in scalar (a quote is not closed)"}},
      {"under_indented", "controller:\n  law: paper\n gains: {}\n", 3, 2, "",
       {"invalid YAML", "check the indentation"}},
      {"over_indented", "name: x\n  duration: 3\n", 2, 11, "",
       {"invalid YAML", "check the indentation"}},
      {"tab_indentation", "controller:\n\tlaw: paper\n", 2, 1, "",
       {"tab character in the indentation; YAML indents with spaces"}},
      {"duplicate_root_key", "name: a\nname: b\n" + kController, 2, 1, "name",
       {"duplicate key 'name' (first at 1:1)"}},
      {"duplicate_nested_key", "controller:\n  law: paper\n  law: extended\n", 3, 3,
       "controller.law", {"duplicate key 'law' in 'controller' (first at 2:3)"}},
      {"duplicate_flow_key", "controller:\n  law: paper\n  gains: {kp: [4, 4], kp: [4, 4]}\n",
       3, 23, "controller.gains.kp", {"duplicate key 'kp' in 'controller.gains' (first at 3:11)"}},
      {"recursive_alias", "controller: &c [*c]\n", 1, 13, "controller[0]", {"recursive alias"}},
      // Documents.
      // yaml-cpp 0.7's LoadAll loops forever on these (found by fuzzing, tests/corpus/yaml).
      {"comma_at_the_start", ",\n", 1, 1, "", {"invalid YAML: ',' cannot start a value"}},
      {"comma_then_a_flow_end", ", 4], ?kv: [4]}\n", 1, 1, "",
       {"invalid YAML: ',' cannot start a value"}},
      {"empty_document", "", 0, 0, "", {"the document is empty"}},
      {"only_comments", "# nothing here\n", 0, 0, "", {"the document is empty"}},
      {"null_document", "~\n", 0, 0, "", {"the document is empty"}},
      {"second_document_implicit", "- 1\n- 2\nname: x\n", 3, 1, "",
       {"expected one YAML document, got a second one here"}},
      {"second_document_explicit", kController + "---\nname: x\n", 5, 1, "",
       {"expected one YAML document"}},
  };
  // clang-format on
}

const std::vector<Malformed>& MalformedInputs() {
  static const std::vector<Malformed> cases = [] {
    std::vector<Malformed> all;
    for (auto group : {KeysAndTypes, Scalars, SequencesAndMatrices, SyntaxAndDocuments}) {
      for (Malformed& c : group()) all.push_back(std::move(c));
    }
    return all;
  }();
  return cases;
}

class YamlNodeMalformedTest : public ::testing::TestWithParam<Malformed> {};

TEST_P(YamlNodeMalformedTest, ThrowsAtTheExactPositionAndPath) {
  const Malformed& c = GetParam();
  try {
    ReadScenarioText(c.yaml);
    FAIL() << "no error for " << c.name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "test.yaml");
    EXPECT_EQ(e.line(), c.line) << e.what();
    EXPECT_EQ(e.column(), c.column) << e.what();
    EXPECT_EQ(e.key_path(), c.path) << e.what();
    for (const std::string& word : c.words) EXPECT_THAT(e.message(), ::testing::HasSubstr(word));
  }
}

INSTANTIATE_TEST_SUITE_P(AllCases, YamlNodeMalformedTest, ::testing::ValuesIn(MalformedInputs()),
                         [](const ::testing::TestParamInfo<Malformed>& param) {
                           return std::string(param.param.name);
                         });

TEST(YamlNodeTest, MessagesReadFileLineColumnPathProblem) {
  const auto what = [](const std::string& yaml) {
    try {
      ReadScenarioText(yaml);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(what("controller:\n  law: paper\n  gain: {}\n"),
            "test.yaml:3:3: controller.gain: unknown key 'gain' in 'controller' (did you mean "
            "'gains'?); valid keys: law, gains, sample_period");
  EXPECT_EQ(what("duration: -3\n"), "test.yaml:1:11: duration: expected a number > 0, got -3");
  EXPECT_EQ(what("- 1\n"), "test.yaml:1:1: expected a map, got a sequence");
  EXPECT_EQ(what(""), "test.yaml: the document is empty: no YAML content");
}

TEST(YamlNodeTest, ReadsAValidScenario) {
  const example::Scenario s = ReadScenarioText(R"(# a comment
name: fig2
duration: 1e1
steps: +3
adapt: true
controller:
  law: extended
  gains:
    kp: &gain [4, 2.5]
    kv: *gain
spacecraft:
  mass: 500
  inertia:
    - [41.5, 0, 0]
    - [0, 41.5, -0.0]
    - [0, 0, .5]
payloads:
  - mass: 0
  - {mass: 3, position: [0.1, -1e-3, 2]}
)");
  EXPECT_EQ(s.name, "fig2");
  EXPECT_EQ(s.duration, 10.0);
  EXPECT_EQ(s.steps, 3);
  EXPECT_TRUE(s.adapt);
  EXPECT_EQ(s.controller.law, example::Law::kExtended);
  EXPECT_EQ(s.controller.kp, Eigen::Vector2d(4, 2.5));
  EXPECT_EQ(s.controller.kv, s.controller.kp);
  EXPECT_EQ(s.controller.sample_period, 1e-3);  // the default stays
  EXPECT_EQ(s.inertia(2, 2), 0.5);
  EXPECT_TRUE(std::signbit(s.inertia(1, 2)));
  ASSERT_EQ(s.payloads.size(), 2u);
  EXPECT_EQ(s.payloads[0].position, Eigen::Vector3d::Zero());
  EXPECT_EQ(s.payloads[1].position, Eigen::Vector3d(0.1, -1e-3, 2));
}

TEST(YamlNodeTest, ScalarsFollowTheCoreSchemaNotYaml11) {
  const auto node = [](const std::string& value) {
    return YamlNode(YamlNode::ParseText("v: " + value, "t"), "t").Required("v");
  };
  EXPECT_EQ(node("1e5").Number(), 1e5);
  EXPECT_EQ(node("-.5").Number(), -0.5);
  EXPECT_EQ(node("5.").Number(), 5.0);
  EXPECT_EQ(node("4.9e-324").Number(), 4.9e-324);  // a denormal reads exactly
  EXPECT_THROW(node("1_000").Number(), InputError);
  EXPECT_THROW(node("inf").Number(), InputError);
  EXPECT_THROW(node("+-1").Number(), InputError);
  EXPECT_EQ(node("-7").Integer(), -7);
  EXPECT_THROW(node("1e3").Integer(), InputError);
  EXPECT_THROW(node("3000000000").Integer(), InputError);
  EXPECT_FALSE(node("false").Bool());
  EXPECT_THROW(node("on").Bool(), InputError);
  EXPECT_THROW(node("True").Bool(), InputError);
  EXPECT_EQ(node("\"quoted: text\"").String(), "quoted: text");
  EXPECT_EQ(node("12").String(), "12");
  EXPECT_EQ(node("''").String(), "");
  EXPECT_EQ(node("paper").Choice({"paper", "extended"}), "paper");
  EXPECT_THROW(node("~").String(), InputError);
  EXPECT_EQ(node("[1, 2, 3]").VectorOfAtLeast(1), Eigen::Vector3d(1, 2, 3));
  EXPECT_THROW(node("[]").VectorOfAtLeast(1), InputError);
  EXPECT_EQ(node("[]").VectorOfAtLeast(0).size(), 0);
}

TEST(YamlNodeTest, BoundsAreStatedInTheMessage) {
  const YamlNode v = YamlNode(YamlNode::ParseText("v: 1", "t"), "t").Required("v");
  try {
    v.Number(Bounds::AtLeast(0).AndBelow(1));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "expected a number >= 0 and < 1, got 1");
  }
  try {
    v.Integer(Bounds::Above(1e-12));
    EXPECT_EQ(v.Integer(Bounds::AtMost(1)), 1);
    v.Integer(Bounds::Above(1));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "expected an integer > 1, got 1");
  }
}

TEST(YamlNodeTest, SequencesAndEntriesKeepTheirPathsAndOrder) {
  const YamlNode root(YamlNode::ParseText("z: [a, b]\na: {y: 1, x: 2}\n", "t"), "t");
  const YamlNode z = root.Required("z");
  EXPECT_EQ(z.Size(), 2);
  EXPECT_EQ(z.Item(1).String(), "b");
  EXPECT_EQ(z.Item(1).path(), "z[1]");
  EXPECT_EQ(z.Item(1).line(), 1);
  EXPECT_EQ(z.Item(1).column(), 8);
  EXPECT_THROW(z.Item(2), InputError);
  const auto entries = root.Required("a").Entries();
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].first, "y");  // file order, not sorted
  EXPECT_EQ(entries[1].second.path(), "a.x");
  EXPECT_EQ(entries[1].second.Integer(), 2);
  EXPECT_FALSE(root.Optional("missing").has_value());
}

TEST(YamlNodeTest, SchemaChecksOfItsOwnUseError) {
  const YamlNode root(YamlNode::ParseText("a:\n  b: 3\n", "f.yaml"), "f.yaml");
  const InputError e = root.Required("a").Required("b").Error("must be even");
  EXPECT_STREQ(e.what(), "f.yaml:2:6: a.b: must be even");
}

TEST(YamlNodeTest, AKeyNotDeclaredByMapIsAProgrammingError) {
  const YamlNode root(YamlNode::ParseText("a: 1\n", "t"), "t");
  EXPECT_THROW(root.Map({"a"}).Required("b"), std::logic_error);
  EXPECT_THROW(root.Required("b"), InputError);  // undeclared keys: an input error
}

TEST(YamlNodeTest, ParseFileNamesTheFile) {
  const std::string path = ::testing::TempDir() + "yaml_node_test.yaml";
  std::ofstream(path) << "controller:\n  law: paper\n  gains: {kp: [4, 4], kv: [4, -4]}\n";
  try {
    example::ReadScenario(YamlNode(YamlNode::ParseFile(path), path));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path + ":3:31: controller.gains.kv[1]: expected a number > 0, got -4");
  }
  try {
    YamlNode::ParseFile(path + ".missing");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path + ".missing");
    EXPECT_EQ(e.line(), 0);
    EXPECT_THAT(e.what(), ::testing::HasSubstr(": cannot open the file: No such file"));
  }
  EXPECT_THROW(YamlNode::ParseFile(::testing::TempDir()), InputError);  // a directory
}

}  // namespace
}  // namespace iac
