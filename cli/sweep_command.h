#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "cli/subcommand.h"
#include "diagrams/scenario/scenario_setup.h"

namespace iac::cli {

/// What `iac sweep` was asked.
struct SweepCommandOptions {
  std::string sweep;    ///< a sweep file, or the name of a shipped one (scenarios/sweeps/)
  std::string out_dir;  ///< the sweep's folder
  int jobs = 0;         ///< threads of a local sweep; 0: one per core
  bool resume = false;  ///< finish the sweep in out_dir
  PathPolicy paths;
};

/// Whether this program was built with MPI (then `mpirun -np N iac sweep` spreads the runs
/// over the ranks).
bool SweepHasMpi();

/// The file of a sweep: a path (it contains '/' or ends in .yaml or .yml) as given, else
/// the shipped scenarios/sweeps/NAME.yaml. Throws UsageError naming the shipped sweeps.
std::string SweepFile(const std::string& name_or_path);

/// `iac sweep`: reads the whole sweep file (exit 2 on any mistake, before anything runs),
/// runs its runs on `jobs` threads or, under mpirun, on every rank (a build without MPI
/// refuses to run under mpirun), with a progress line
/// on stderr, and writes DIR/sweep.csv when every run has finished (diagrams/sweep/sweep_session.h
/// lists the files). SIGINT or SIGTERM stops the runs going at their next step (they are
/// not recorded) and starts no new one; the finished ones stay in DIR/journal.csv for
/// --resume. Returns the exit code: 0; 1 if a run failed (its row says why); 2 for a bad
/// sweep file or folder; 128 + the signal when interrupted.
int RunSweepCommand(const SweepCommandOptions& options);

/// `iac sweep SWEEP --out DIR [--jobs N] [--resume] [--allow-any-path]`: RunSweepCommand.
Subcommand AddSweepCommand(CLI::App& iac);

}  // namespace iac::cli
