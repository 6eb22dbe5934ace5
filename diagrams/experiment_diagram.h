#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diagrams/experiment_config.h"
#include "framework/diagram.h"
#include "framework/signal_logger.h"
#include "plant/free_floating_plant.h"

namespace iac {

/// The closed loop of the paper's Fig. 1 for one ExperimentConfig, as a Diagram:
///
///   trajectory -> pd (eq. 50) -> law (eq. 51, or the extended law) -> hold -> plant
///   plant -> [x_s; q_m], [xd_s; qd_m] -> law;   plant.xdd_s -> law (eq. 51 only)
///   adaptive:  hold.u, z -> estimator (eqs. 12-22) -> inverse (Hbar, Vbar) -> law
///              z = qdd_m (eq. 51) or [qdd_m; xdd_s] (extended law)
///   fixed:     nominal model (Hbar, Vbar or its xbar) at the measured state -> law
///
/// The controller is sampled: "hold" is a ZeroOrderHold with the sample period, so the law
/// is evaluated at the samples t_k from the measurements at t_k, and plant.xdd_s at t_k was
/// produced by the previous torque u_(k-1) (the sampled loop of eq. 51). The estimator
/// integrates continuously with the held torque. Covariance resets, trajectory breakpoints
/// and the payload release are events of their blocks. A SignalLogger "log" passes the
/// columns of column_names() to its observers every log_period (RunExperiment attaches a
/// CSV writer and a RunSummaryAccumulator).
class ExperimentDiagram {
 public:
  explicit ExperimentDiagram(const ExperimentConfig& config);

  const ExperimentConfig& config() const { return config_; }
  const Diagram& diagram() const { return *diagram_; }
  const FreeFloatingPlant& plant() const { return *plant_; }
  const SignalLogger& logger() const { return *logger_; }
  int num_joints() const { return n_; }
  /// The CSV columns after "t": ee_x, ee_y, ee_x_des, ee_y_des, u_i, qdd_i, p_x, p_y, L_z,
  /// ee_vx, ee_vy, ee_vx_des, ee_vy_des, q_i, theta_s, x_s, y_s, rho_G, singular, and for
  /// adaptive runs M_hat_ij, b_hat_i, M_ij, b_i (true), innov_i (1-based indices).
  const std::vector<std::string>& column_names() const { return logger_->column_names(); }

 private:
  ExperimentConfig config_;
  int n_;
  std::unique_ptr<Diagram> diagram_;
  const FreeFloatingPlant* plant_ = nullptr;
  const SignalLogger* logger_ = nullptr;
};

}  // namespace iac
