#include "diagrams/sweep/sweep_session.h"

#include <filesystem>

#include "diagrams/scenario/scenario_writer.h"
#include "diagrams/sweep/sweep_runner.h"
#include "diagrams/sweep/sweep_table.h"
#include "framework/atomic_file_writer.h"

namespace iac {

SweepSession::SweepSession(const SweepPlan& plan, SweepSessionOptions options)
    : plan_(plan), options_(std::move(options)) {
  std::filesystem::create_directories(options_.out_dir);
  journal_ = std::make_unique<SweepJournal>(options_.out_dir + "/journal.csv", plan.fingerprint(),
                                            SweepTable(plan.keys()).Header(), plan.size(),
                                            options_.resume);
  AtomicFileWriter base(options_.out_dir + "/base.scenario.yaml");
  base.Append(WriteScenarioYaml(plan.base()));
  base.Commit();
}

std::vector<int> SweepSession::Pending() const {
  std::vector<int> pending;
  for (int index = 0; index < plan_.size(); ++index) {
    if (!journal_->finished(index)) pending.push_back(index);
  }
  return pending;
}

SweepOutcome SweepSession::Run(SweepExecutor& executor,
                               const std::function<void(const SweepRow&)>& on_row) {
  const SweepRunner runner(plan_, options_.out_dir, options_.interrupt, options_.paths);
  SweepOutcome outcome;
  executor.Execute(
      Pending(), [&runner](int index) { return runner.Run(index); },
      [&](const SweepRow& row) {
        if (row.status == SweepStatus::kInterrupted) return;
        journal_->Append(row);
        ++outcome.ran;
        if (on_row) on_row(row);
      });
  outcome.runs = plan_.size();
  outcome.finished = journal_->finished_count();
  outcome.diverged = journal_->count(SweepStatus::kDiverged);
  outcome.failed = journal_->count(SweepStatus::kFailed);
  outcome.complete = outcome.finished == outcome.runs;
  if (outcome.complete) {
    journal_->WriteTable(table_path(), options_.out_dir + "/wall_times.csv");
  }
  return outcome;
}

}  // namespace iac
