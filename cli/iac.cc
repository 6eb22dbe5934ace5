// The `iac` command line: lists, shows, runs, exports and plots scenarios (scenarios/*.yaml,
// the paper's Section VI experiments and ours), and summarizes robot models.
//
//   iac list                                   one line per shipped scenario
//   iac keys [NAME]                            the old flat --set keys and their key paths
//   iac show NAME|FILE [--set path=value]...   the resolved scenario as YAML
//   iac run NAME|FILE... | all [--out DIR] [--set path=value]... [--jobs N]
//                                              writes DIR/NAME.csv, .summary.json, .scenario.yaml
//   iac sweep NAME|FILE --out DIR [--jobs N] [--resume]
//                                              runs a sweep: DIR/sweep.csv, one row per run
//                                              (under `mpirun -np N` on N ranks, when built
//                                              with MPI)
//   iac dot NAME|FILE [--depth N] [--all]      the scenario's block graph as Graphviz DOT
//   iac animate DIR/NAME.csv [-o NAME.html]    the run as a self-contained 3-D animation
//   iac plot DIR                               Figs. 2-9 from DIR/*.csv into DIR/figures/,
//                                              every run's animation and DIR/index.html,
//                                              or a sweep's figures from DIR/sweep.csv
//   iac robot NAME|FILE.urdf [--end-effector LINK] [--task KIND] [--q VALUES]
//                                              a robot model's summary (plant/robot_report.h)
//
// Exit codes (cli/usage_error.h): 0 success, 1 a run or a tool failed, 2 bad command line or
// scenario, 130/143 interrupted by SIGINT/SIGTERM. Diverged runs are results: they exit 0.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include "cli/animate_command.h"
#include "cli/plot_command.h"
#include "cli/robot_command.h"
#include "cli/run_command.h"
#include "cli/scenario_arguments.h"
#include "cli/sweep_command.h"
#include "cli/usage_error.h"
#include "diagrams/experiment_diagram.h"
#include "diagrams/scenario_reader.h"
#include "diagrams/scenario_writer.h"
#include "diagrams/shipped_scenarios.h"
#include "diagrams/yaml_node.h"
#include "diagrams/yaml_overrides.h"
#include "framework/dot_export.h"

namespace {

using iac::cli::UsageError;

/// Options shared by the commands that read scenarios.
struct ScenarioOptions {
  std::vector<std::string> sets;
  bool allow_any_path = false;
  iac::PathPolicy policy() const { return iac::PathPolicy{allow_any_path}; }
};

void AddScenarioOptions(CLI::App* command, ScenarioOptions* options) {
  command->add_option("--set", options->sets,
                      "override a value, key.path=value (e.g. adaptation.k0=100; old flat "
                      "keys such as k0 still work, see `iac keys`)");
  command->add_flag("--allow-any-path", options->allow_any_path,
                    "let a scenario's robot.urdf point outside the scenario's folder");
}

int List() {
  const std::vector<std::string> names = iac::ShippedScenarioNames();
  std::size_t width = 0;
  for (const std::string& name : names) width = std::max(width, name.size());
  for (const std::string& name : names) {
    std::cout << std::left << std::setw(static_cast<int>(width) + 2) << name;
    try {
      std::cout << iac::cli::LoadScenario(name, {}, {}).description << "\n";
    } catch (const std::exception& e) {
      std::cout << "(invalid: " << e.what() << ")\n";
    }
  }
  return 0;
}

int Keys(const std::string& name) {
  const iac::YamlOverrides lookup(iac::ScenarioReader::Aliases());
  YAML::Node resolved;
  if (!name.empty()) {
    resolved = iac::YamlNode::ParseText(
        iac::WriteScenarioYaml(iac::cli::LoadScenario(name, {}, {})), name);
  }
  std::size_t width = 0, path_width = 0;
  for (const auto& [key, path] : iac::ScenarioReader::Aliases()) {
    width = std::max(width, key.size());
    path_width = std::max(path_width, path.size());
  }
  std::cout << "old --set keys, the key paths they stand for"
            << (name.empty() ? "" : " and their values in " + name) << ":\n";
  for (const auto& [key, path] : iac::ScenarioReader::Aliases()) {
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

int Show(const std::string& name, const ScenarioOptions& options) {
  std::cout << iac::WriteScenarioYaml(iac::cli::LoadScenario(name, options.sets, options.policy()));
  return 0;
}

/// `iac dot`: the diagram with its subdiagrams opened to `depth` levels, edges labelled with
/// the paper's symbols; the instrumentation (logger, diagnostics) only with `all`.
int Dot(const std::string& name, const ScenarioOptions& options, int depth, bool all) {
  const iac::PathPolicy policy = options.policy();
  const iac::ExperimentDiagram experiment(iac::cli::LoadScenario(name, options.sets, policy),
                                          policy);
  iac::DotOptions dot;
  dot.depth = depth;
  if (!all) dot.hidden.insert("instrumentation");
  dot.edge_labels = iac::ExperimentDiagram::SignalSymbols();
  dot.compact_labels = true;
  std::cout << iac::ToDot(experiment.diagram(), dot);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "iac: Integrated Adaptive Control of free-floating space manipulators; scenarios "
      "(YAML) run as block diagrams"};
  app.require_subcommand(1);

  app.add_subcommand("list", "one line per shipped scenario");

  auto* keys = app.add_subcommand("keys", "the old flat --set keys and their key paths");
  std::string keys_name;
  keys->add_option("NAME", keys_name, "also show their values in this scenario");

  auto* show = app.add_subcommand("show", "print a scenario resolved (every default filled in)");
  std::string show_name;
  ScenarioOptions show_options;
  show->add_option("NAME", show_name, "a shipped scenario (see `iac list`) or a YAML file")
      ->required();
  AddScenarioOptions(show, &show_options);

  auto* run =
      app.add_subcommand("run", "run scenarios: DIR/NAME.csv, .summary.json, .scenario.yaml");
  std::vector<std::string> run_names;
  ScenarioOptions run_options;
  iac::cli::RunCommandOptions run_command;
  bool help_keys = false;
  run->add_option("NAME", run_names, "shipped scenarios (see `iac list`), YAML files, or all");
  run->add_option("--out", run_command.out_dir, "output directory")->capture_default_str();
  run->add_option("--jobs,-j", run_command.jobs, "runs in parallel (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  run->add_flag("--help-keys", help_keys, "list the old flat --set keys");
  run->add_flag("--animate", run_command.animate,
                "also write each run's animation, DIR/NAME.html (see `iac animate`)");
  AddScenarioOptions(run, &run_options);

  auto* sweep = app.add_subcommand(
      "sweep", std::string("run a sweep file: DIR/sweep.csv, one row per run (this build: ") +
                   (iac::cli::SweepHasMpi() ? "MPI enabled, run it under mpirun -np N" : "no MPI") +
                   ")");
  iac::cli::SweepCommandOptions sweep_options;
  ScenarioOptions sweep_paths;
  sweep->add_option("SWEEP", sweep_options.sweep, "a sweep file, or a shipped sweep's name")
      ->required();
  sweep->add_option("--out", sweep_options.out_dir, "the sweep's folder")->required();
  sweep->add_option("--jobs,-j", sweep_options.jobs, "runs in parallel (default: one per core)")
      ->check(CLI::NonNegativeNumber);
  sweep->add_flag("--resume", sweep_options.resume,
                  "finish the sweep in --out: run only the runs its journal lacks");
  sweep->add_flag("--allow-any-path", sweep_paths.allow_any_path,
                  "let the sweep's base and the scenario's robot.urdf point outside their folder");

  auto* dot = app.add_subcommand("dot", "print a scenario's block graph as Graphviz DOT");
  std::string dot_name;
  ScenarioOptions dot_options;
  int dot_depth = -1;
  bool dot_all = false;
  dot->add_option("NAME", dot_name, "a shipped scenario or a YAML file")->required();
  dot->add_option("--depth", dot_depth, "levels of subdiagrams to open (-1: all)")
      ->capture_default_str()
      ->check(CLI::Range(-1, 100));
  dot->add_flag("--all", dot_all, "also draw the instrumentation (logger, diagnostics)");
  AddScenarioOptions(dot, &dot_options);

  auto* animate = app.add_subcommand(
      "animate", "write a run's 3-D animation: one self-contained HTML file (three.js)");
  std::string animate_csv, animate_output;
  bool animate_any_path = false;
  animate->add_option("CSV", animate_csv, "a run's DIR/NAME.csv (NAME.scenario.yaml beside it)")
      ->required();
  animate->add_option("-o,--output", animate_output, "the HTML file (default: DIR/NAME.html)");
  animate->add_flag("--allow-any-path", animate_any_path,
                    "let the scenario's robot.urdf point outside its folder");

  auto* plot = app.add_subcommand(
      "plot", "render Figs. 2-9 and animations from DIR/*.csv, or a sweep's figures, into DIR/");
  std::string plot_dir;
  plot->add_option("DIR", plot_dir, "directory written by `iac run --out DIR` or `iac sweep`")
      ->required();

  auto* robot = app.add_subcommand("robot", "summarize a robot model (URDF) before flying it");
  iac::cli::RobotCommandOptions robot_options;
  robot
      ->add_option("ROBOT", robot_options.robot,
                   "a shipped robot (paper, planar3, ets7) or a URDF file")
      ->required();
  robot->add_option("--end-effector", robot_options.end_effector,
                    "the task link (default: the one leaf)");
  robot->add_option("--task", robot_options.task,
                    "planar_position, position or pose (default by base)");
  robot->add_option("--q", robot_options.joints,
                    "joint angles for q0, comma-separated (default: zeros)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : iac::cli::kExitUsage;  // prints the help or the error
  }

  try {
    if (app.got_subcommand("list")) return List();
    if (app.got_subcommand("keys")) return Keys(keys_name);
    if (app.got_subcommand("show")) return Show(show_name, show_options);
    if (app.got_subcommand("run")) {
      if (help_keys) return Keys("");
      if (run_names.empty()) {
        throw UsageError("iac run: name at least one scenario, or all (see `iac list`)");
      }
      run_command.paths = run_options.policy();
      return iac::cli::RunScenarios(
          iac::cli::LoadScenarios(run_names, run_options.sets, run_command.paths), run_command);
    }
    if (app.got_subcommand("sweep")) {
      sweep_options.paths = sweep_paths.policy();
      return iac::cli::RunSweepCommand(sweep_options);
    }
    if (app.got_subcommand("dot")) return Dot(dot_name, dot_options, dot_depth, dot_all);
    if (app.got_subcommand("animate")) {
      return iac::cli::AnimateRun(animate_csv, animate_output, iac::PathPolicy{animate_any_path});
    }
    if (app.got_subcommand("plot")) return iac::cli::PlotDirectory(plot_dir);
    if (app.got_subcommand("robot")) return iac::cli::DescribeRobot(robot_options);
  } catch (const UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return iac::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return iac::cli::kExitFailure;
  }
  return 0;
}
