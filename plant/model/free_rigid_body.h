#pragma once

#include <Eigen/Core>

#include "plant/model/mass_properties.h"
#include "plant/model/system_momentum.h"

namespace iac {

/// A rigid body flying free, with no force or torque on it (zero gravity): a released
/// payload. Its state is in W, in the free-base convention of plant/model/coordinates.h, P being
/// its body frame:
///   pose (7) = [qw qx qy qz; p_WP]: the quaternion of R_WP (normalized where used, not
///   required to be unit) and P's origin (m);
///   twist (6) = [w_WP; v_WP]: its angular velocity (rad/s) and the velocity of P's origin
///   (m/s), both in W.
class FreeRigidBody {
 public:
  /// `mass_properties` in P, physical (MassProperties::Problem() empty). `planar`: the body
  /// moves as on a planar robot's Planar payload mobilizer, turning only about the plane
  /// normal (its twist's w): its angular velocity stays constant instead of obeying Euler's
  /// equations in 3-D (the same when the normal is a principal axis).
  FreeRigidBody(const MassProperties& mass_properties, bool planar);

  double mass() const { return mass_properties_.mass; }

  /// pose_dot = [QuaternionRate(quaternion, w_WP); v_WP] and twist_dot = [dw/dt; a_WP]:
  /// Euler's equations dw/dt = -I_W^-1 (w x I_W w) in W (zero if planar) and an unaccelerated
  /// centre of mass, a_WP = -dw/dt x r - w x (w x r), r = R_WP c the centre of mass from P's
  /// origin (rad/s^2, m/s^2). Sizes 7 and 6; allocates nothing.
  void CalcDerivatives(const Eigen::Ref<const Eigen::VectorXd>& pose,
                       const Eigen::Ref<const Eigen::VectorXd>& twist,
                       Eigen::Ref<Eigen::VectorXd> pose_dot,
                       Eigen::Ref<Eigen::VectorXd> twist_dot) const;

  /// Its momentum in W: angular about its centre of mass I_W w (kg m^2/s), linear m v_com
  /// (kg m/s), and the centre of mass (m).
  SystemMomentum CalcMomentum(const Eigen::Ref<const Eigen::VectorXd>& pose,
                              const Eigen::Ref<const Eigen::VectorXd>& twist) const;

  /// 0.5 m |v_com|^2 + 0.5 w^T I_W w, J.
  double CalcKineticEnergy(const Eigen::Ref<const Eigen::VectorXd>& pose,
                           const Eigen::Ref<const Eigen::VectorXd>& twist) const;

 private:
  MassProperties mass_properties_;
  Eigen::Matrix3d inverse_inertia_;  // about the centre of mass, in P
  bool planar_;
};

}  // namespace iac
