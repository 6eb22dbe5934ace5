#include "diagrams/scenario/shipped_scenarios.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "framework/data_folder.h"

namespace iac {

namespace fs = std::filesystem;

std::string ShippedScenarioDirectory() {
  return DataFolder("IAC_SCENARIO_DIR", "scenarios", "", IAC_SCENARIO_DIR);
}

std::vector<std::string> ShippedScenarioNames() {
  std::vector<std::string> names;
  std::error_code error;
  for (const fs::directory_entry& entry :
       fs::directory_iterator(ShippedScenarioDirectory(), error)) {
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  return names;
}

namespace {

bool EndsWith(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

}  // namespace

std::string ScenarioFile(const std::string& name_or_path) {
  if (name_or_path.find('/') != std::string::npos || EndsWith(name_or_path, ".yaml") ||
      EndsWith(name_or_path, ".yml")) {
    return name_or_path;
  }
  const std::vector<std::string> names = ShippedScenarioNames();
  if (std::find(names.begin(), names.end(), name_or_path) != names.end()) {
    return (fs::path(ShippedScenarioDirectory()) / (name_or_path + ".yaml")).string();
  }
  std::string list;
  for (const std::string& name : names) list += (list.empty() ? "" : ", ") + name;
  throw std::invalid_argument("unknown scenario '" + name_or_path + "'; shipped scenarios: " +
                              list + " (or give the path of a YAML file)");
}

}  // namespace iac
