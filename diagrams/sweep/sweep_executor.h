#pragma once

#include <functional>
#include <vector>

#include "diagrams/sweep/sweep_row.h"

namespace iac {

/// Where a sweep's runs run: threads of this process (LocalSweepExecutor) or MPI ranks
/// (cli/mpi_sweep_executor.h, built with MPI). The sweep itself (SweepSession) knows only
/// this interface.
class SweepExecutor {
 public:
  /// Runs a run; safe to call from several threads at once.
  using RunFunction = std::function<SweepRow(int index)>;
  /// Takes a finished run's row.
  using RowFunction = std::function<void(const SweepRow& row)>;

  virtual ~SweepExecutor() = default;

  /// Runs `run(i)` once for every index of `pending` and hands each row to `finished` as it
  /// comes (in any order, one call at a time, on the calling thread or under a lock). After
  /// the executor's interrupt flag is set it starts no run; the runs going stop at their next
  /// step and come back interrupted. Returns when every run it started has come back; an
  /// exception from `finished` stops it and is rethrown.
  virtual void Execute(const std::vector<int>& pending, const RunFunction& run,
                       const RowFunction& finished) = 0;
};

}  // namespace iac
