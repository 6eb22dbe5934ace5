#include "plant/simbody/simbody_task.h"

namespace iac {

SimbodyTask::SimbodyTask(const SimbodySystem& system, const TaskFrame& task,
                         const std::string& frame)
    : kind_(task.kind), body_(&system.frame_body(frame)), num_robot_u_(system.num_robot_u()) {
  const SimTK::Transform X_BT = system.frame_pose(frame) * ToSimbody(task.offset);
  station_ = X_BT.p();
  R_BT_ = X_BT.R();
  const bool planar_base = system.robot().base_kind() == BaseKind::kPlanar;
  const SimTK::Transform X_WP =
      planar_base ? ToSimbody(system.robot().base_pose()) : SimTK::Transform();
  plane_origin_ = X_WP.p();
  R_WP_ = X_WP.R();
}

SimbodyTask::Scratch SimbodyTask::MakeScratch() const {
  Scratch s;
  s.bodies.assign(1, body_->getMobilizedBodyIndex());
  s.stations.assign(1, station_);
  s.station_bias.resize(1);
  s.frame_bias.resize(6);
  return s;
}

void SimbodyTask::Project(const SimTK::Vec3& in_world, Eigen::Ref<Eigen::VectorXd> out) const {
  if (kind_ == TaskKind::kPlanarPosition) {
    const SimTK::Vec3 in_plane = ~R_WP_ * in_world;
    out << in_plane[0], in_plane[1];
  } else {
    out << in_world[0], in_world[1], in_world[2];
  }
}

void SimbodyTask::CalcPose(const SimTK::State& state, Eigen::Ref<Eigen::VectorXd> pose) const {
  const SimTK::Vec3 p = body_->findStationLocationInGround(state, station_);
  if (kind_ != TaskKind::kPose) {
    Project(p - plane_origin_, pose);
    return;
  }
  const SimTK::Quaternion quaternion =
      (body_->getBodyRotation(state) * R_BT_).convertRotationToQuaternion();
  const double sign = quaternion[0] < 0.0 ? -1.0 : 1.0;  // reported with w >= 0
  for (int i = 0; i < 4; ++i) pose[i] = sign * quaternion[i];
  pose.tail<3>() << p[0], p[1], p[2];
}

void SimbodyTask::CalcVelocity(const SimTK::State& state,
                               Eigen::Ref<Eigen::VectorXd> velocity) const {
  const SimTK::Vec3 v = body_->findStationVelocityInGround(state, station_);
  if (kind_ != TaskKind::kPose) {
    Project(v, velocity);
    return;
  }
  const SimTK::Vec3& w = body_->getBodyAngularVelocity(state);
  velocity << w[0], w[1], w[2], v[0], v[1], v[2];
}

void SimbodyTask::CalcAcceleration(const SimTK::State& state,
                                   Eigen::Ref<Eigen::VectorXd> acceleration) const {
  const SimTK::Vec3 a = body_->findStationAccelerationInGround(state, station_);
  if (kind_ != TaskKind::kPose) {
    Project(a, acceleration);
    return;
  }
  const SimTK::Vec3& alpha = body_->getBodyAngularAcceleration(state);
  acceleration << alpha[0], alpha[1], alpha[2], a[0], a[1], a[2];
}

void SimbodyTask::CalcJacobian(const SimTK::State& state, Scratch& scratch,
                               Eigen::Ref<Eigen::MatrixXd> J) const {
  const SimTK::SimbodyMatterSubsystem& matter = body_->getMatterSubsystem();
  if (kind_ != TaskKind::kPose) {
    matter.calcStationJacobian(state, body_->getMobilizedBodyIndex(), station_, scratch.jacobian);
    for (int c = 0; c < num_robot_u_; ++c) {
      const SimTK::Vec3 column(scratch.jacobian(0, c), scratch.jacobian(1, c),
                               scratch.jacobian(2, c));
      Project(column, J.col(c));
    }
    return;
  }
  matter.calcFrameJacobian(state, body_->getMobilizedBodyIndex(), station_, scratch.jacobian);
  for (int c = 0; c < num_robot_u_; ++c) {
    for (int r = 0; r < 6; ++r) J(r, c) = scratch.jacobian(r, c);
  }
}

void SimbodyTask::CalcBias(const SimTK::State& state, Scratch& scratch,
                           Eigen::Ref<Eigen::VectorXd> bias) const {
  const SimTK::SimbodyMatterSubsystem& matter = body_->getMatterSubsystem();
  if (kind_ != TaskKind::kPose) {
    matter.calcBiasForStationJacobian(state, scratch.bodies, scratch.stations,
                                      scratch.station_bias);
    Project(scratch.station_bias[0], bias);
    return;
  }
  matter.calcBiasForFrameJacobian(state, scratch.bodies, scratch.stations, scratch.frame_bias);
  for (int r = 0; r < 6; ++r) bias[r] = scratch.frame_bias[r];
}

}  // namespace iac
