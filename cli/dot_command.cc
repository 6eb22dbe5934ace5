#include "cli/dot_command.h"

#include <iostream>
#include <memory>
#include <string>

#include "cli/scenario_arguments.h"
#include "diagrams/experiment/experiment_diagram.h"
#include "framework/dot_export.h"

namespace iac::cli {

namespace {

struct DotArguments {
  std::string name;
  ScenarioOptions scenario;
  int depth = -1;
  bool all = false;
};

int Dot(const DotArguments& arguments) {
  const PathPolicy policy = arguments.scenario.policy();
  const ExperimentDiagram experiment(LoadScenario(arguments.name, arguments.scenario.sets, policy),
                                     policy);
  DotOptions dot;
  dot.depth = arguments.depth;
  if (!arguments.all) dot.hidden.insert("instrumentation");
  dot.connected_ports_only = !arguments.all;
  dot.edge_labels = ExperimentDiagram::SignalSymbols();
  dot.compact_labels = true;
  std::cout << ToDot(experiment.diagram(), dot);
  return 0;
}

}  // namespace

Subcommand AddDotCommand(CLI::App& iac) {
  auto* dot = iac.add_subcommand("dot", "print a scenario's block graph as Graphviz DOT");
  auto arguments = std::make_shared<DotArguments>();
  dot->add_option("NAME", arguments->name, "a shipped scenario or a YAML file")->required();
  dot->add_option("--depth", arguments->depth, "levels of subdiagrams to open (-1: all)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 100));
  dot->add_flag("--all", arguments->all,
                "also draw every unconnected port and the instrumentation (logger, diagnostics)");
  AddScenarioOptions(dot, &arguments->scenario);
  return {dot, [arguments] { return Dot(*arguments); }};
}

}  // namespace iac::cli
