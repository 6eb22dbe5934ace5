// The `iac` command line: lists, shows, runs, exports and plots scenarios (scenarios/*.yaml,
// the paper's Section VI experiments and ours), and summarizes robot models. Each
// subcommand lives in its own file, cli/<name>_command.h, with its options:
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
#include <exception>
#include <iostream>
#include <vector>

#include "cli/animate_command.h"
#include "cli/dot_command.h"
#include "cli/keys_command.h"
#include "cli/list_command.h"
#include "cli/plot_command.h"
#include "cli/robot_command.h"
#include "cli/run_command.h"
#include "cli/show_command.h"
#include "cli/sweep_command.h"
#include "cli/usage_error.h"

int main(int argc, char** argv) {
  CLI::App app{
      "iac: Integrated Adaptive Control of free-floating space manipulators; scenarios "
      "(YAML) run as block diagrams"};
  app.require_subcommand(1);
  const std::vector<iac::cli::Subcommand> commands = {
      iac::cli::AddListCommand(app),    iac::cli::AddKeysCommand(app),
      iac::cli::AddShowCommand(app),    iac::cli::AddRunCommand(app),
      iac::cli::AddSweepCommand(app),   iac::cli::AddDotCommand(app),
      iac::cli::AddAnimateCommand(app), iac::cli::AddPlotCommand(app),
      iac::cli::AddRobotCommand(app)};
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : iac::cli::kExitUsage;  // prints the help or the error
  }
  try {
    for (const iac::cli::Subcommand& command : commands) {
      if (command.parser->parsed()) return command.run();
    }
  } catch (const iac::cli::UsageError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return iac::cli::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return iac::cli::kExitFailure;
  }
  return 0;
}
