#pragma once

#include <vector>

#include "plant/robot_parameters.h"
#include "simbody/Simbody.h"

namespace iac {

/// The Simbody multibody system of a planar free-floating robot built from
/// RobotParameters (internal to plant/: FreeFloatingModel and FreeFloatingPlant own one).
///
/// Bodies, in mobilized-body (and so q/u) order:
///  - base: Planar mobilizer on Ground, q = u = (theta, x, y) (attitude about z, position
///    of the base's centre of mass in the inertial frame; Simbody's Planar speeds are the
///    time derivatives of its coordinates);
///  - link i = 1..n: Pin mobilizer about z at joint i, q = u = q_m(i) (rad, rad/s);
///  - payload (if payload_mass > 0): a point mass of `payload_inertia` at the tip of link n,
///    either welded (kWelded: no coordinates) or on a Planar mobilizer relative to the tip
///    that is locked by default at q = 0 (kReleasable: 3 more q and u; unlock = release).
/// Zero gravity; the only force element is a Force::DiscreteForces holding joint torques.
/// Masses in kg, lengths in m, inertias in kg m^2; each MassProperties is about the body
/// origin (joint for links, centre of mass for the base and payload).
class SimbodyRobot {
 public:
  enum class Payload { kNone, kWelded, kReleasable };

  /// Validates `parameters` (std::invalid_argument naming the field). A payload_mass of 0
  /// means no payload body whatever `payload` says.
  SimbodyRobot(const RobotParameters& parameters, Payload payload);
  SimbodyRobot(const SimbodyRobot&) = delete;
  SimbodyRobot& operator=(const SimbodyRobot&) = delete;

  int num_joints() const { return static_cast<int>(links_.size()); }
  /// Robot coordinates 3 + n (base then joints); they come first in Simbody's q and u.
  int num_robot_coordinates() const { return 3 + num_joints(); }
  bool has_payload_body() const { return has_payload_; }
  bool releasable() const { return has_payload_ && payload_mode_ == Payload::kReleasable; }

  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::Force::DiscreteForces& torques() const { return torques_; }
  const SimTK::MobilizedBody& base() const { return base_; }
  const SimTK::MobilizedBody& link(int i) const { return links_.at(i); }
  const SimTK::MobilizedBody& last_link() const { return links_.back(); }
  /// Only when has_payload_body().
  const SimTK::MobilizedBody& payload() const { return payload_; }
  /// The end-effector tip in the last link's frame, m: (length_n, 0, 0).
  const SimTK::Vec3& tip_station() const { return tip_; }
  /// The realized-to-Model default state: everything zero except q_m =
  /// initial_joint_angles; the releasable payload locked at the tip.
  const SimTK::State& default_state() const { return default_state_; }

 private:
  Payload payload_mode_;
  bool has_payload_ = false;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::DiscreteForces torques_;
  SimTK::MobilizedBody base_;
  std::vector<SimTK::MobilizedBody> links_;
  SimTK::MobilizedBody payload_;
  SimTK::Vec3 tip_;
  SimTK::State default_state_;
};

}  // namespace iac
