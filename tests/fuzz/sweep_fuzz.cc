// Fuzz target: sweep files through SweepReader::ReadText (diagrams/sweep/sweep_reader.h), the
// reader `iac sweep FILE.yaml` uses, read as the file fuzz.yaml in tests/corpus/scenario/
// (so `base: seed-minimal.yaml` finds a scenario there, `base: fig4` a shipped one; paths
// outside the folder are refused by the default PathPolicy). The reader reads every run's scenario
// before a sweep starts (about 3 ms each), so the target allows at most kMaxFuzzRuns runs: a larger
// sweep is a rejection like any other. An accepted sweep must give every run a point with a value
// per dispersed key and a scenario (SweepPlan::ScenarioOf, as the runner asks for them)
// without an error: the reader promised that all of them fit. Rejections: InputError.

#include <string>

#include "diagrams/sweep/sweep_reader.h"
#include "diagrams/yaml/input_error.h"
#include "tests/fuzz/fuzz_target.h"

namespace {
constexpr long long kMaxFuzzRuns = 16;
}  // namespace

IAC_FUZZ_TARGET(text, iac::InputError) {
  const std::string directory = IAC_SOURCE_DIR "/tests/corpus/scenario";
  const iac::SweepPlan plan =
      iac::SweepReader::ReadText(text, "fuzz.yaml", directory, iac::PathPolicy{}, kMaxFuzzRuns);
  if (plan.size() < 1 || plan.size() > kMaxFuzzRuns) {
    iac::fuzz::Finding("an accepted sweep has " + std::to_string(plan.size()) + " runs");
  }
  for (int run = 0; run < plan.size(); ++run) {
    const iac::SweepPoint point = plan.Point(run);
    if (point.yaml.size() != plan.keys().size() || point.labels.size() != plan.keys().size()) {
      iac::fuzz::Finding("run " + std::to_string(run) + " has not one value per dispersed key");
    }
    try {
      plan.ScenarioOf(point);
    } catch (const iac::InputError& e) {
      iac::fuzz::Finding("run " + std::to_string(run) +
                         " of an accepted sweep does not read: " + e.what());
    }
  }
}
