#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

/// The one place for IAC's coordinate conventions (SI units, right-handed frames, ROS REP 103).
///
/// Generalized coordinates and velocities of a robot (plant/model/robot_model.h):
///   q = [q_base; q_arm], v = [v_base; v_arm], q_arm and v_arm in arm order (base outward);
///   arm joint i has one coordinate: an angle (rad) for revolute and continuous joints, a
///   displacement (m) for prismatic ones, and v = dq/dt (rad/s or m/s).
///
/// The base, by BaseKind (W = the inertial world frame, B = the base body frame):
///  - kFree (Simbody's Free mobilizer order), NumBaseQ = 7, NumBaseV = 6:
///      q_base = [qw, qx, qy, qz, px, py, pz]: the unit quaternion of R_WB, then p_WB (B's
///      origin in W, m);
///      v_base = [w_WB expressed in W (rad/s); v_WB, the velocity of B's origin in W (m/s)].
///    q_base is not integrated as v_base: d(quaternion)/dt = 0.5 [0; w_WB] * quaternion.
///  - kPlanar (Simbody's Planar mobilizer), NumBaseQ = NumBaseV = 3:
///      q_base = [theta, x, y]: B's attitude about the plane normal (rad) and B's origin (m)
///      in the plane frame P, whose z axis is the normal: X_PB = [Rz(theta), (x, y, 0)];
///      v_base = dq_base/dt.
///  - kFixed: no coordinates; B stays at a constant pose X_WB.
///
/// Spatial vectors (twists, wrenches) and pose-task Jacobians order angular first: [w; v].
///
/// Quaternions in the project API are (w, x, y, z), as Simbody's Quaternion and MuJoCo's quat.
/// Eigen::Quaterniond's constructor takes (w, x, y, z) but its coeffs() are (x, y, z, w):
/// convert only with the functions below. Reported quaternions use the sign with w >= 0.
///
/// MuJoCo's freejoint, for a body B on the world: qpos = [p_WB (3); quaternion of R_WB
/// (w, x, y, z) (4)], qvel = [v_WB in W (3); w_WB expressed in B (3)]. To ours:
///   q_base = [qpos(3..6); qpos(0..2)], v_base = [R_WB qvel(3..5); qvel(0..2)].
namespace iac {

/// How the base body is joined to the world.
enum class BaseKind { kFree, kPlanar, kFixed };

/// Coordinates of the base in q: 7, 3, 0.
constexpr int NumBaseQ(BaseKind kind) {
  return kind == BaseKind::kFree ? 7 : kind == BaseKind::kPlanar ? 3 : 0;
}

/// Coordinates of the base in v: 6, 3, 0.
constexpr int NumBaseV(BaseKind kind) {
  return kind == BaseKind::kFree ? 6 : kind == BaseKind::kPlanar ? 3 : 0;
}

/// "free", "planar", "fixed" (for messages and files).
constexpr const char* BaseKindName(BaseKind kind) {
  return kind == BaseKind::kFree ? "free" : kind == BaseKind::kPlanar ? "planar" : "fixed";
}

/// What the end-effector task controls (T = the task frame):
///  - kPlanarPosition: (x, y) of T's origin in the plane frame P (m) (P = the base's plane
///    for a planar base, W otherwise); velocity, acceleration: their derivatives (k = 2);
///  - kPosition: T's origin in W (m); its velocity and acceleration in W (k = 3);
///  - kPose: the pose [qw, qx, qy, qz, px, py, pz] of T in W (the attitude quaternion of
///    R_WT then the position, the layout of a free base's q: 7 numbers); velocity [w; v]
///    (T's angular velocity and its origin's velocity, in W) and acceleration [dw/dt; dv/dt]
///    (k = 6): angular first, as every spatial vector; the Jacobian rows are [w; v].
enum class TaskKind { kPlanarPosition, kPosition, kPose };

/// Rows of the task (its velocity's size): 2, 3, 6.
constexpr int TaskDimension(TaskKind kind) {
  return kind == TaskKind::kPlanarPosition ? 2 : kind == TaskKind::kPosition ? 3 : 6;
}

/// Size of the task pose: 2, 3, 7.
constexpr int TaskPoseSize(TaskKind kind) {
  return kind == TaskKind::kPlanarPosition ? 2 : kind == TaskKind::kPosition ? 3 : 7;
}

/// "planar_position", "position", "pose" (for messages and files).
constexpr const char* TaskKindName(TaskKind kind) {
  return kind == TaskKind::kPlanarPosition ? "planar_position"
         : kind == TaskKind::kPosition     ? "position"
                                           : "pose";
}

/// The quaternion (w, x, y, z) as an Eigen quaternion (not normalized).
inline Eigen::Quaterniond QuaternionFromWxyz(const Eigen::Ref<const Eigen::Vector4d>& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// The Eigen quaternion as (w, x, y, z), unchanged.
inline Eigen::Vector4d WxyzFromQuaternion(const Eigen::Quaterniond& quaternion) {
  return Eigen::Vector4d(quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z());
}

/// d/dt of the quaternion (w, x, y, z) of R_WB turning at w_WB (expressed in W, rad/s):
/// 0.5 [0; w_WB] * quaternion, with the quaternion as given, normalized or not (Simbody's
/// N(q) w of its Free mobilizer, so both plants integrate the same q).
inline Eigen::Vector4d QuaternionRate(const Eigen::Ref<const Eigen::Vector4d>& wxyz,
                                      const Eigen::Ref<const Eigen::Vector3d>& w_WB) {
  const Eigen::Vector4d e = 0.5 * wxyz;
  return Eigen::Vector4d(-e[1] * w_WB[0] - e[2] * w_WB[1] - e[3] * w_WB[2],
                         e[0] * w_WB[0] + e[3] * w_WB[1] - e[2] * w_WB[2],
                         -e[3] * w_WB[0] + e[0] * w_WB[1] + e[1] * w_WB[2],
                         e[2] * w_WB[0] - e[1] * w_WB[1] + e[0] * w_WB[2]);
}

/// The same rotation as a unit quaternion with w >= 0 (the sign every report uses).
inline Eigen::Quaterniond CanonicalQuaternion(const Eigen::Quaterniond& quaternion) {
  const Eigen::Quaterniond unit = quaternion.normalized();
  return unit.w() < 0.0 ? Eigen::Quaterniond(-unit.coeffs()) : unit;
}

}  // namespace iac
