#pragma once

#include <string>
#include <vector>

namespace iac {

/// The folder of the shipped scenarios: $IAC_SCENARIO_DIR, else the installed copy next to
/// the program (<prefix>/share/iac/scenarios), else this source tree's scenarios/.
std::string ShippedScenarioDirectory();

/// The names of the shipped scenarios (scenarios/*.yaml without the extension), sorted.
std::vector<std::string> ShippedScenarioNames();

/// The file of `name_or_path`: a path (it contains '/' or ends in ".yaml" or ".yml") as
/// given; a shipped scenario's name as its file. Throws std::invalid_argument listing the
/// shipped scenarios if the name is none of them.
std::string ScenarioFile(const std::string& name_or_path);

}  // namespace iac
