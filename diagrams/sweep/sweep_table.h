#pragma once

#include <optional>
#include <string>
#include <vector>

#include "diagrams/run/run_summary.h"
#include "diagrams/sweep/sweep_plan.h"
#include "diagrams/sweep/sweep_row.h"

namespace iac {

/// The layout of a sweep's table, DIR/sweep.csv (RFC 4180 CSV, one row per run, by index):
///
///   index, seed, KEY..., rms_error_m, max_error_m, final_error_m, orientation_rms_deg,
///   orientation_max_deg, base_attitude_change_deg, obstacle_clearance_m, peak_torque_Nm,
///   actuator_work_J, param_error_final, momentum_drift_rel, max_rho_G, end_time_s, steps, status,
///   reason
///
/// KEY... are the dispersed key paths as the sweep file writes them, with the run's values;
/// the figures are RunSummary's (diagrams/run/run_summary.h; `nan` where a figure does not
/// apply, empty for a failed run), numbers as NumberText (they read back exactly); status is
/// ok, diverged or failed, and reason says why a run diverged or failed. Nothing in a row
/// depends on the machine's load or the number of threads or ranks: wall times are kept
/// apart (DIR/wall_times.csv).
class SweepTable {
 public:
  /// The columns after the dispersed keys, in order.
  static const std::vector<std::string>& ResultColumns();

  explicit SweepTable(std::vector<std::string> keys);

  /// The header line, without a newline.
  std::string Header() const;
  std::size_t column_count() const { return 2 + keys_.size() + ResultColumns().size(); }

  /// The row of a run that ran (ok, diverged or interrupted), without a newline.
  std::string Row(const SweepPoint& point, const RunSummary& summary, SweepStatus status) const;
  /// The row of a run that failed with `reason`.
  std::string FailedRow(const SweepPoint& point, const std::string& reason) const;

  /// A CSV field: quoted (quotes doubled) if it holds a comma, a quote or a line break;
  /// line breaks become spaces, so that a row is one line.
  static std::string Field(const std::string& text);
  /// The fields of a CSV line; nullopt if a quoted field is not closed.
  static std::optional<std::vector<std::string>> Split(const std::string& line);

 private:
  std::string Prefix(const SweepPoint& point) const;

  std::vector<std::string> keys_;
};

}  // namespace iac
