#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "diagrams/experiment_config.h"
#include "diagrams/run_summary.h"
#include "framework/log_observer.h"

namespace iac {

/// The log-derived figures of a RunSummary, accumulated row by row: a LogObserver of an
/// ExperimentDiagram's logger, so a run's summary needs none of its rows kept. It holds
/// the running sums and extremes, the first momentum and the last row. Fed the rows of
/// the run or of its CSV read back (RunSummary::FromLog), it gives the same figures bit
/// for bit, since the CSV's numbers read back exactly.
class RunSummaryAccumulator : public LogObserver {
 public:
  /// For rows with `column_names` (ExperimentDiagram::column_names(), without "t") of a
  /// run of `config`; throws std::invalid_argument naming a column it needs and lacks.
  RunSummaryAccumulator(const std::vector<std::string>& column_names,
                        const ExperimentConfig& config);

  void OnRow(double t, const Eigen::Ref<const Eigen::VectorXd>& values) override;
  /// The figures over the rows so far (all zero before the first row); the fields that
  /// come from the simulation (diverged, steps, ...) are left at their defaults.
  RunSummary summary() const;

 private:
  /// |x_hat - x| / |x| of the joint-space estimate in the last row (NaN without pairs).
  double ParamError() const;

  // Column indices.
  int ex_, ey_, dx_, dy_, vx_, vy_, px_, py_, lz_;
  int rho_ = -1;                               // -1: no rho_G column
  std::vector<int> torque_;                    // u_1, u_2, ...
  std::vector<std::pair<int, int>> estimate_;  // (x_hat, x): M_hat_ij with M_ij, ...
  bool adaptive_;
  double total_mass_ = 0.0, reach_ = 0.0;  // kg, m: the momentum scale
  Eigen::Vector2d center_;                 // m, the obstacle's centre
  // Running figures.
  long long rows_ = 0;
  double sum_squares_ = 0.0, max_error_ = 0.0, clearance_, peak_torque_ = 0.0;
  double max_speed_ = 0.0, drift_p_ = 0.0, drift_l_ = 0.0, max_rho_ = 0.0;
  Eigen::Vector3d first_momentum_ = Eigen::Vector3d::Zero();  // p_x, p_y, L_z of row 0
  Eigen::VectorXd last_;                                      // the last row
};

}  // namespace iac
