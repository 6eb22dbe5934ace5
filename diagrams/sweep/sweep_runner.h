#pragma once

#include <atomic>
#include <string>

#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/sweep/sweep_plan.h"
#include "diagrams/sweep/sweep_row.h"
#include "diagrams/sweep/sweep_table.h"

namespace iac {

/// Runs one run of a sweep at a time, on whatever thread calls it: builds the run's
/// scenario, simulates it (RunExperiment, its own diagram and context) and makes its row of
/// the table. A run that cannot be built or throws is a failed row with the reason, never an
/// exception. Under the plan's retention the run writes DIR/runs/NNNN/ (NAME.csv,
/// .summary.json, .scenario.yaml); `failed` keeps only the runs that diverged or failed. An
/// interrupted run's folder is removed: it runs again when the sweep is resumed.
class SweepRunner {
 public:
  /// `plan` must outlive the runner; `out_dir`: the sweep's folder; `interrupt` (may be
  /// null) stops a run at its next step.
  SweepRunner(const SweepPlan& plan, std::string out_dir, const std::atomic<bool>* interrupt,
              PathPolicy paths);

  /// The row of run `index`. Const and safe to call from several threads at once.
  SweepRow Run(int index) const;

  /// DIR/runs/NNNN: the index with at least 4 digits (as many as the largest index has).
  std::string RunDirectory(int index) const;

 private:
  const SweepPlan& plan_;
  std::string out_dir_;
  const std::atomic<bool>* interrupt_;
  PathPolicy paths_;
  SweepTable table_;
};

}  // namespace iac
