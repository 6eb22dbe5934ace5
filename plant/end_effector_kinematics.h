#pragma once

#include <Eigen/Core>

namespace iac {

/// End-effector (arm tip) kinematics in the inertial frame, eqs. (47)-(48):
///   xd = J_s xd_s + J_m qd_m,   xdd = J_s xdd_s + J_m qdd_m + bias,
/// with xd_s = (theta_dot, x_dot, y_dot) of the base and qd_m the joint rates.
struct EndEffectorKinematics {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  ///< m, inertial frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();  ///< m/s, inertial frame
  Eigen::MatrixXd J_s;  ///< 2 x 3, w.r.t. (theta_dot [rad/s], x_dot, y_dot [m/s]) of the base
  Eigen::MatrixXd J_m;  ///< 2 x n, m/rad, w.r.t. the joint rates
  /// m/s^2, J_s_dot xd_s + J_m_dot qd_m (the velocity-only part of the acceleration, eq. 48).
  Eigen::Vector2d bias = Eigen::Vector2d::Zero();
  /// 2 x n, generalized Jacobian J* = J_m - J_s H_ss^-1 H_sm: xd = J* qd_m when the
  /// system's linear and angular momentum are zero (free floating from rest).
  Eigen::MatrixXd J_star;

  /// Zero-filled, sized for an arm of `num_joints` joints.
  static EndEffectorKinematics Sized(int num_joints) {
    EndEffectorKinematics k;
    k.J_s.setZero(2, 3);
    k.J_m.setZero(2, num_joints);
    k.J_star.setZero(2, num_joints);
    return k;
  }
};

}  // namespace iac
