// Fuzz target: scenario files through ScenarioReader::ReadText
// (diagrams/scenario/scenario_reader.h), the reader `iac run FILE.yaml` uses, read as the file
// fuzz.yaml in tests/corpus/urdf/ (so that `robot: {urdf: seed-arm.urdf}` loads a seed URDF, and
// paths outside that folder are refused by the default PathPolicy). A scenario it accepts must
// round-trip: the YAML that `iac show` prints reads back to the same text. Then its
// ExperimentDiagram is built (not run), which must not throw: the reader checks everything first.
// Rejections: InputError.

#include <string>

#include "diagrams/experiment/experiment_diagram.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/scenario_writer.h"
#include "diagrams/yaml/input_error.h"
#include "tests/fuzz/fuzz_target.h"

IAC_FUZZ_TARGET(text, iac::InputError) {
  const std::string directory = IAC_SOURCE_DIR "/tests/corpus/urdf";
  const iac::Scenario scenario = iac::ScenarioReader::ReadText(text, "fuzz.yaml", directory);
  const std::string shown = iac::WriteScenarioYaml(scenario);
  try {
    const iac::Scenario again = iac::ScenarioReader::ReadText(shown, "shown.yaml", directory);
    if (iac::WriteScenarioYaml(again) != shown) {
      iac::fuzz::Finding("the shown scenario reads back differently:\n" + shown);
    }
  } catch (const iac::InputError& e) {
    iac::fuzz::Finding("the shown scenario is rejected: " + std::string(e.what()) + "\n" + shown);
  }
  const iac::ExperimentDiagram experiment(scenario);
}
