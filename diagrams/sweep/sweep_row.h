#pragma once

#include <string>

namespace iac {

/// How a run of a sweep ended.
enum class SweepStatus {
  kOk,           ///< reached its duration
  kDiverged,     ///< stopped by a divergence threshold or a numerical failure (a result)
  kFailed,       ///< could not run or finish (an exception), with its reason
  kInterrupted,  ///< stopped by SIGINT or SIGTERM: not finished, never recorded
};

/// The table's name of a status: ok, diverged, failed, interrupted.
const char* SweepStatusName(SweepStatus status);

/// One finished run of a sweep: its row of the table and how long it took. Rows travel
/// between threads and MPI ranks as Message() text.
struct SweepRow {
  int index = 0;
  SweepStatus status = SweepStatus::kOk;
  double wall_time_s = 0.0;  ///< s; not in the table (it differs from machine to machine)
  std::string line;          ///< the table's row, without a newline

  /// `index status wall_time_s line`, one line.
  std::string Message() const;
  /// The row of a Message(); throws std::runtime_error if `message` is none.
  static SweepRow FromMessage(const std::string& message);
};

}  // namespace iac
