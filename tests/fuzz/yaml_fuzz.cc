// Fuzz target: YAML text through YamlNode::ParseText (syntax, duplicate keys, recursive
// aliases, unclosed quotes), then two walks of the tree: the example scenario schema of the
// tests (tests/diagrams/example_scenario.h), and every accessor on every node, each of which
// must either return or throw InputError. Rejections: InputError only.

#include <string>

#include <yaml-cpp/yaml.h>

#include "diagrams/yaml/bounds.h"
#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_node.h"
#include "tests/diagrams/example_scenario.h"
#include "tests/fuzz/fuzz_target.h"

namespace {

constexpr const char* kSource = "fuzz.yaml";

/// Calls `read` and swallows the InputError it may throw (a node of the wrong kind).
template <typename Read>
void Try(Read read) {
  try {
    read();
  } catch (const iac::InputError&) {
  }
}

/// Every accessor of YamlNode on `node` and, down to `depth` levels, on its children, for at
/// most `budget` nodes in all: aliases share nodes, so a short text can stand for a tree of
/// billions of nodes (ParseText's own checks visit a shared node once; this walk does not).
void WalkEverything(const iac::YamlNode& node, int depth, int& budget) {
  if (--budget < 0) return;
  Try([&] { node.Number(); });
  Try([&] { node.Number(iac::Bounds::Above(0)); });
  Try([&] { node.Integer(iac::Bounds::AtLeast(1)); });
  Try([&] { node.Bool(); });
  Try([&] { node.String(); });
  Try([&] { node.Choice({"paper", "extended"}); });
  Try([&] { node.Vector(3); });
  Try([&] { node.VectorOfAtLeast(1, iac::Bounds::AtLeast(0)); });
  Try([&] { node.Matrix3(); });
  Try([&] { node.Size(); });
  if (depth == 0) return;
  Try([&] {
    for (const auto& [key, value] : node.Entries()) WalkEverything(value, depth - 1, budget);
  });
  Try([&] {
    for (const iac::YamlNode& item : node.Items()) WalkEverything(item, depth - 1, budget);
  });
}

}  // namespace

IAC_FUZZ_TARGET(text, iac::InputError) {
  const YAML::Node tree = iac::YamlNode::ParseText(text, kSource);
  const iac::YamlNode root(tree, kSource);
  int budget = 2000;
  WalkEverything(root, 8, budget);
  iac::example::ReadScenario(root);
}
