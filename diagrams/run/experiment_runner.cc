#include "diagrams/run/experiment_runner.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>

#include "diagrams/experiment/experiment_diagram.h"
#include "diagrams/run/run_summary_accumulator.h"
#include "diagrams/scenario/scenario_writer.h"
#include "framework/atomic_file_writer.h"
#include "framework/csv_log_writer.h"
#include "framework/log_observer_thread.h"
#include "framework/number_text.h"
#include "framework/simulator.h"

namespace iac {

namespace {

/// Stops the run when the task's position error passes divergence.error or a torque passes
/// divergence.torque, or as soon as the CSV (if any) has failed to write, and reports
/// progress about every 0.5 s of simulated time.
Monitor RunMonitor(const ExperimentDiagram& experiment, const CsvLogWriter* csv,
                   const std::function<void(double)>& progress) {
  const OutputPort* pose = &experiment.task_pose();
  const OutputPort* desired = &experiment.desired_pose();
  const OutputPort* torque = &experiment.torques();
  const Scenario::Divergence divergence = experiment.scenario().divergence;
  const int position = experiment.scenario().task.kind == TaskKind::kPose ? 4 : 0;
  return [=, next_progress = 0.5](const Context& context) mutable {
    MonitorVerdict verdict;
    const Eigen::VectorXd& p = context.Eval(*pose);
    const Eigen::VectorXd& p_d = context.Eval(*desired);
    const double error = (p.tail(p.size() - position) - p_d.tail(p_d.size() - position)).norm();
    const double peak = context.Eval(*torque).cwiseAbs().maxCoeff();
    if (error > divergence.error) {
      verdict.stop = true;
      verdict.reason = "tracking error " + NumberText(error) + " m passed divergence.error";
    } else if (peak > divergence.torque) {
      verdict.stop = true;
      verdict.reason = "joint torque " + NumberText(peak) + " N m passed divergence.torque";
    } else if (csv != nullptr && csv->failed()) {
      verdict.stop = true;
      verdict.reason = "writing '" + csv->path() + "' failed: " + csv->error();
    }
    if (progress && context.time() >= next_progress) {
      progress(context.time());
      next_progress += 0.5;
    }
    return verdict;
  };
}

/// Writes `text` to `path`, which appears only complete (AtomicFileWriter).
void WriteFile(const std::string& text, const std::string& path) {
  AtomicFileWriter file(path);
  file.Append(text);
  file.Commit();
}

/// The scenario as a results folder keeps it: a robot read from a file is copied beside the
/// run's files as NAME.urdf and named so, and the mesh folders (robot.packages, relative to
/// the scenario's own folder) are left out, so that `iac animate DIR/NAME.csv` and `iac plot`
/// rebuild the run from DIR alone, with the robot it flew. Shipped robots stay names.
Scenario KeptScenario(const Scenario& scenario, const std::string& stem) {
  if (IsShippedRobotName(scenario.robot.urdf)) return scenario;
  // The scenario's reader checked the path against its policy: the file is the one it read.
  const std::filesystem::path source = ScenarioRobotFile(scenario, PathPolicy{true});
  const std::filesystem::path copy = stem + ".urdf";
  std::error_code same_error;
  if (!std::filesystem::equivalent(source, copy, same_error)) {
    std::ifstream in(source, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    if (!in) throw std::runtime_error("cannot read '" + source.string() + "' to keep a copy");
    WriteFile(text.str(), copy.string());
  }
  Scenario kept = scenario;
  kept.robot.urdf = copy.filename().string();
  kept.robot.packages.clear();
  return kept;
}

/// The last row a logger gave.
struct LastRow : LogObserver {
  void OnRow(double time, const Eigen::Ref<const Eigen::VectorXd>& row) override {
    t = time;
    values = row;
  }
  double t = -1.0;  // s; < 0: no row yet
  Eigen::VectorXd values;
};

/// param_error_final from the joint-space estimate and the true x at the end: the end
/// logger's row at t = duration (the values just before the events there, as a CSV's last
/// row), or, for a run that stopped before, the context where it stopped.
void SetFinalEstimate(const ExperimentDiagram& experiment, const Context& end,
                      const LastRow& end_row, RunSummaryAccumulator* accumulator) {
  if (end_row.t == experiment.scenario().duration) {
    const Eigen::Index half = end_row.values.size() / 2;
    accumulator->SetFinalEstimate(end_row.values.head(half), end_row.values.tail(half));
  } else {
    accumulator->SetFinalEstimate(end.Eval(experiment.estimate()),
                                  end.Eval(experiment.true_parameters()));
  }
}

void Finish(const SimulationResult& simulation, const Simulator& simulator, RunSummary* s) {
  s->interrupted = simulation.outcome == SimulationOutcome::kInterrupted;
  s->diverged = !simulation.reached_end() && !s->interrupted;
  s->diverged_at_s = simulation.time;
  s->end_time_s = simulation.time;
  s->stop_reason = simulation.message;
  s->steps = simulator.statistics().steps_taken;
}

}  // namespace

ExperimentRun RunExperiment(const Scenario& scenario, const RunOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  ExperimentDiagram experiment(scenario, options.paths);
  ExperimentRun run;
  run.scenario = scenario;
  const std::string stem = options.out_dir + "/" + scenario.name;
  // The observers outlive the simulator, whose context points to them.
  std::unique_ptr<CsvLogWriter> csv;
  if (!options.out_dir.empty()) {
    std::filesystem::create_directories(options.out_dir);
    csv = std::make_unique<CsvLogWriter>(stem + ".csv", experiment.column_names());
  }
  // The summary samples its own signals at every controller sample, whatever the CSV logs;
  // the CSV is written on a thread of its own (LogObserverThread).
  const SummarySpec spec = SummarySpec::Of(scenario, TrueSetup(scenario, experiment.robot()));
  RunSummaryAccumulator accumulator(experiment.summary_column_names(), spec);
  std::optional<LogObserverThread> observer_thread;
  Simulator simulator(experiment.diagram(), nullptr, scenario.integrator);
  experiment.summary_logger().AddObserver(simulator.mutable_context(), accumulator);
  LastRow end_row;
  if (const SignalLogger* end = experiment.summary_end_logger()) {
    end->AddObserver(simulator.mutable_context(), end_row);
  }
  if (csv) {
    observer_thread.emplace(static_cast<int>(experiment.column_names().size()),
                            std::vector<LogObserver*>{csv.get()});
    experiment.logger().AddObserver(simulator.mutable_context(), *observer_thread);
  }
  simulator.set_monitor(RunMonitor(experiment, csv.get(), options.progress));
  simulator.set_interrupt_flag(options.interrupt);

  // Every numerical failure (non-finite values, the adaptive step below min_step, a
  // factorization that fails) ends the run with its outcome; what was logged is kept.
  run.simulation = simulator.AdvanceTo(scenario.duration);
  if (observer_thread) observer_thread->Finish();
  if (experiment.summary_end_logger() != nullptr) {
    SetFinalEstimate(experiment, simulator.context(), end_row, &accumulator);
  }
  run.summary = accumulator.summary();
  Finish(run.simulation, simulator, &run.summary);
  run.summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (csv) {
    // An old summary goes first and the new one comes last: a summary JSON on disk always
    // belongs to the complete CSV beside it.
    run.summary_path = stem + ".summary.json";
    run.scenario_path = stem + ".scenario.yaml";
    std::filesystem::remove(run.summary_path);
    csv->Commit();
    WriteFile(WriteScenarioYaml(KeptScenario(scenario, stem)), run.scenario_path);
    run.csv_path = csv->path();
    std::ostringstream json;
    run.summary.WriteJson(json, scenario.name);
    WriteFile(json.str(), run.summary_path);
  }
  return run;
}

}  // namespace iac
