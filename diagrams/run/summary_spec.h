#pragma once

#include <vector>

#include <Eigen/Core>

#include "diagrams/scenario/scenario.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// What a run's summary needs to know of its scenario besides the log.
struct SummarySpec {
  bool adaptive = false;    ///< param_error_final is computed
  double total_mass = 1.0;  ///< kg, robot and payloads: the momentum scale
  double reach = 1.0;       ///< m, the arm's length: the angular momentum's scale
  std::vector<Scenario::Obstacle> obstacles;

  /// The spec of `scenario` with its true robot `truth`: the reach is the sum of the
  /// distances from each joint to the next, and from the last to the task frame.
  static SummarySpec Of(const Scenario& scenario, const RobotSetup& truth);
};

}  // namespace iac
