#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <utility>

#include "diagrams/run/run_summary.h"
#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"
#include "framework/simulation_result.h"

namespace iac {

/// The outcome of one run.
struct ExperimentRun {
  Scenario scenario;
  RunSummary summary;
  SimulationResult simulation;
  std::string csv_path;       ///< empty when nothing was written
  std::string summary_path;   ///< empty when nothing was written
  std::string scenario_path;  ///< the resolved scenario beside them; empty likewise
};

/// How to run: where to write, what to report, when to stop early.
struct RunOptions {
  /// Folder of the files; empty: write nothing.
  std::string out_dir;
  /// Called with the simulated time about every 0.5 s.
  std::function<void(double)> progress;
  /// Polled after every step (e.g. set by a SIGINT handler): the run stops there, its files
  /// written and its summary marked interrupted.
  const std::atomic<bool>* interrupt = nullptr;
  PathPolicy paths;

  /// Write into `dir`, nothing else set.
  static RunOptions WritingTo(std::string dir) {
    RunOptions options;
    options.out_dir = std::move(dir);
    return options;
  }
};

/// Builds the ExperimentDiagram of `scenario`, simulates it for its duration and, when
/// out_dir is set, writes out_dir/NAME.csv, NAME.summary.json and NAME.scenario.yaml (the
/// resolved scenario, what `iac show` prints: it rebuilds the run, and `iac animate` reads
/// the robot from it; a robot from a file is kept beside it as NAME.urdf, without its mesh
/// folders). A run diverges, and stops cleanly with diverged = true and its time,
/// when the task's position error passes divergence.error, a torque passes
/// divergence.torque, any value becomes NaN or infinite, or the numerics fail (every
/// SimulationOutcome but the end and an interrupt); its files are still written.
///
/// Nothing of the log is kept in memory: the CSV is streamed while the run goes
/// (CsvLogWriter) and the summary accumulated (RunSummaryAccumulator). Every file appears
/// under its name only complete (AtomicFileWriter), the CSV before the JSON (an old JSON is
/// removed first, so a JSON always belongs to the CSV beside it); a killed run leaves only
/// NAME.csv.partial-<pid>-<k>. A write error (disk full) stops the run at the next step and
/// throws std::runtime_error naming the file; neither new file appears.
ExperimentRun RunExperiment(const Scenario& scenario, const RunOptions& options = {});

}  // namespace iac
