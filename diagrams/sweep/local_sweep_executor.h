#pragma once

#include <atomic>

#include "diagrams/sweep/sweep_executor.h"

namespace iac {

/// Runs a sweep's runs on `threads` threads of this process, each taking the next pending
/// index as it becomes free (so uneven runs balance). Each run builds its own diagram and
/// context, so a row does not depend on the thread that made it.
class LocalSweepExecutor : public SweepExecutor {
 public:
  /// `threads` >= 1; `interrupt` (may be null) stops handing out runs.
  LocalSweepExecutor(int threads, const std::atomic<bool>* interrupt)
      : threads_(threads), interrupt_(interrupt) {}

  void Execute(const std::vector<int>& pending, const RunFunction& run,
               const RowFunction& finished) override;

 private:
  int threads_;
  const std::atomic<bool>* interrupt_;
};

}  // namespace iac
