#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "diagrams/scenario/scenario.h"
#include "diagrams/scenario/scenario_setup.h"
#include "framework/diagram.h"
#include "framework/signal_logger.h"
#include "plant/model/robot_model.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The closed loop of the paper's Fig. 1 for one scenario, as a diagram of four parts:
///
///   trajectory --X_d, Xd_d, Xdd_d--> controller --u--> plant
///   plant --X, Xd, q, qd, qdd, xdd_s, Xdd--> controller                 (the feedback)
///   trajectory, controller, plant --> instrumentation                    (logs, diagnostics)
///
/// "trajectory" flies the scenario's path (diagrams/scenario/scenario_path.h), "controller" is the
/// diagram of diagrams/experiment/controller_diagram.h, "plant" the true robot (Simbody or MuJoCo,
/// plant/plant_engine.h), "instrumentation" the diagram of
/// diagrams/experiment/instrumentation_diagram.h. Covariance resets, trajectory breakpoints, the
/// controller's samples and the payloads' grasps and releases are events of their blocks.
class ExperimentDiagram {
 public:
  /// Builds the diagram of a scenario read by ScenarioReader (so valid and resolved), with
  /// the robot the reader loaded (ScenarioRobot: loaded here under `policy` if the
  /// scenario's robot was changed since).
  explicit ExperimentDiagram(const Scenario& scenario, const PathPolicy& policy = {});

  const Scenario& scenario() const { return scenario_; }
  const RobotModel& robot() const { return *robot_; }
  const Diagram& diagram() const { return *diagram_; }
  const SignalLogger& logger() const { return *logger_; }
  /// The CSV columns after "t" (diagrams/scenario/signal_groups.h).
  const std::vector<std::string>& column_names() const { return column_names_; }
  /// The summary's logger, at every controller sample (Instrumentation::summary_logger).
  const SignalLogger& summary_logger() const { return *summary_logger_; }
  /// Its columns after "t".
  const std::vector<std::string>& summary_column_names() const { return summary_column_names_; }
  /// The joint-space estimate and the true x at t = 0 and at the end, or nullptr
  /// (Instrumentation::summary_end_logger).
  const SignalLogger* summary_end_logger() const { return summary_end_logger_; }
  /// The task pose, the desired pose and the held joint torques: what the divergence
  /// monitor watches.
  const OutputPort& task_pose() const;
  const OutputPort& desired_pose() const;
  const OutputPort& torques() const;
  /// The controller's estimate xbar and the plant's true x of eq. (13) (the joint rows of
  /// xbar are its first n (n + 1) numbers but for the direct extended law's [A | d]).
  const OutputPort& estimate() const;
  const OutputPort& true_parameters() const;

  /// The paper's symbol for each signal between the top-level parts (for `iac dot`):
  /// "plant.q" -> "q", "controller.u" -> "u", ...
  static const std::map<std::string, std::string>& SignalSymbols();

 private:
  Scenario scenario_;
  std::shared_ptr<const RobotModel> robot_;
  std::unique_ptr<Diagram> diagram_;
  const SignalLogger* logger_ = nullptr;
  std::vector<std::string> column_names_;
  const SignalLogger* summary_logger_ = nullptr;
  const SignalLogger* summary_end_logger_ = nullptr;
  std::vector<std::string> summary_column_names_;
};

}  // namespace iac
