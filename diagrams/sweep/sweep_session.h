#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "diagrams/scenario/scenario_setup.h"
#include "diagrams/sweep/sweep_executor.h"
#include "diagrams/sweep/sweep_journal.h"
#include "diagrams/sweep/sweep_plan.h"

namespace iac {

/// Where and how a sweep runs.
struct SweepSessionOptions {
  std::string out_dir;  ///< the sweep's folder, created if missing
  bool resume = false;  ///< finish the sweep whose journal is in out_dir
  /// Polled by every run after every step and by the executor (e.g. set by SIGINT).
  const std::atomic<bool>* interrupt = nullptr;
  PathPolicy paths;
};

/// What a session did.
struct SweepOutcome {
  int runs = 0;      ///< the sweep's
  int finished = 0;  ///< recorded, earlier sessions' included
  int ran = 0;       ///< finished in this session
  int diverged = 0, failed = 0;
  bool complete = false;  ///< every run finished and the table is written
};

/// One sweep in its folder:
///
///   DIR/journal.csv          every finished run's row, appended as it finishes (SweepJournal)
///   DIR/sweep.csv            the table (SweepTable), by index, once every run has finished
///   DIR/wall_times.csv       index, wall_time_s (the only machine-dependent numbers)
///   DIR/base.scenario.yaml   the base scenario with the `set` values, resolved
///   DIR/runs/NNNN/           the runs' own files, as the retention says
///
/// Every file but the journal appears under its name only complete (AtomicFileWriter). A
/// session interrupted or killed leaves the journal; a session with `resume` runs only the
/// runs it lacks, so that the table is that of an uninterrupted sweep.
class SweepSession {
 public:
  /// Creates out_dir and opens the journal (see SweepJournal for what it throws); `plan`
  /// must outlive the session.
  SweepSession(const SweepPlan& plan, SweepSessionOptions options);

  const SweepJournal& journal() const { return *journal_; }
  /// The indices the journal lacks, ascending.
  std::vector<int> Pending() const;
  std::string table_path() const { return options_.out_dir + "/sweep.csv"; }

  /// Runs the pending runs on `executor`, recording each row as it comes and then calling
  /// `on_row` with it (interrupted runs are not recorded), and writes the table if every run
  /// has finished.
  SweepOutcome Run(SweepExecutor& executor,
                   const std::function<void(const SweepRow&)>& on_row = {});

 private:
  const SweepPlan& plan_;
  SweepSessionOptions options_;
  std::unique_ptr<SweepJournal> journal_;
};

}  // namespace iac
