#include "cli/scenario_arguments.h"

#include <exception>

#include "cli/usage_error.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/shipped_scenarios.h"
#include "plant/model/robot_model.h"

namespace iac::cli {

void AddScenarioOptions(CLI::App* command, ScenarioOptions* options) {
  command->add_option("--set", options->sets,
                      "override a value, key.path=value (e.g. adaptation.k0=100; old flat "
                      "keys such as k0 still work, see `iac keys`)");
  command->add_flag("--allow-any-path", options->allow_any_path,
                    "let a scenario's robot.urdf point outside the scenario's folder");
}

std::vector<std::string> ExpandScenarioNames(const std::vector<std::string>& arguments) {
  std::vector<std::string> names;
  for (const std::string& argument : arguments) {
    if (argument == "all") {
      for (const std::string& name : ShippedScenarioNames()) names.push_back(name);
    } else {
      names.push_back(argument);
    }
  }
  return names;
}

Scenario LoadScenario(const std::string& name_or_file, const std::vector<std::string>& sets,
                      const PathPolicy& policy) {
  return ReadInput(
      [&] {
        YamlOverrides overrides(ScenarioReader::Aliases());
        for (const std::string& set : sets) overrides.Add(set);
        return ScenarioReader::ReadFile(ScenarioFile(name_or_file), overrides, policy);
      },
      name_or_file + ": ");
}

std::vector<Scenario> LoadScenarios(const std::vector<std::string>& arguments,
                                    const std::vector<std::string>& sets,
                                    const PathPolicy& policy) {
  std::vector<Scenario> scenarios;
  for (const std::string& name : ExpandScenarioNames(arguments)) {
    scenarios.push_back(LoadScenario(name, sets, policy));
  }
  return scenarios;
}

}  // namespace iac::cli
