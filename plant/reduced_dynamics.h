#pragma once

#include <Eigen/Core>

namespace iac {

/// The free-floating robot's dynamics H(q) qdd + V(q, qd) = [0; u_m] (zero gravity, no
/// force or torque on the base), partitioned into base rows/columns s = (theta, x, y) and
/// joint rows/columns m, and reduced to the joints by eliminating the unactuated base,
/// eq. (46): H_m qdd_m + V_m = u_m with
///   H_m = H_mm - H_ms H_ss^-1 H_sm,   V_m = V_mq - H_ms H_ss^-1 V_s   (H_ms = H_sm^T).
/// Units: the coordinates are rad and m, so H entries are kg m^2, kg m or kg, and V entries
/// N m or N. Base quantities are in the inertial frame.
struct ReducedDynamics {
  Eigen::MatrixXd H_ss;  ///< 3 x 3, base inertia of the whole system
  Eigen::MatrixXd H_sm;  ///< 3 x n, base-joint coupling
  Eigen::MatrixXd H_mm;  ///< n x n, joint block of H
  Eigen::VectorXd V_s;   ///< 3, base rows of the Coriolis/centrifugal vector
  Eigen::VectorXd V_mq;  ///< n, joint rows of the Coriolis/centrifugal vector
  Eigen::MatrixXd H_m;   ///< n x n, reduced (generalized) inertia of eq. (46), symmetric
  Eigen::VectorXd V_m;   ///< n, reduced Coriolis/centrifugal vector of eq. (46)

  /// Zero-filled, sized for an arm of `num_joints` joints (so queries never allocate).
  static ReducedDynamics Sized(int num_joints) {
    ReducedDynamics d;
    d.H_ss.setZero(3, 3);
    d.H_sm.setZero(3, num_joints);
    d.H_mm.setZero(num_joints, num_joints);
    d.V_s.setZero(3);
    d.V_mq.setZero(num_joints);
    d.H_m.setZero(num_joints, num_joints);
    d.V_m.setZero(num_joints);
    return d;
  }
};

}  // namespace iac
