#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plant/model/coordinates.h"

/// The task-space representations every trajectory, PD law and task-space controller
/// shares (the TaskKind of plant/model/coordinates.h, k = TaskDimension(kind)):
///
///  task POSE X (ports "X", "X_d"), TaskPoseSize(kind) (plant/model/coordinates.h) numbers:
///    kPlanarPosition: (x, y), m, in the plane frame P;
///    kPosition:       (x, y, z), m, in W;
///    kPose:           [qw, qx, qy, qz, px, py, pz]: the unit quaternion (w, x, y, z) of the
///                     task frame's attitude R_WT, then its origin p_WT in W (m): the layout
///                     of a free base's q. q and -q are the same attitude; a desired path's
///                     quaternion is continuous in time, so its sign is not canonicalized.
///  task VELOCITY and ACCELERATION ("Xd", "Xd_d", "Xdd_d", "Xdd_c"), TaskDimension(kind)
///  = k numbers:
///    position tasks: the linear velocity (m/s) and acceleration (m/s^2) of the origin;
///    kPose: [w_WT (rad/s); v_WT (m/s)], both expressed in W, angular first as every spatial
///           vector, and their time derivatives [dw/dt (rad/s^2); dv/dt (m/s^2)].
/// The pose's time derivative is therefore not its velocity: dq/dt = 0.5 [0; w] * q.
namespace iac {

/// The rotation vector theta * a (rad) of `rotation`, the short way (theta in [0, pi]): the
/// same for q and -q, and for any positive scaling of q (it need not be normalized).
Eigen::Vector3d RotationVector(const Eigen::Quaterniond& rotation);

/// The attitude error of `actual` from `desired` as the rotation vector of
/// actual * desired^-1 (rad, expressed in W): zero when they agree, the short way, the same
/// for either sign of either quaternion. Its time derivative is w - w_d to first order.
Eigen::Vector3d AttitudeError(const Eigen::Quaterniond& actual, const Eigen::Quaterniond& desired);

}  // namespace iac
