#pragma once

#include <string>
#include <vector>

#include "plant/model/coordinates.h"

namespace iac {

/// The groups of signals a run's CSV can hold (Scenario::Logging::signals), in column order:
///   tracking       task pose, desired pose, task velocity, desired velocity: ee_x, ee_y
///                  (ee_z; ee_qw.. for a pose task), ee_x_des, ..., ee_vx, ..., ee_vx_des, ...
///   torques        u_i, the held joint torques
///   accelerations  qdd_i, the joint accelerations (costs a forward dynamics per row unless
///                  the controller reads them at its samples too)
///   momentum       L_z, p_x, p_y (planar base) or L_x..L_z, p_x..p_z: about the centre of mass
///                  (costs the system's momentum per row)
///   state          q_i, the joint coordinates, and the base's q (theta_s, x_s, y_s; or
///                  qw_s, qx_s, qy_s, qz_s, x_s, y_s, z_s): what an animation needs
///   payloads       each payload's pose: <name>_qw, .., <name>_x, <name>_y, <name>_z
///   loop_gain      rho_G, the spectral radius of the eq. (51) loop (costs a mass matrix on
///                  Simbody; MuJoCo has it from its dynamics)
///   singular       1 while the law's damped least squares acts
///   estimate       the controller's estimate: M_hat_ij, b_hat_i (joint rows) or A_hat_ij,
///                  d_hat_i (the direct extended law)
///   true_model     M_ij, b_i, the true x of eq. (13) (costs a mass matrix and a factorization)
///   innovation     innov_i, the estimator's innovation (the residual of the nominal model
///                  without adaptation), eqs. (24, 29) (costs a forward dynamics per row with
///                  the continuous estimator, whose z is the plant's acceleration)
std::vector<std::string> SignalGroupNames();

/// The groups a scenario logs unless it lists its own (`logging.signals`), in column order:
/// those made of what the loop computes anyway (tracking, torques, state, payloads,
/// singular, estimate). The diagnostics that compute more at each row (accelerations,
/// loop_gain, true_model and innovation evaluate the plant's dynamics again, momentum the
/// system's momentum) are opted into by name or with `signals: all`; the README's
/// Performance section says what each costs.
std::vector<std::string> DefaultSignalGroups();

/// The groups a run's summary samples at every controller sample, whatever the CSV's period
/// (diagrams/run/run_summary.h): tracking, torques, state, momentum, and loop_gain when the
/// CSV's groups `logged` include it (it costs the plant's H and J at every sample: a
/// diagnostic is opted into).
std::vector<std::string> SummarySignalGroups(const std::vector<std::string>& logged);

/// The column names of the groups that describe the robot (the instrumentation writes
/// them, an animation reads them back). The task pose in the task coordinates of
/// plant/model/coordinates.h: ee_x, ee_y; ee_x, ee_y, ee_z; or ee_qw, ee_qx, ee_qy, ee_qz, ee_x,
/// ee_y, ee_z. The desired pose is the same with "_des" appended.
std::vector<std::string> TaskPoseColumns(TaskKind kind);
/// ee_vx, ee_vy; ee_vx, ee_vy, ee_vz; or ee_wx, ee_wy, ee_wz, ee_vx, ee_vy, ee_vz.
std::vector<std::string> TaskVelocityColumns(TaskKind kind);
/// The base's q: theta_s, x_s, y_s (planar); qw_s, qx_s, qy_s, qz_s, x_s, y_s, z_s (free);
/// none (fixed).
std::vector<std::string> BaseColumns(BaseKind kind);
/// `prefix`1 .. `prefix``count`, e.g. q_1, q_2 for the joint coordinates.
std::vector<std::string> IndexedColumns(const std::string& prefix, int count);
/// The payload frame's pose in W: <name>_qw, <name>_qx, <name>_qy, <name>_qz, <name>_x,
/// <name>_y, <name>_z.
std::vector<std::string> PayloadPoseColumns(const std::string& payload);
/// `names` with `suffix` appended to each.
std::vector<std::string> SuffixedColumns(std::vector<std::string> names, const std::string& suffix);

}  // namespace iac
