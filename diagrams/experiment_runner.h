#pragma once

#include <functional>
#include <string>

#include "diagrams/experiment_config.h"
#include "diagrams/run_summary.h"
#include "framework/simulation_result.h"

namespace iac {

/// The outcome of one experiment run.
struct ExperimentRun {
  ExperimentConfig config;
  RunSummary summary;
  SimulationResult simulation;
  std::string csv_path;      ///< empty when nothing was written
  std::string summary_path;  ///< empty when nothing was written
};

/// Builds the ExperimentDiagram of `config`, simulates it to t_end and, when `out_dir` is
/// not empty, writes out_dir/NAME.csv and out_dir/NAME.summary.json. A run diverges, and
/// stops cleanly with diverged = true and its time, when the tracking error passes
/// divergence_error, a torque passes divergence_torque, any value becomes NaN or infinite,
/// or the numerics fail (std::runtime_error from a block or the integrator); its CSV and
/// summary are still written. `progress`, if given, is called with the simulated time
/// about every 0.5 s.
///
/// Nothing of the log is kept in memory: the CSV is streamed while the run goes
/// (CsvLogWriter) and the summary accumulated (RunSummaryAccumulator). Both files appear
/// under their names only complete (AtomicFileWriter), the CSV before the JSON (an old
/// JSON is removed first, so a JSON always belongs to the CSV beside it); a killed run
/// leaves only NAME.csv.partial-<pid>-<k>. A write error (disk full) stops the run at
/// the next step and throws std::runtime_error naming the file; neither new file appears.
ExperimentRun RunExperiment(const ExperimentConfig& config, const std::string& out_dir,
                            const std::function<void(double)>& progress = {});

}  // namespace iac
