#include "cli/show_command.h"

#include <iostream>
#include <memory>
#include <string>

#include "cli/scenario_arguments.h"
#include "diagrams/scenario/scenario_writer.h"

namespace iac::cli {

namespace {

struct ShowArguments {
  std::string name;
  ScenarioOptions scenario;
};

}  // namespace

Subcommand AddShowCommand(CLI::App& iac) {
  auto* show = iac.add_subcommand("show", "print a scenario resolved (every default filled in)");
  auto arguments = std::make_shared<ShowArguments>();
  show->add_option("NAME", arguments->name, "a shipped scenario (see `iac list`) or a YAML file")
      ->required();
  AddScenarioOptions(show, &arguments->scenario);
  return {show, [arguments] {
            const ScenarioOptions& options = arguments->scenario;
            std::cout << WriteScenarioYaml(
                LoadScenario(arguments->name, options.sets, options.policy()));
            return 0;
          }};
}

}  // namespace iac::cli
