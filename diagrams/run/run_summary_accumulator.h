#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "diagrams/run/log_table.h"
#include "diagrams/run/run_summary.h"
#include "diagrams/run/summary_spec.h"
#include "framework/log_observer.h"

namespace iac {

/// The log-derived figures of a RunSummary, accumulated row by row: a LogObserver of an
/// ExperimentDiagram's logger, so a run's summary needs none of its rows kept. It holds
/// the running sums and extremes, the first momentum and attitude, and the last row. Fed
/// the rows of the run or of its CSV read back (FromLog), it gives the same
/// figures bit for bit, since the CSV's numbers read back exactly.
///
/// It reads the columns of diagrams/scenario/signal_groups.h by name: the task position (ee_x, ee_y
/// [, ee_z]) and its desired twin are required; the attitude (ee_qw.. and _des), velocity,
/// momentum, base attitude (theta_s or qw_s..), torques (u_i), joint angles (q_i, with the
/// torques for the work), rho_G and estimate pairs (M_hat_ij with M_ij, b_hat_i with b_i)
/// are used when present.
class RunSummaryAccumulator : public LogObserver {
 public:
  /// For rows with `column_names` (without "t"); throws std::invalid_argument naming a
  /// required column it lacks.
  RunSummaryAccumulator(const std::vector<std::string>& column_names, const SummarySpec& spec);

  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override;
  /// The figures over the rows so far (all zero before the first row); the fields that
  /// come from the simulation (diverged, steps, ...) are left at their defaults.
  RunSummary summary() const;
  /// The joint-space estimate x_hat (its first x.size() numbers are used) and the true x of
  /// eq. (13) at the end of the run: param_error_final from them instead of the last row.
  void SetFinalEstimate(const Eigen::VectorXd& x_hat, const Eigen::VectorXd& x);

  /// The log-derived figures of a run from its table ("t" first), by feeding its rows to an
  /// accumulator.
  static RunSummary FromLog(const LogTable& log, const SummarySpec& spec);

 private:
  /// |x_hat - x| / |x| of the joint-space estimate in the last row (NaN without pairs).
  double ParamError() const;
  /// A few numbers on the stack: gathering a row's columns never allocates.
  using Small = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 8, 1>;
  /// The values of `columns` (at most 8) in `row`.
  static Small Gather(const Eigen::Ref<const Eigen::VectorXd>& row,
                      const std::vector<int>& columns);
  /// The base's rotation angle from its first attitude, rad (0 without base columns).
  double BaseTurn(const Eigen::Ref<const Eigen::VectorXd>& row) const;

  SummarySpec spec_;
  // Column indices (empty: not logged).
  std::vector<int> position_, desired_, attitude_, desired_attitude_, velocity_;
  std::vector<int> linear_momentum_, angular_momentum_, base_attitude_;
  int rho_ = -1;
  std::vector<int> torque_;                    // u_1, u_2, ...
  std::vector<int> joint_;                     // q_1, q_2, ... (all or none)
  std::vector<std::pair<int, int>> estimate_;  // (x_hat, x): M_hat_ij with M_ij, ...
  // Running figures.
  long long rows_ = 0;
  double sum_squares_ = 0.0, max_error_ = 0.0, clearance_, peak_torque_ = 0.0;
  double sum_squares_attitude_ = 0.0, max_attitude_ = 0.0, max_base_turn_ = 0.0;
  double max_speed_ = 0.0, drift_p_ = 0.0, drift_l_ = 0.0, max_rho_ = 0.0;
  double work_ = 0.0;
  std::optional<double> final_param_error_;  // from SetFinalEstimate
  Small first_linear_, first_angular_, first_base_;
  Eigen::VectorXd last_;  // the last row
};

}  // namespace iac
