// Fuzz target: `--set KEY.PATH=VALUE` overrides (diagrams/yaml/yaml_overrides.h) with the old flat
// keys as aliases, applied by ScenarioReader::ReadText to a scenario as `iac run --set` does
// (an index into a defaulted list starts from the default). The input is the assignments,
// one a line, then a line `---` and the scenario; without a `---` line, the whole input is
// assignments applied to the smallest valid scenario (tests/minimal_scenario.h). A malformed
// assignment is rejected alone, as the CLI rejects it before reading any file. Rejections:
// InputError.

#include <sstream>
#include <string>

#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/yaml/input_error.h"
#include "diagrams/yaml/yaml_overrides.h"
#include "tests/fuzz/fuzz_target.h"
#include "tests/minimal_scenario.h"

IAC_FUZZ_TARGET(text, iac::InputError) {
  const std::size_t separator = text.rfind("---\n", 0) == 0 ? 0 : text.find("\n---\n");
  const std::size_t after = separator == 0 ? 4 : separator + 5;
  const std::string assignments = text.substr(0, separator);
  const std::string document =
      separator == std::string::npos ? iac::testing::kMinimalScenario : text.substr(after);
  iac::YamlOverrides overrides(iac::ScenarioReader::Aliases());
  std::istringstream lines(assignments);
  for (std::string line; std::getline(lines, line);) {
    try {
      overrides.Add(line);
    } catch (const iac::InputError&) {
    }
  }
  iac::ScenarioReader::ReadText(document, "fuzz.yaml", IAC_SOURCE_DIR "/tests/corpus/urdf",
                                overrides);
}
