#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "plant/model/coordinates.h"

namespace iac {

/// The one place that converts between IAC's coordinates (plant/model/coordinates.h) and MuJoCo's
/// qpos/qvel, for the layout plant/mujoco/mujoco_mjcf.h writes: the robot's base, its arm joints in
/// arm order, then each free body. Every block sits at the same offsets in q and qpos
/// (free 7, planar 3, joint 1) and in v and qvel (free 6, planar 3, joint 1).
///
/// Per block, ours <- MuJoCo's (W the world frame, B the block's body frame, R = R_WB from the
/// block's quaternion in q, normalized):
///  - free (a kFree base, every free body): q = [qw qx qy qz; p_WB] <- qpos = [p_WB; qw qx qy qz];
///    v = [w_WB in W; v_WB] <- qvel = [v_WB; w_WB in B]: v = [R qvel(3..5); qvel(0..2)]
///    (v_WB: the velocity of B's origin in W, m/s; w: rad/s);
///  - planar: q = [theta, x, y] <- qpos = [x, y, theta] (MuJoCo's slide x, slide y, hinge z in
///    the plane frame), and v likewise;
///  - an arm joint: the same number (rad or m).
/// So v = T qvel with T orthogonal (permutations and the rotations R), and the same T maps
/// MuJoCo's qacc to vdot (d/dt (R w_B) = R d/dt(w_B), because Rdot w_B = w_W x w_W = 0),
/// MuJoCo's generalized forces qfrc to ours (power f.v = qfrc.qvel), and the mass matrix:
/// M = T M_mujoco T^T.
class MujocoCoordinates {
 public:
  /// The layout of a robot with `num_joints` arm joints on a `base_kind` base and
  /// `num_free_bodies` free bodies after it.
  MujocoCoordinates(BaseKind base_kind, int num_joints, int num_free_bodies);

  int num_q() const { return num_q_; }
  int num_v() const { return num_v_; }

  /// "" if `q` has num_q() finite entries and every free block's quaternion is non-zero, else
  /// what is wrong ("q must hold 12 finite numbers, got (...)").
  std::string QProblem(const Eigen::Ref<const Eigen::VectorXd>& q) const;

  /// qpos from q (sizes num_q(); quaternions copied as they are, MuJoCo normalizes them).
  void QposFromQ(const Eigen::Ref<const Eigen::VectorXd>& q,
                 Eigen::Ref<Eigen::VectorXd> qpos) const;
  /// q from qpos.
  void QFromQpos(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                 Eigen::Ref<Eigen::VectorXd> q) const;
  /// qvel = T^T v at configuration q (also: MuJoCo's qfrc from our generalized force v).
  void QvelFromV(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& v,
                 Eigen::Ref<Eigen::VectorXd> qvel) const;
  /// v = T qvel at configuration q (also: vdot from qacc, our generalized force from qfrc).
  void VFromQvel(const Eigen::Ref<const Eigen::VectorXd>& q,
                 const Eigen::Ref<const Eigen::VectorXd>& qvel,
                 Eigen::Ref<Eigen::VectorXd> v) const;
  /// M = T M_mujoco T^T at q (both num_v() x num_v()), made exactly symmetric.
  void MassFromMujoco(const Eigen::Ref<const Eigen::VectorXd>& q,
                      const Eigen::Ref<const Eigen::MatrixXd>& M_mujoco,
                      Eigen::Ref<Eigen::MatrixXd> M) const;

 private:
  using StridedVector = Eigen::Ref<Eigen::VectorXd, 0, Eigen::InnerStride<>>;
  // x <- T x, and x <- T^T x, for x a vector in v's layout.
  void ApplyT(const Eigen::Ref<const Eigen::VectorXd>& q, StridedVector x) const;
  void ApplyTTranspose(const Eigen::Ref<const Eigen::VectorXd>& q, StridedVector x) const;

  // One free block: its offsets in q (and qpos) and in v (and qvel).
  struct FreeBlock {
    int q;
    int v;
  };
  bool planar_base_;
  int num_q_;
  int num_v_;
  std::vector<FreeBlock> free_blocks_;
};

}  // namespace iac
