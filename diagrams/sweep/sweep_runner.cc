#include "diagrams/sweep/sweep_runner.h"

#include <chrono>
#include <filesystem>

#include "diagrams/run/experiment_runner.h"

namespace iac {

SweepRunner::SweepRunner(const SweepPlan& plan, std::string out_dir,
                         const std::atomic<bool>* interrupt, PathPolicy paths)
    : plan_(plan),
      out_dir_(std::move(out_dir)),
      interrupt_(interrupt),
      paths_(paths),
      table_(plan.keys()) {}

std::string SweepRunner::RunDirectory(int index) const {
  const std::size_t width = std::max<std::size_t>(4, std::to_string(plan_.size() - 1).size());
  const std::string digits = std::to_string(index);
  return out_dir_ + "/runs/" + std::string(width - std::min(width, digits.size()), '0') + digits;
}

SweepRow SweepRunner::Run(int index) const {
  const auto start = std::chrono::steady_clock::now();
  const SweepPoint point = plan_.Point(index);
  const SweepSpec::Retention retention = plan_.spec().retention;
  const std::string folder = retention == SweepSpec::Retention::kNone ? "" : RunDirectory(index);
  SweepRow row;
  row.index = index;
  try {
    RunOptions options;
    options.out_dir = folder;
    options.interrupt = interrupt_;
    options.paths = paths_;
    const ExperimentRun run = RunExperiment(plan_.ScenarioOf(point), options);
    row.status = run.summary.interrupted ? SweepStatus::kInterrupted
                 : run.summary.diverged  ? SweepStatus::kDiverged
                                         : SweepStatus::kOk;
    row.line = table_.Row(point, run.summary, row.status);
  } catch (const std::exception& e) {
    row.status = SweepStatus::kFailed;
    row.line = table_.FailedRow(point, e.what());
  }
  const bool drop = row.status == SweepStatus::kInterrupted ||
                    (retention == SweepSpec::Retention::kFailed && row.status == SweepStatus::kOk);
  if (!folder.empty() && drop) {
    std::error_code ignored;  // a folder that cannot go stays; nothing depends on it
    std::filesystem::remove_all(folder, ignored);
  }
  row.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return row;
}

}  // namespace iac
