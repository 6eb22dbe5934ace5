#include "cli/list_command.h"

#include <algorithm>
#include <exception>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "cli/scenario_arguments.h"
#include "diagrams/scenario/shipped_scenarios.h"

namespace iac::cli {

namespace {

int List() {
  const std::vector<std::string> names = ShippedScenarioNames();
  std::size_t width = 0;
  for (const std::string& name : names) width = std::max(width, name.size());
  for (const std::string& name : names) {
    std::cout << std::left << std::setw(static_cast<int>(width) + 2) << name;
    try {
      std::cout << LoadScenario(name, {}, {}).description << "\n";
    } catch (const std::exception& e) {
      std::cout << "(invalid: " << e.what() << ")\n";
    }
  }
  return 0;
}

}  // namespace

Subcommand AddListCommand(CLI::App& iac) {
  return {iac.add_subcommand("list", "one line per shipped scenario"), List};
}

}  // namespace iac::cli
