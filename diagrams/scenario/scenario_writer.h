#pragma once

#include <string>

#include "diagrams/scenario/scenario.h"

namespace iac {

/// A scenario as YAML, every field written (what `iac show` prints): reading the text back
/// (ScenarioReader) gives the same Scenario, number for number (NumberText), so
/// `iac show fig4 > my.yaml && iac run my.yaml` runs exactly `iac run fig4`. The robot's
/// URDF is written as given (a shipped name, or a path relative to the scenario's folder).
std::string WriteScenarioYaml(const Scenario& scenario);

}  // namespace iac
