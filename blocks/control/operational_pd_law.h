#pragma once

#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"
#include "plant/model/coordinates.h"

namespace iac {

/// The end-effector PD law, eq. (50):
///   Xdd_c = Xdd_d - k_v e_dot - k_p e,
/// with gains per axis (element-wise products), for a task of k coordinates in the
/// representation of blocks/task_space.h:
///  - a vector task (kPlanarPosition, kPosition, or any n): e = X - X_d, e_dot = Xd - Xd_d;
///  - kPose (X = [q; p], Xd = [w; v], k = 6): e = [e_R; p - p_d], e_dot = [w - w_d; v - v_d],
///    with e_R the rotation vector (log map, rad, in W) of q q_d^-1, the short way (the sign
///    of the product with w >= 0, so q and -q give the same error; AttitudeError). Why the
///    rotation vector: it is exact for large errors (its norm is the angle left to turn,
///    up to pi, along the axis to turn about), zero only at q = +-q_d, and its derivative is
///    w - w_d to first order, so eq. (50) acts on each axis as on a position.
///
/// Inputs: "X" measured end-effector pose (TaskPoseSize: n or 7; m, unit quaternion), "Xd"
/// its velocity (k; m/s, rad/s), "X_d", "Xd_d", "Xdd_d" the desired motion
/// (EndEffectorTrajectory). Output: "Xdd_c" commanded acceleration (k; m/s^2, rad/s^2),
/// direct feedthrough from every input. Parameters: "k_p" (1/s^2) and "k_v" (1/s), each of
/// size k; default 4 and 4 for every axis (the paper's Sec. VI).
class OperationalPdLaw : public LeafBlock {
 public:
  /// The default of every k_p and k_v entry: the paper's Sec. VI gain (1/s^2 and 1/s).
  static constexpr double kDefaultGain = 4.0;

  /// A vector task of `dimension` coordinates, default gains.
  OperationalPdLaw(std::string name, int dimension = 2);
  /// A vector task; gains given per coordinate, finite, of one nonzero size.
  OperationalPdLaw(std::string name, const Eigen::VectorXd& k_p, const Eigen::VectorXd& k_v);
  /// A task of `kind`, default gains; port sizes follow the kind.
  OperationalPdLaw(std::string name, TaskKind kind);
  /// A task of `kind` with gains per axis, finite, of size TaskDimension(kind).
  OperationalPdLaw(std::string name, TaskKind kind, const Eigen::VectorXd& k_p,
                   const Eigen::VectorXd& k_v);

  /// The task dimension k (the size of Xd and Xdd_c).
  int dimension() const { return dimension_; }
  /// Whether the task is a pose (kPose).
  bool is_pose() const { return pose_; }

 private:
  OperationalPdLaw(std::string name, bool pose, const Eigen::VectorXd& k_p,
                   const Eigen::VectorXd& k_v);
  void CalcXdd_c(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> Xdd_c) const;
  void CalcPoseXdd_c(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> Xdd_c) const;

  int dimension_;
  bool pose_;
  const InputPort *X_, *Xd_, *X_d_, *Xd_d_, *Xdd_d_;
  const Parameter *k_p_, *k_v_;
};

}  // namespace iac
