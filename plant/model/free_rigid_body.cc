#include "plant/model/free_rigid_body.h"

#include <Eigen/LU>

#include "plant/model/coordinates.h"

namespace iac {
namespace {

Eigen::Matrix3d Rotation(const Eigen::Ref<const Eigen::VectorXd>& pose) {
  return QuaternionFromWxyz(pose.head<4>()).normalized().toRotationMatrix();
}

}  // namespace

FreeRigidBody::FreeRigidBody(const MassProperties& mass_properties, bool planar)
    : mass_properties_(mass_properties),
      inverse_inertia_(mass_properties.inertia.inverse()),
      planar_(planar) {}

void FreeRigidBody::CalcDerivatives(const Eigen::Ref<const Eigen::VectorXd>& pose,
                                    const Eigen::Ref<const Eigen::VectorXd>& twist,
                                    Eigen::Ref<Eigen::VectorXd> pose_dot,
                                    Eigen::Ref<Eigen::VectorXd> twist_dot) const {
  const Eigen::Vector3d w = twist.head<3>();
  pose_dot.head<4>() = QuaternionRate(pose.head<4>(), w);
  pose_dot.tail<3>() = twist.tail<3>();
  const Eigen::Matrix3d R = Rotation(pose);
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();
  if (!planar_) {
    // In P's axes: I w_P' = -w_P x I w_P.
    const Eigen::Vector3d w_P = R.transpose() * w;
    alpha = -R * (inverse_inertia_ * w_P.cross(mass_properties_.inertia * w_P));
  }
  const Eigen::Vector3d r = R * mass_properties_.center_of_mass;
  twist_dot.head<3>() = alpha;
  twist_dot.tail<3>() = -alpha.cross(r) - w.cross(w.cross(r));
}

SystemMomentum FreeRigidBody::CalcMomentum(const Eigen::Ref<const Eigen::VectorXd>& pose,
                                           const Eigen::Ref<const Eigen::VectorXd>& twist) const {
  const Eigen::Matrix3d R = Rotation(pose);
  const Eigen::Vector3d w = twist.head<3>();
  const Eigen::Vector3d r = R * mass_properties_.center_of_mass;
  SystemMomentum h;
  h.angular = R * (mass_properties_.inertia * (R.transpose() * w));
  h.linear = mass_properties_.mass * (twist.tail<3>() + w.cross(r));
  h.center_of_mass = pose.tail<3>() + r;
  return h;
}

double FreeRigidBody::CalcKineticEnergy(const Eigen::Ref<const Eigen::VectorXd>& pose,
                                        const Eigen::Ref<const Eigen::VectorXd>& twist) const {
  const Eigen::Matrix3d R = Rotation(pose);
  const Eigen::Vector3d w_P = R.transpose() * twist.head<3>();
  const Eigen::Vector3d v_com =
      twist.tail<3>() + twist.head<3>().cross(R * mass_properties_.center_of_mass);
  return 0.5 *
         (mass_properties_.mass * v_com.squaredNorm() + w_P.dot(mass_properties_.inertia * w_P));
}

}  // namespace iac
