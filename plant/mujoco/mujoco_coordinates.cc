#include "plant/mujoco/mujoco_coordinates.h"

#include <Eigen/Geometry>

#include "plant/model/robot_model_error.h"

namespace iac {
namespace {

constexpr int kFreeQ = 7;
constexpr int kFreeV = 6;

// R_WB of the free block whose quaternion (w, x, y, z) starts at q[offset].
Eigen::Matrix3d BlockRotation(const Eigen::Ref<const Eigen::VectorXd>& q, int offset) {
  return QuaternionFromWxyz(q.segment<4>(offset)).normalized().toRotationMatrix();
}

}  // namespace

MujocoCoordinates::MujocoCoordinates(BaseKind base_kind, int num_joints, int num_free_bodies)
    : planar_base_(base_kind == BaseKind::kPlanar),
      num_q_(NumBaseQ(base_kind) + num_joints + kFreeQ * num_free_bodies),
      num_v_(NumBaseV(base_kind) + num_joints + kFreeV * num_free_bodies) {
  if (base_kind == BaseKind::kFree) free_blocks_.push_back(FreeBlock{0, 0});
  const int robot_q = NumBaseQ(base_kind) + num_joints;
  const int robot_v = NumBaseV(base_kind) + num_joints;
  for (int k = 0; k < num_free_bodies; ++k) {
    free_blocks_.push_back(FreeBlock{robot_q + kFreeQ * k, robot_v + kFreeV * k});
  }
}

std::string MujocoCoordinates::QProblem(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  if (q.size() != num_q_ || !q.allFinite()) {
    return "q must hold " + std::to_string(num_q_) + " finite numbers, got " + VectorText(q);
  }
  for (const FreeBlock& block : free_blocks_) {
    if (!(q.segment<4>(block.q).norm() > 0.0)) {
      return "q's quaternion at q[" + std::to_string(block.q) + "] must be non-zero, got " +
             VectorText(q.segment<4>(block.q));
    }
  }
  return "";
}

void MujocoCoordinates::QposFromQ(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  Eigen::Ref<Eigen::VectorXd> qpos) const {
  qpos = q;
  if (planar_base_) qpos.head<3>() << q[1], q[2], q[0];
  for (const FreeBlock& block : free_blocks_) {
    qpos.segment<3>(block.q) = q.segment<3>(block.q + 4);
    qpos.segment<4>(block.q + 3) = q.segment<4>(block.q);
  }
}

void MujocoCoordinates::QFromQpos(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                                  Eigen::Ref<Eigen::VectorXd> q) const {
  q = qpos;
  if (planar_base_) q.head<3>() << qpos[2], qpos[0], qpos[1];
  for (const FreeBlock& block : free_blocks_) {
    q.segment<4>(block.q) = qpos.segment<4>(block.q + 3);
    q.segment<3>(block.q + 4) = qpos.segment<3>(block.q);
  }
}

void MujocoCoordinates::QvelFromV(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& v,
                                  Eigen::Ref<Eigen::VectorXd> qvel) const {
  qvel = v;
  ApplyTTranspose(q, qvel);
}

void MujocoCoordinates::VFromQvel(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& qvel,
                                  Eigen::Ref<Eigen::VectorXd> v) const {
  v = qvel;
  ApplyT(q, v);
}

void MujocoCoordinates::MassFromMujoco(const Eigen::Ref<const Eigen::VectorXd>& q,
                                       const Eigen::Ref<const Eigen::MatrixXd>& M_mujoco,
                                       Eigen::Ref<Eigen::MatrixXd> M) const {
  M = M_mujoco;
  for (int j = 0; j < num_v_; ++j) ApplyT(q, M.col(j));              // T M_mujoco
  for (int i = 0; i < num_v_; ++i) ApplyT(q, M.row(i).transpose());  // (T M_mujoco) T^T
  for (int j = 0; j < num_v_; ++j) {
    for (int i = j + 1; i < num_v_; ++i) M(i, j) = M(j, i) = 0.5 * (M(i, j) + M(j, i));
  }
}

void MujocoCoordinates::ApplyT(const Eigen::Ref<const Eigen::VectorXd>& q, StridedVector x) const {
  if (planar_base_) {
    const Eigen::Vector3d xy_theta = x.head<3>();
    x.head<3>() << xy_theta[2], xy_theta[0], xy_theta[1];
  }
  for (const FreeBlock& block : free_blocks_) {
    const Eigen::Vector3d linear = x.segment<3>(block.v);
    x.segment<3>(block.v) = BlockRotation(q, block.q) * x.segment<3>(block.v + 3);
    x.segment<3>(block.v + 3) = linear;
  }
}

void MujocoCoordinates::ApplyTTranspose(const Eigen::Ref<const Eigen::VectorXd>& q,
                                        StridedVector x) const {
  if (planar_base_) {
    const Eigen::Vector3d theta_xy = x.head<3>();
    x.head<3>() << theta_xy[1], theta_xy[2], theta_xy[0];
  }
  for (const FreeBlock& block : free_blocks_) {
    const Eigen::Vector3d angular_w = x.segment<3>(block.v);
    x.segment<3>(block.v) = x.segment<3>(block.v + 3);
    x.segment<3>(block.v + 3) = BlockRotation(q, block.q).transpose() * angular_w;
  }
}

}  // namespace iac
