#include "cli/scenario_arguments.h"

#include <exception>

#include "cli/usage_error.h"
#include "diagrams/input_error.h"
#include "diagrams/scenario_reader.h"
#include "diagrams/shipped_scenarios.h"
#include "plant/robot_model.h"

namespace iac::cli {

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
  try {
    YamlOverrides overrides(ScenarioReader::Aliases());
    for (const std::string& set : sets) overrides.Add(set);
    return ScenarioReader::ReadFile(ScenarioFile(name_or_file), overrides, policy);
  } catch (const InputError& e) {
    throw UsageError(e.what());
  } catch (const RobotModelError& e) {
    throw UsageError(name_or_file + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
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
