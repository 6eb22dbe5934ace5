#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plant/model/robot_setup.h"
#include "plant/mujoco/mujoco_coordinates.h"
#include "plant/mujoco/mujoco_load.h"

namespace iac {

/// X_WB of MuJoCo body `body` from mj_kinematics (xmat is row-major).
Eigen::Isometry3d MujocoBodyPose(const mjData& data, int body);

/// The spatial vector `com_based` of body `body` (MuJoCo's cvel or cacc: [angular; linear]
/// at the subtree centre of mass of its root, in W's axes) at the point `point` in W.
Eigen::Matrix<double, 6, 1> MujocoAtPoint(const mjModel& model, const mjData& data,
                                          const mjtNum* com_based, int body,
                                          const Eigen::Vector3d& point);

/// The end-effector task of a RobotSetup in its MuJoCo model (the MJCF of
/// plant/mujoco/mujoco_mjcf.h), read from an mjData whose kinematics and velocities MuJoCo
/// computed (mj_kinematics, mj_comPos, mj_comVel); internal to plant/ (the MuJoCo plant and
/// model share it, as SimbodyTask on Simbody). Task coordinates as plant/model/coordinates.h:
/// planar tasks in the plane frame P (the base's plane for a planar base, W otherwise).
class MujocoTask {
 public:
  using RowJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  /// Workspaces of one user (one per context or data), so the task is const.
  struct Scratch {
    RowJacobian jacp, jacr;  ///< 3 x nv, MuJoCo's qvel coordinates
    Eigen::VectorXd row;     ///< nv
  };

  /// The task of `setup` in `model` (loaded from its MJCF: the task frame's body by name).
  MujocoTask(const RobotSetup& setup, const mjModel& model);

  TaskKind kind() const { return kind_; }
  /// The MuJoCo body carrying the task frame T.
  int body() const { return body_; }
  Scratch MakeScratch(int nv) const;

  /// The task pose (TaskPoseSize).
  void CalcPose(const mjData& data, Eigen::Ref<Eigen::VectorXd> pose) const;
  /// The task velocity (k).
  void CalcVelocity(const mjModel& model, const mjData& data,
                    Eigen::Ref<Eigen::VectorXd> velocity) const;
  /// The k x nv Jacobian J of the task velocity w.r.t. our v at q (mj_jac at T's origin,
  /// columns turned by `coordinates`: J = J_mujoco T^T), and the bias J_dot v (k): T's
  /// acceleration at zero generalized acceleration, from mj_rnePostConstraint, which needs
  /// data.qacc = 0 (never written by the users of this class).
  void CalcJacobianAndBias(const mjModel& model, mjData& data, const MujocoCoordinates& coordinates,
                           const Eigen::Ref<const Eigen::VectorXd>& q, Scratch& scratch,
                           Eigen::Ref<Eigen::MatrixXd> J, Eigen::Ref<Eigen::VectorXd> bias) const;

 private:
  TaskKind kind_;
  int body_;
  Eigen::Vector3d station_;  // T's origin in the body frame, m
  Eigen::Matrix3d R_BT_;
  Eigen::Isometry3d X_WP_ = Eigen::Isometry3d::Identity();  // the task plane (planar base)
};

}  // namespace iac
