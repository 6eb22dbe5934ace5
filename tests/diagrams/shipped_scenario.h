#pragma once

#include <string>
#include <vector>

#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "diagrams/yaml/yaml_overrides.h"

namespace iac::testing {

/// The shipped scenario `name` (scenarios/NAME.yaml) with `sets` applied as `--set` would,
/// old flat keys included.
inline Scenario ShippedScenario(const std::string& name,
                                const std::vector<std::string>& sets = {}) {
  YamlOverrides overrides(ScenarioReader::Aliases());
  for (const std::string& set : sets) overrides.Add(set);
  return ScenarioReader::ReadFile(ScenarioFile(name), overrides);
}

}  // namespace iac::testing
