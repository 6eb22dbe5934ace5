#pragma once

#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"
#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"

namespace iac::cli {

/// How `iac run` runs its scenarios.
struct RunCommandOptions {
  std::string out_dir = "out";  ///< empty: write nothing
  int jobs = 0;                 ///< parallel runs; 0: one per core
  PathPolicy paths;
  bool animate = false;  ///< also write each run's animation, DIR/NAME.html (iac animate)
  /// Mesh package folders for the animations (--package-path NAME=DIR).
  std::map<std::string, std::string> packages;
};

/// `iac run`: runs `scenarios` on up to `jobs` threads (each run its own diagram and
/// context, so the files are those of a sequential run, byte for byte) and prints one
/// summary line per run, in the order given, on stdout. SIGINT and SIGTERM stop every
/// running run at its next step (its files written, its summary marked interrupted) and
/// start no new one. With `animate`, each run's animation is written after its files (a
/// failure to animate fails the run). Returns the exit code: 0; 1 if a run failed; 128 + the
/// signal.
int RunScenarios(const std::vector<Scenario>& scenarios, const RunCommandOptions& options);

/// `iac run NAME|FILE... | all [--out DIR] [--set path=value]... [--jobs N] [--animate]`:
/// reads every scenario (all are checked before anything runs), then RunScenarios.
Subcommand AddRunCommand(CLI::App& iac);

}  // namespace iac::cli
