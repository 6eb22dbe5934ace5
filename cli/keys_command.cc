#include "cli/keys_command.h"

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <memory>

#include "cli/scenario_arguments.h"
#include "diagrams/scenario/scenario_reader.h"
#include "diagrams/scenario/scenario_writer.h"
#include "diagrams/yaml/yaml_node.h"
#include "diagrams/yaml/yaml_overrides.h"

namespace iac::cli {

int PrintKeys(const std::string& name) {
  const YamlOverrides lookup(ScenarioReader::Aliases());
  YAML::Node resolved;
  if (!name.empty()) {
    resolved = YamlNode::ParseText(WriteScenarioYaml(LoadScenario(name, {}, {})), name);
  }
  std::size_t width = 0, path_width = 0;
  for (const auto& [key, path] : ScenarioReader::Aliases()) {
    width = std::max(width, key.size());
    path_width = std::max(path_width, path.size());
  }
  std::cout << "old --set keys, the key paths they stand for"
            << (name.empty() ? "" : " and their values in " + name) << ":\n";
  for (const auto& [key, path] : ScenarioReader::Aliases()) {
    std::cout << "  " << std::left << std::setw(static_cast<int>(width) + 2) << key
              << std::setw(static_cast<int>(path_width) + 2) << path;
    if (!name.empty()) {
      const YAML::Node value = lookup.Find(resolved, path);
      YAML::Emitter out;
      out << YAML::Flow << value;
      std::cout << (value.IsDefined() ? out.c_str() : "(none)");
    }
    std::cout << "\n";
  }
  std::cout << "every other value by its key path: `iac show NAME` prints them all\n";
  return 0;
}

Subcommand AddKeysCommand(CLI::App& iac) {
  auto* keys = iac.add_subcommand("keys", "the old flat --set keys and their key paths");
  auto name = std::make_shared<std::string>();
  keys->add_option("NAME", *name, "also show their values in this scenario");
  return {keys, [name] { return PrintKeys(*name); }};
}

}  // namespace iac::cli
