#pragma once

#include <memory>
#include <string>
#include <vector>

#include "diagrams/scenario/scenario.h"
#include "framework/diagram.h"
#include "framework/signal_logger.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// What a run measures about itself, as one diagram "instrumentation": the logged signal
/// groups of the scenario (diagrams/scenario/signal_groups.h) gathered by a Mux into the logger
/// ("log"), the signals of the run's summary into a second logger ("summary"), and the
/// diagnostics they need — the loop gain of eq. (51) from the plant's true
/// H and J ("loop_gain"), the nominal model's residual when there is no estimator
/// ("residual"), the joint rows of a composed estimate ("xbar_joint", "innovation_joint").
/// Its exported inputs are named as in the experiment diagram's signal map: X, X_d, Xd,
/// Xd_d, u, qdd, momentum, q_m, x_s, payload_poses, H, J, singular, xbar, x_true,
/// innovation, xdd_s (only those the selected groups need).
struct Instrumentation {
  std::unique_ptr<Diagram> diagram;
  const SignalLogger* logger = nullptr;  ///< inside `diagram`
  /// The CSV columns after "t".
  std::vector<std::string> column_names;
  /// The run summary's own logger, inside `diagram`: the groups of SummarySignalGroups()
  /// at every controller sample (controller.sample_period), whatever the CSV's period.
  const SignalLogger* summary_logger = nullptr;
  std::vector<std::string> summary_column_names;  ///< its columns after "t"
  /// For an adaptive run with a joint-space estimate: a logger of that estimate and the
  /// true x (M_hat_ij, b_hat_i, then M_ij, b_i) at t = 0 and at the end (period: the
  /// duration), for the summary's param_error_final; nullptr otherwise.
  const SignalLogger* summary_end_logger = nullptr;
};

/// The instrumentation of `scenario` for the true robot `truth`.
Instrumentation MakeInstrumentation(const Scenario& scenario, const RobotSetup& truth);

}  // namespace iac
