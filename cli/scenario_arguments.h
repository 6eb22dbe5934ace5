#pragma once

#include <string>
#include <vector>

#include "diagrams/scenario.h"
#include "diagrams/scenario_setup.h"

namespace iac::cli {

/// The names or files of `arguments` with "all" expanded to every shipped scenario (sorted).
std::vector<std::string> ExpandScenarioNames(const std::vector<std::string>& arguments);

/// Reads the scenario `name_or_file` (a shipped name or a YAML file) with every `--set`
/// assignment of `sets` applied (old flat keys are aliases of key paths). Throws UsageError
/// with the reader's positioned message for any mistake.
Scenario LoadScenario(const std::string& name_or_file, const std::vector<std::string>& sets,
                      const PathPolicy& policy);

/// LoadScenario for every name of ExpandScenarioNames(arguments): all are read (and so
/// checked) before anything runs.
std::vector<Scenario> LoadScenarios(const std::vector<std::string>& arguments,
                                    const std::vector<std::string>& sets, const PathPolicy& policy);

}  // namespace iac::cli
