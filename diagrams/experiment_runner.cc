#include "diagrams/experiment_runner.h"

#include <chrono>
#include <filesystem>
#include <memory>
#include <sstream>

#include "diagrams/experiment_diagram.h"
#include "diagrams/run_summary_accumulator.h"
#include "framework/atomic_file_writer.h"
#include "framework/csv_log_writer.h"
#include "framework/number_text.h"
#include "framework/simulator.h"

namespace iac {

namespace {

/// Stops the run when the tracking error passes divergence_error or a torque passes
/// divergence_torque, or as soon as the CSV (if any) has failed to write, and reports
/// progress about every 0.5 s of simulated time.
Monitor RunMonitor(const ExperimentDiagram& experiment, const CsvLogWriter* csv,
                   const std::function<void(double)>& progress) {
  const Diagram& diagram = experiment.diagram();
  const OutputPort* ee = &diagram.child("plant").output("ee_pose");
  const OutputPort* ee_des = &diagram.child("trajectory").output("X_d");
  const OutputPort* torque = &diagram.child("hold").output("y");
  const ExperimentConfig& config = experiment.config();
  return [=, next_progress = 0.5](const Context& context) mutable {
    MonitorVerdict verdict;
    const double error = (context.Eval(*ee) - context.Eval(*ee_des)).norm();
    const double peak = context.Eval(*torque).cwiseAbs().maxCoeff();
    if (error > config.divergence_error) {
      verdict.stop = true;
      verdict.reason = "tracking error " + NumberText(error) + " m passed divergence_error";
    } else if (peak > config.divergence_torque) {
      verdict.stop = true;
      verdict.reason = "joint torque " + NumberText(peak) + " N m passed divergence_torque";
    } else if (csv != nullptr && csv->file().failed()) {
      verdict.stop = true;
      verdict.reason = "writing '" + csv->file().path() + "' failed: " + csv->file().error();
    }
    if (progress && context.time() >= next_progress) {
      progress(context.time());
      next_progress += 0.5;
    }
    return verdict;
  };
}

/// Writes `summary` as JSON to `path`, which appears only complete (AtomicFileWriter).
void WriteSummary(const RunSummary& summary, const std::string& name, const std::string& path) {
  std::ostringstream json;
  summary.WriteJson(json, name);
  AtomicFileWriter file(path);
  file.Append(json.str());
  file.Commit();
}

}  // namespace

ExperimentRun RunExperiment(const ExperimentConfig& config, const std::string& out_dir,
                            const std::function<void(double)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  ExperimentDiagram experiment(config);
  ExperimentRun run;
  run.config = config;
  // The observers outlive the simulator, whose context points to them.
  std::unique_ptr<CsvLogWriter> csv;
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    csv = std::make_unique<CsvLogWriter>(out_dir + "/" + config.name + ".csv",
                                         experiment.column_names());
  }
  RunSummaryAccumulator accumulator(experiment.column_names(), config);
  Simulator simulator(experiment.diagram(), nullptr, config.simulator);
  experiment.logger().AddObserver(simulator.mutable_context(), accumulator);
  if (csv) experiment.logger().AddObserver(simulator.mutable_context(), *csv);
  simulator.set_monitor(RunMonitor(experiment, csv.get(), progress));

  // Every numerical failure (non-finite values, the adaptive step below min_step, a
  // factorization that fails) ends the run with its outcome; what was logged is kept.
  run.simulation = simulator.AdvanceTo(config.t_end);

  run.summary = accumulator.summary();
  run.summary.diverged = !run.simulation.reached_end();
  run.summary.diverged_at_s = run.simulation.time;
  run.summary.stop_reason = run.simulation.message;
  run.summary.steps = simulator.statistics().steps_taken;
  run.summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (csv) {
    // An old summary goes first and the new one comes last: a summary JSON on disk always
    // belongs to the complete CSV beside it.
    run.summary_path = out_dir + "/" + config.name + ".summary.json";
    std::filesystem::remove(run.summary_path);
    csv->Commit();
    run.csv_path = csv->file().path();
    WriteSummary(run.summary, config.name, run.summary_path);
  }
  return run;
}

}  // namespace iac
