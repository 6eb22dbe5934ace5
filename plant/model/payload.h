#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "plant/model/mass_properties.h"

namespace iac {

class RobotModel;

/// A rigid payload handled by the arm: a body with its own mass properties, held rigidly at
/// a pose on a frame of the robot (plant/model/robot_model.h) from its grasp to its release.
///
/// Schedule (times in s):
///  - no grasp_time: held from the start; with one: it floats free before it, starting at
///    its hold pose at the initial configuration with its frame's initial velocity (at rest
///    when the robot starts at rest; both plants do so), and is grasped at
///    grasp_time wherever it then is (its pose relative to the frame at that instant becomes
///    the hold pose), with the impulse a rigid capture needs: the velocities jump so that the
///    payload moves with the frame and the total momentum is unchanged;
///  - release_time: from then on it flies free (no impulse: it leaves with its velocity).
/// The paper's point mass at the tip is PointMass().
struct Payload {
  std::string name = "payload";
  /// The robot frame (a URDF link name, e.g. "tool") the payload is held on.
  std::string frame;
  /// X_FP: the payload frame P in that frame, m.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// In the payload frame P: mass (kg), centre of mass (m), inertia about it (kg m^2).
  MassProperties mass_properties;
  std::optional<double> grasp_time;
  std::optional<double> release_time;

  /// Held at P = the frame's origin from the start; the centre of mass at P's origin and the
  /// inertia of a small flat disc about P's z axis, (I/2, I/2, I) with I = `inertia` (the
  /// paper's point mass: mass at the tip, inertia 1e-6 kg m^2 about the plane normal).
  static Payload PointMass(std::string name, std::string frame, double mass, double inertia = 1e-6);

  /// Held at time t (s): grasped (or held from the start) and not yet released.
  bool HeldAt(double t) const;

  /// Throws RobotModelError naming the payload and the field: an unknown frame of `robot`,
  /// a non-rigid pose, unphysical mass properties, non-finite or negative times, a release
  /// not after the grasp.
  void Validate(const RobotModel& robot) const;
};

/// Validates every payload (names must be unique) against `robot`.
void ValidatePayloads(const std::vector<Payload>& payloads, const RobotModel& robot);

}  // namespace iac
