#pragma once

#include <vector>

#include <Eigen/Core>

#include "plant/model/link_parameters.h"

namespace iac {

/// Mass and geometry of a planar free-floating space robot: a spacecraft base (free in the
/// plane: attitude and position, never forced) carrying a serial arm of N revolute links,
/// and an optional point-mass payload held at the end-effector tip. Defaults are the
/// paper's Tables 1-2 (Sec. VI) without a payload.
///
/// Frames: the base frame has its origin at the spacecraft's centre of mass; joint 1 sits
/// at `mount` in it; link i rotates by q_m(i) relative to link i-1 (the base for i = 1).
struct RobotParameters {
  double base_mass = 500.0;         ///< kg
  double base_inertia = 41.5;       ///< kg m^2, about the base's centre of mass
  double base_size = 1.0;           ///< m, side of the spacecraft (geometry only, no dynamics)
  Eigen::Vector2d mount{0.5, 0.0};  ///< m, joint 1 in the base frame
  std::vector<LinkParameters> links{LinkParameters{}, LinkParameters{}};
  double payload_mass = 0.0;      ///< kg, 0 = no payload
  double payload_inertia = 1e-6;  ///< kg m^2, about the payload's centre (the tip)
  /// rad, q_m at t = 0 (Table 2: (0, 2 pi / 3)); size num_joints().
  Eigen::VectorXd initial_joint_angles = DefaultJointAngles();

  /// The paper's Tables 1-2: spacecraft 500 kg, 1 m, 41.5 kg m^2; two links of 2 m,
  /// 25 kg, 8.3 kg m^2 about their mid-length centres of mass; joint 1 at (0.5, 0);
  /// q_m(0) = (0, 2 pi / 3); no payload.
  static RobotParameters Paper();

  int num_joints() const { return static_cast<int>(links.size()); }

  /// Throws std::invalid_argument naming the first bad field and its value, e.g.
  /// "RobotParameters: links[1].mass must be > 0, got -3". Checks: at least one link;
  /// masses, inertias, lengths and base_size > 0 and finite; 0 <= com_offset finite;
  /// payload_mass >= 0, payload_inertia > 0; mount finite; initial_joint_angles of size
  /// num_joints() and finite.
  void Validate() const;

 private:
  static Eigen::VectorXd DefaultJointAngles();
};

}  // namespace iac
