#include "diagrams/experiment_runner.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "diagrams/experiment_diagram.h"
#include "framework/number_text.h"
#include "framework/simulator.h"

namespace iac {

ExperimentRun RunExperiment(const ExperimentConfig& config, const std::string& out_dir,
                            const std::function<void(double)>& progress) {
  const auto start = std::chrono::steady_clock::now();
  ExperimentDiagram experiment(config);
  const Diagram& diagram = experiment.diagram();
  Simulator simulator(diagram, nullptr, config.simulator);

  const OutputPort& ee = diagram.child("plant").output("ee_pose");
  const OutputPort& ee_des = diagram.child("trajectory").output("X_d");
  const OutputPort& torque = diagram.child("hold").output("y");
  double next_progress = 0.5;
  simulator.set_monitor([&](const Context& context) {
    MonitorVerdict verdict;
    const double error = (context.Eval(ee) - context.Eval(ee_des)).norm();
    const double peak = context.Eval(torque).cwiseAbs().maxCoeff();
    if (error > config.divergence_error) {
      verdict.stop = true;
      verdict.reason = "tracking error " + NumberText(error) + " m passed divergence_error";
    } else if (peak > config.divergence_torque) {
      verdict.stop = true;
      verdict.reason = "joint torque " + NumberText(peak) + " N m passed divergence_torque";
    }
    if (progress && context.time() >= next_progress) {
      progress(context.time());
      next_progress += 0.5;
    }
    return verdict;
  });

  ExperimentRun run;
  run.config = config;
  // Every numerical failure (non-finite values, the adaptive step below min_step, a
  // factorization that fails) ends the run with its outcome; what was logged is kept.
  run.simulation = simulator.AdvanceTo(config.t_end);

  const LogTable table =
      LogTable::FromLog(experiment.logger().log(simulator.context()), experiment.column_names());
  run.summary = RunSummary::FromLog(table, config);
  run.summary.diverged = !run.simulation.reached_end();
  run.summary.diverged_at_s = run.simulation.time;
  run.summary.stop_reason = run.simulation.message;
  run.summary.steps = simulator.statistics().steps_taken;
  run.summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    run.csv_path = out_dir + "/" + config.name + ".csv";
    experiment.logger().WriteCsv(simulator.context(), run.csv_path);
    run.summary_path = out_dir + "/" + config.name + ".summary.json";
    std::ofstream json(run.summary_path);
    if (!json) throw std::runtime_error("cannot write '" + run.summary_path + "'");
    run.summary.WriteJson(json, config.name);
  }
  return run;
}

}  // namespace iac
