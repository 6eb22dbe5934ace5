#pragma once

#include <Eigen/Core>

#include "plant/model/task_frame.h"
#include "plant/simbody/simbody_system.h"

namespace iac {

/// The end-effector task of a SimbodySystem, read from a realized State (internal to
/// plant/): the task frame T's pose, velocity, acceleration, Jacobian and bias in the task
/// coordinates of plant/model/coordinates.h (planar tasks in the plane frame P: the base's plane
/// for a planar base, W otherwise).
class SimbodyTask {
 public:
  /// Simbody workspaces of one user (one per context or model), so the task is const.
  struct Scratch {
    SimTK::Matrix jacobian;  ///< 3 x nu (station) or 6 x nu (frame)
    SimTK::Array_<SimTK::MobilizedBodyIndex> bodies;
    SimTK::Array_<SimTK::Vec3> stations;
    SimTK::Vector_<SimTK::Vec3> station_bias;
    SimTK::Vector frame_bias;
  };

  SimbodyTask(const SimbodySystem& system, const TaskFrame& task, const std::string& frame);

  TaskKind kind() const { return kind_; }
  int dimension() const { return TaskDimension(kind_); }
  Scratch MakeScratch() const;

  /// Stage Position: the task pose (TaskPoseSize).
  void CalcPose(const SimTK::State& state, Eigen::Ref<Eigen::VectorXd> pose) const;
  /// Stage Velocity: the task velocity (k).
  void CalcVelocity(const SimTK::State& state, Eigen::Ref<Eigen::VectorXd> velocity) const;
  /// Stage Acceleration: the task acceleration (k).
  void CalcAcceleration(const SimTK::State& state, Eigen::Ref<Eigen::VectorXd> acceleration) const;
  /// Stage Position: the k x (robot u) Jacobian of the task velocity w.r.t. the robot's u.
  void CalcJacobian(const SimTK::State& state, Scratch& scratch,
                    Eigen::Ref<Eigen::MatrixXd> J) const;
  /// Stage Velocity: the bias J_dot u (k).
  void CalcBias(const SimTK::State& state, Scratch& scratch,
                Eigen::Ref<Eigen::VectorXd> bias) const;

 private:
  /// Task coordinates of a vector in W: the plane's x, y components for a planar task.
  void Project(const SimTK::Vec3& in_world, Eigen::Ref<Eigen::VectorXd> out) const;

  TaskKind kind_;
  const SimTK::MobilizedBody* body_;
  SimTK::Vec3 station_;  // T's origin in the body frame B
  SimTK::Rotation R_BT_;
  SimTK::Vec3 plane_origin_;  // o_P in W
  SimTK::Rotation R_WP_;
  int num_robot_u_;
};

}  // namespace iac
