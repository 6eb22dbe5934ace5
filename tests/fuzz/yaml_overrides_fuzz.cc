// Fuzz target: `--set KEY.PATH=VALUE` overrides (diagrams/yaml_overrides.h) applied to a
// YAML document, then read with the example scenario schema of the tests, as a scenario
// reader does. The input is the assignments, one a line, then a line `---` and the
// document; without a `---` line, the whole input is assignments applied to the smallest
// valid scenario. Rejections: InputError only.

#include <map>
#include <sstream>
#include <string>

#include <yaml-cpp/yaml.h>

#include "diagrams/input_error.h"
#include "diagrams/yaml_node.h"
#include "diagrams/yaml_overrides.h"
#include "tests/diagrams/example_scenario.h"
#include "tests/fuzz/fuzz_target.h"

IAC_FUZZ_TARGET(text, iac::InputError) {
  constexpr const char* kSource = "fuzz.yaml";
  const std::size_t separator = text.rfind("---\n", 0) == 0 ? 0 : text.find("\n---\n");
  const std::size_t after = separator == 0 ? 4 : separator + 5;
  const std::string assignments = text.substr(0, separator);
  const std::string document =
      separator == std::string::npos ? iac::example::kController : text.substr(after);
  iac::YamlOverrides overrides({{"t_end", "duration"},
                                {"kp", "controller.gains.kp"},
                                {"mass", "spacecraft.mass"}});
  std::istringstream lines(assignments);
  for (std::string line; std::getline(lines, line);) {
    try {
      overrides.Add(line);  // a bad one is rejected alone, as the CLI would before the run
    } catch (const iac::InputError&) {
    }
  }
  YAML::Node tree = iac::YamlNode::ParseText(document, kSource);
  overrides.ApplyTo(tree);
  iac::example::ReadScenario(iac::YamlNode(tree, kSource));
}
