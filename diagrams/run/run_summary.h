#pragma once

#include <iosfwd>
#include <string>

namespace iac {

/// The figures of merit of one run, computed row by row (RunSummaryAccumulator) from the
/// summary's own samples while the run goes (at every controller sample, whatever the CSV
/// logs: ExperimentDiagram::summary_logger), or from a CSV's rows (FromLog):
///   rms_error_m, max_error_m, final_error_m: |p - p_des| of the task position over the
///     samples, m;
///   orientation_rms_deg, orientation_max_deg: the attitude error's angle (pose tasks;
///     NaN otherwise), deg;
///   base_attitude_change_deg: the largest angle the base turned from its initial attitude;
///   obstacle_clearance_m: min over samples and obstacles of |p - c| - r (negative:
///     collision), m (NaN without obstacles);
///   peak_torque_Nm: max |u_i| of the held torques, N m (N for a prismatic joint);
///   actuator_work_J: sum over samples k and joints i of |u_i (q_i(t_k) - q_i(t_k-1))|, u
///     held over the sample: the work the actuators give or take, J (exact while no joint
///     reverses within a sample; NaN without the joint angles);
///   param_error_final: |x_hat - x| / |x| of the joint-space estimate [M | b] at the end of
///     the run (adaptive runs with a joint-space estimate; NaN otherwise);
///   momentum_drift_rel: max |h(t) - h(0)| of the momentum (linear; angular about the centre
///     of mass) over the momentum scale m_total * max |task velocity| * (1 m for the linear
///     part, the reach for the angular part) — a conservation check;
///   max_rho_G: the largest spectral radius of the eq. (51) loop gain along the run.
/// diverged, diverged_at_s, interrupted, end_time_s, steps and wall_time_s come from the
/// simulation.
struct RunSummary {
  double rms_error_m = 0, max_error_m = 0, final_error_m = 0;
  double orientation_rms_deg = 0, orientation_max_deg = 0;
  double base_attitude_change_deg = 0;
  double obstacle_clearance_m = 0, peak_torque_Nm = 0, actuator_work_J = 0;
  double param_error_final = 0;
  double momentum_drift_rel = 0;
  double max_rho_G = 0;
  bool diverged = false;
  double diverged_at_s = 0;
  bool interrupted = false;
  double end_time_s = 0;  ///< s, the time the run reached
  std::string stop_reason;
  long long steps = 0;
  double wall_time_s = 0;

  /// JSON object with the fields above (NaN written as null).
  void WriteJson(std::ostream& out, const std::string& name) const;
};

}  // namespace iac
