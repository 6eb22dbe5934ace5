#pragma once

#include <Eigen/Core>

namespace iac {

/// The free-floating robot's dynamics H(q) vd + V(q, v) = [0; u] (zero gravity, no force or
/// torque on the base), partitioned into the base's rows/columns s (its velocity
/// coordinates, plant/model/coordinates.h: 6 free, 3 planar, 0 fixed) and the joints' m, and
/// reduced to the joints by eliminating the unactuated base, eq. (46):
///   H_m qdd_m + V_m = u_m,  H_m = H_mm - H_ms H_ss^-1 H_sm,  V_m = V_mq - H_ms H_ss^-1 V_s
/// (H_ms = H_sm^T; for a fixed base H_m = H_mm, V_m = V_mq). Units follow the coordinates:
/// kg m^2, kg m or kg in H; N m or N in V.
struct ReducedDynamics {
  Eigen::MatrixXd H_ss;  ///< nb x nb, base inertia of the whole system
  Eigen::MatrixXd H_sm;  ///< nb x n, base-joint coupling
  Eigen::MatrixXd H_mm;  ///< n x n, joint block of H
  Eigen::VectorXd V_s;   ///< nb, base rows of the Coriolis/centrifugal vector
  Eigen::VectorXd V_mq;  ///< n, joint rows of the Coriolis/centrifugal vector
  Eigen::MatrixXd H_m;   ///< n x n, reduced (generalized) inertia of eq. (46), symmetric
  Eigen::VectorXd V_m;   ///< n, reduced Coriolis/centrifugal vector of eq. (46)

  /// Zero-filled, sized for `num_base_v` base and `num_joints` joint coordinates (so queries
  /// never allocate).
  static ReducedDynamics Sized(int num_base_v, int num_joints) {
    ReducedDynamics d;
    d.H_ss.setZero(num_base_v, num_base_v);
    d.H_sm.setZero(num_base_v, num_joints);
    d.H_mm.setZero(num_joints, num_joints);
    d.V_s.setZero(num_base_v);
    d.V_mq.setZero(num_joints);
    d.H_m.setZero(num_joints, num_joints);
    d.V_m.setZero(num_joints);
    return d;
  }
};

}  // namespace iac
