#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"

namespace iac::cli {

/// Options shared by the commands that read scenarios: `--set` overrides and the path policy.
struct ScenarioOptions {
  std::vector<std::string> sets;
  bool allow_any_path = false;
  PathPolicy policy() const { return PathPolicy{allow_any_path}; }
};

/// Adds `--set` and `--allow-any-path` to `command`, filling `options`.
void AddScenarioOptions(CLI::App* command, ScenarioOptions* options);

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
