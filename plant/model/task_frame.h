#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plant/model/coordinates.h"

namespace iac {

/// The end-effector task of a robot: what is controlled (TaskKind, plant/model/coordinates.h) of
/// which frame. The task frame T is fixed on a robot frame F (a URDF link) at `offset`.
struct TaskFrame {
  TaskKind kind = TaskKind::kPlanarPosition;
  /// A frame of the robot; empty: the model's end effector (RobotModel::end_effector_frame).
  std::string frame;
  /// X_FT, m.
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();

  int dimension() const { return TaskDimension(kind); }
  int pose_size() const { return TaskPoseSize(kind); }
};

}  // namespace iac
