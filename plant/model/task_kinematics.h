#pragma once

#include <Eigen/Core>

#include "plant/model/coordinates.h"

namespace iac {

/// The end-effector task's kinematics at one state, eqs. (47)-(48):
///   Xd = J_s v_s + J_m qd_m,   Xdd = J_s vd_s + J_m qdd_m + bias,
/// with v_s the base's velocity coordinates and qd_m the joint rates (plant/model/coordinates.h;
/// the task's pose, velocity and rows as TaskKind says there: rows [w; v] for a pose).
struct TaskKinematics {
  Eigen::VectorXd pose;      ///< TaskPoseSize: (x, y), (x, y, z) m, or [quaternion; position]
  Eigen::VectorXd velocity;  ///< k: m/s, or [rad/s; m/s]
  Eigen::MatrixXd J_s;       ///< k x (base v), w.r.t. the base's velocity coordinates
  Eigen::MatrixXd J_m;       ///< k x n, w.r.t. the joint rates
  /// k: J_s_dot v_s + J_m_dot qd_m, the velocity-only part of the acceleration (eq. 48).
  Eigen::VectorXd bias;

  /// Zero-filled, sized for a task of `kind` on a robot with `num_base_v` base velocity
  /// coordinates and `num_joints` joints (so queries never allocate).
  static TaskKinematics Sized(TaskKind kind, int num_base_v, int num_joints) {
    TaskKinematics t;
    const int k = TaskDimension(kind);
    t.pose.setZero(TaskPoseSize(kind));
    t.velocity.setZero(k);
    t.J_s.setZero(k, num_base_v);
    t.J_m.setZero(k, num_joints);
    t.bias.setZero(k);
    return t;
  }
};

}  // namespace iac
