#pragma once

#include <vector>

#include "plant/model/payload.h"
#include "plant/model/robot_model.h"
#include "simbody/Simbody.h"

namespace iac {

/// The Simbody multibody system of a RobotModel and its payloads (internal to plant/: the
/// model queries and the plant own one; no public header of plant/ includes Simbody).
///
/// Mobilized bodies, in mobilized-body (and so q/u) order:
///  - the base on Ground: Free (kFree: q = [quaternion; p], u = [w in W; v in W], Simbody's
///    order, which plant/model/coordinates.h adopts), Planar in the plane frame P (kPlanar: q = u =
///    (theta, x, y)), or Weld at X_WB (kFixed: none);
///  - arm link i = 1..n: Pin (revolute, continuous) or Slider (prismatic) on link i-1, its
///    inboard frame at the joint pose X_PJ turned so that the mobilizer's axis (Pin: z,
///    Slider: x) is the joint axis; q = u = the joint coordinate;
///  - each payload, on the body of its frame at its hold pose: welded (kWelded), or on a Free
///    mobilizer (Planar for a planar base) that is locked while the payload is held
///    (kLockable: 7 (3) more q, 6 (3) more u, zero while held).
/// So the robot's q and u come first, exactly as in plant/model/coordinates.h. Zero gravity; the
/// only force element is a Force::DiscreteForces holding the joint torques. Mass properties
/// are given to Simbody about each body's origin (MassProperties are about the centre of
/// mass: shifted here).
class SimbodySystem {
 public:
  enum class PayloadMode {
    kWelded,    ///< payloads rigidly part of their body (the models of controllers)
    kLockable,  ///< payloads that can be grasped and released (the plant)
  };

  /// `payloads` must be valid for `robot` (ValidatePayloads). In kLockable mode a payload is
  /// locked in the default state iff it is held from the start (no grasp_time).
  SimbodySystem(const RobotModel& robot, const std::vector<Payload>& payloads, PayloadMode mode);
  SimbodySystem(const SimbodySystem&) = delete;
  SimbodySystem& operator=(const SimbodySystem&) = delete;

  const RobotModel& robot() const { return robot_; }
  int num_joints() const { return robot_.num_joints(); }
  /// The robot's q and u sizes (the first entries of Simbody's).
  int num_robot_q() const { return robot_.num_q(); }
  int num_robot_u() const { return robot_.num_v(); }
  int num_payloads() const { return static_cast<int>(payloads_.size()); }
  const Payload& payload_spec(int k) const { return payloads_.at(k); }

  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::Force::DiscreteForces& torques() const { return torques_; }
  /// bodies()[i] of the RobotModel: 0 the base, i the link i.
  const SimTK::MobilizedBody& body(int i) const { return bodies_.at(i); }
  const SimTK::MobilizedBody& payload(int k) const { return payload_bodies_.at(k); }
  /// The body a frame of the robot is on, and the frame in that body's frame (X_BF).
  const SimTK::MobilizedBody& frame_body(const std::string& frame) const;
  SimTK::Transform frame_pose(const std::string& frame) const;

  /// Realized to Model: the robot at robot().DefaultQ() at rest, payloads at their hold
  /// poses (kLockable: locked when held from the start).
  const SimTK::State& default_state() const { return default_state_; }

 private:
  void AddBase();
  void AddLinks();
  void AddPayloads(PayloadMode mode);
  void CheckLayout() const;

  RobotModel robot_;
  std::vector<Payload> payloads_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  SimTK::Force::DiscreteForces torques_;
  std::vector<SimTK::MobilizedBody> bodies_;
  std::vector<SimTK::MobilizedBody> payload_bodies_;
  SimTK::State default_state_;
};

/// Conversions between Eigen and SimTK (plant/ internals).
SimTK::Transform ToSimbody(const Eigen::Isometry3d& pose);
SimTK::MassProperties ToSimbody(const MassProperties& mass_properties);

}  // namespace iac
