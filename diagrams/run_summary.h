#pragma once

#include <iosfwd>
#include <string>

#include "diagrams/experiment_config.h"
#include "diagrams/log_table.h"

namespace iac {

/// The figures of merit of one run, computed from its log row by row (RunSummaryAccumulator,
/// while the run goes) or from its CSV (FromLog):
///   rms_error_m, max_error_m, final_error_m: |ee - ee_des| over the logged samples, m;
///   obstacle_clearance_m: min over samples of |ee - C| - r (negative: collision), m;
///   peak_torque_Nm: max |u_i|;
///   param_error_final: |x_hat - x| / |x| of the joint-space estimate [M | b] at the last
///     sample (adaptive runs; NaN otherwise);
///   momentum_drift_rel: max |h(t) - h(0)| of (p_x, p_y, L_z) over the momentum scale
///     m_total * max |ee velocity| * (1 m for p, reach for L) — conservation check;
///   max_rho_G: the largest spectral radius of the eq. (51) loop gain along the run.
/// diverged, diverged_at_s, steps and wall_time_s come from the simulation.
struct RunSummary {
  double rms_error_m = 0, max_error_m = 0, final_error_m = 0;
  double obstacle_clearance_m = 0, peak_torque_Nm = 0;
  double param_error_final = 0;
  double momentum_drift_rel = 0;
  double max_rho_G = 0;
  bool diverged = false;
  double diverged_at_s = 0;
  std::string stop_reason;
  long long steps = 0;
  double wall_time_s = 0;

  /// The log-derived figures of a run of `config` from its table ("t" first), by feeding
  /// its rows to a RunSummaryAccumulator: `config`'s adaptation selects
  /// param_error_final; its true robot's total mass (kg) and reach (sum of link lengths,
  /// m) set the momentum scale.
  static RunSummary FromLog(const LogTable& log, const ExperimentConfig& config);
  /// JSON object with the fields above (NaN written as null).
  void WriteJson(std::ostream& out, const std::string& name) const;
};

}  // namespace iac
