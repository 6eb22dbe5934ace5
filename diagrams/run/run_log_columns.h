#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "diagrams/run/log_table.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// Where a run's CSV (diagrams/scenario/signal_groups.h) holds the robot's motion: the base's q and
/// the joint angles (group "state"), the task pose and the desired pose ("tracking"), each
/// payload's pose ("payloads"). Reads them row by row in the layouts of plant/model/coordinates.h.
class RunLogColumns {
 public:
  /// The columns of `log` for a run of `setup` (its robot, payloads and task). Throws
  /// InputError naming `csv_path`, every missing column and the signal groups that log them.
  RunLogColumns(const LogTable& log, const RobotSetup& setup, const std::string& csv_path);

  /// t (s) at `row`.
  double Time(const LogTable& log, int row) const { return log.at(row, time_); }
  /// The robot's q at `row` (RobotModel::num_q(): base first, then the joints).
  Eigen::VectorXd RobotQ(const LogTable& log, int row) const;
  /// The position part of the task pose (ee_x, ee_y[, ee_z]) at `row`, in the task's
  /// coordinates: 2 numbers for a planar task, 3 otherwise (m).
  Eigen::VectorXd TaskPosition(const LogTable& log, int row) const;
  /// The same of the desired pose (ee_x_des, ...).
  Eigen::VectorXd DesiredPosition(const LogTable& log, int row) const;
  /// X_WP of payload `i` (setup's order) at `row`; its quaternion normalized.
  Eigen::Isometry3d PayloadPose(const LogTable& log, int row, int i) const;
  /// False if any value the animation reads at `row` is NaN or infinite.
  bool Finite(const LogTable& log, int row) const;

 private:
  int time_ = 0;
  std::vector<int> q_, position_, desired_;
  std::vector<std::vector<int>> payloads_;
};

}  // namespace iac
