#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

/// The one place for IAC's coordinate conventions (SI units, right-handed frames, ROS REP 103).
///
/// Generalized coordinates and velocities of a robot (plant/robot_model.h):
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

/// What the end-effector task controls:
///  - kPlanarPosition: (x, y) of the task frame's origin in the plane frame P (m);
///  - kPosition: the task frame's origin in W (m);
///  - kPose: [attitude; position] of the task frame in W, angular first as every spatial
///    vector (its Jacobian rows: [w; v]).
enum class TaskKind { kPlanarPosition, kPosition, kPose };

/// Rows of the task: 2, 3, 6.
constexpr int TaskDimension(TaskKind kind) {
  return kind == TaskKind::kPlanarPosition ? 2 : kind == TaskKind::kPosition ? 3 : 6;
}

/// The quaternion (w, x, y, z) as an Eigen quaternion (not normalized).
inline Eigen::Quaterniond QuaternionFromWxyz(const Eigen::Ref<const Eigen::Vector4d>& wxyz) {
  return Eigen::Quaterniond(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// The Eigen quaternion as (w, x, y, z), unchanged.
inline Eigen::Vector4d WxyzFromQuaternion(const Eigen::Quaterniond& quaternion) {
  return Eigen::Vector4d(quaternion.w(), quaternion.x(), quaternion.y(), quaternion.z());
}

/// The same rotation as a unit quaternion with w >= 0 (the sign every report uses).
inline Eigen::Quaterniond CanonicalQuaternion(const Eigen::Quaterniond& quaternion) {
  const Eigen::Quaterniond unit = quaternion.normalized();
  return unit.w() < 0.0 ? Eigen::Quaterniond(-unit.coeffs()) : unit;
}

}  // namespace iac
