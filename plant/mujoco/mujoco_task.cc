#include "plant/mujoco/mujoco_task.h"

#include <stdexcept>
#include <string>

namespace iac {

Eigen::Isometry3d MujocoBodyPose(const mjData& data, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data.xmat + 9 * body);
  X.translation() = Eigen::Map<const Eigen::Vector3d>(data.xpos + 3 * body);
  return X;
}

Eigen::Matrix<double, 6, 1> MujocoAtPoint(const mjModel& model, const mjData& data,
                                          const mjtNum* com_based, int body,
                                          const Eigen::Vector3d& point) {
  Eigen::Matrix<double, 6, 1> out;
  mju_transformSpatial(out.data(), com_based, 0, point.data(),
                       data.subtree_com + 3 * model.body_rootid[body], nullptr);
  return out;
}

MujocoTask::MujocoTask(const RobotSetup& setup, const mjModel& model) : kind_(setup.task.kind) {
  const RobotModel& robot = setup.robot;
  const RobotFrame& frame = robot.frame(setup.task_frame_name());
  const std::string& body = robot.bodies()[frame.body].name;
  body_ = mj_name2id(&model, mjOBJ_BODY, body.c_str());
  if (body_ < 0) throw std::logic_error("MujocoTask: the MJCF has no body '" + body + "'");
  const Eigen::Isometry3d X_BT = frame.pose * setup.task.offset;
  station_ = X_BT.translation();
  R_BT_ = X_BT.linear();
  if (robot.base_kind() == BaseKind::kPlanar) X_WP_ = robot.base_pose();
}

MujocoTask::Scratch MujocoTask::MakeScratch(int nv) const {
  return Scratch{RowJacobian(3, nv), RowJacobian(3, nv), Eigen::VectorXd(nv)};
}

void MujocoTask::CalcPose(const mjData& data, Eigen::Ref<Eigen::VectorXd> pose) const {
  const Eigen::Isometry3d X_WB = MujocoBodyPose(data, body_);
  const Eigen::Vector3d p = X_WB * station_;
  if (kind_ == TaskKind::kPose) {
    pose << WxyzFromQuaternion(CanonicalQuaternion(Eigen::Quaterniond(X_WB.linear() * R_BT_))), p;
  } else if (kind_ == TaskKind::kPosition) {
    pose = p;
  } else {
    pose = (X_WP_.inverse() * p).head<2>();
  }
}

void MujocoTask::CalcVelocity(const mjModel& model, const mjData& data,
                              Eigen::Ref<Eigen::VectorXd> velocity) const {
  const Eigen::Vector3d p = MujocoBodyPose(data, body_) * station_;
  const Eigen::Matrix<double, 6, 1> V = MujocoAtPoint(model, data, data.cvel + 6 * body_, body_, p);
  if (kind_ == TaskKind::kPose) {
    velocity = V;
  } else if (kind_ == TaskKind::kPosition) {
    velocity = V.tail<3>();
  } else {
    velocity = (X_WP_.linear().transpose() * V.tail<3>()).head<2>();
  }
}

void MujocoTask::CalcJacobianAndBias(const mjModel& model, mjData& data,
                                     const MujocoCoordinates& coordinates,
                                     const Eigen::Ref<const Eigen::VectorXd>& q, Scratch& s,
                                     Eigen::Ref<Eigen::MatrixXd> J,
                                     Eigen::Ref<Eigen::VectorXd> bias) const {
  const Eigen::Vector3d p = MujocoBodyPose(data, body_) * station_;
  mj_jac(&model, &data, s.jacp.data(), s.jacr.data(), p.data(), body_);
  // The bias J_dot v: the task point's acceleration at qacc = 0 (data.qacc stays zero).
  mj_rnePostConstraint(&model, &data);
  Eigen::Matrix<double, 6, 1> a = MujocoAtPoint(model, data, data.cacc + 6 * body_, body_, p);
  const Eigen::Matrix<double, 6, 1> V = MujocoAtPoint(model, data, data.cvel + 6 * body_, body_, p);
  a.tail<3>() += V.head<3>().cross(V.tail<3>());  // spatial to classical
  const auto set_row = [&](int r, const auto& mujoco_row) {
    coordinates.VFromQvel(q, mujoco_row.transpose(), s.row);
    J.row(r) = s.row.transpose();
  };
  if (kind_ == TaskKind::kPlanarPosition) {
    const Eigen::Matrix<double, 2, 3> R_PW = X_WP_.linear().transpose().topRows<2>();
    s.jacr.topRows<2>().noalias() = R_PW * s.jacp;  // jacr is not needed: a workspace
    for (int r = 0; r < 2; ++r) set_row(r, s.jacr.row(r));
    bias = R_PW * a.tail<3>();
  } else if (kind_ == TaskKind::kPosition) {
    for (int r = 0; r < 3; ++r) set_row(r, s.jacp.row(r));
    bias = a.tail<3>();
  } else {
    for (int r = 0; r < 3; ++r) set_row(r, s.jacr.row(r));
    for (int r = 0; r < 3; ++r) set_row(3 + r, s.jacp.row(r));
    bias = a;
  }
}

}  // namespace iac
