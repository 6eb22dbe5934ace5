#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "blocks/end_effector_trajectory.h"

namespace iac {

/// Our reconstruction of the end-effector path of the paper's Fig. 2, in the inertial frame.
/// The paper gives no numbers; this path keeps the paper's shape (line, half circle around
/// an obstacle flown faster, line) but stays small and mostly radial to the system's centre
/// of mass, because with the paper's light spacecraft (41.5 kg m^2) a larger path makes the
/// loaded arm spin the base until q2 reaches 0 even under a perfect model. All numbers in
/// one place:
///   S = (1.5, sqrt 3) (the initial end effector), u = (cos 36.61 deg, sin 36.61 deg);
///   line 1: S -> A = S + 0.25 u, t = 0..3 s, trapezoid 50% accelerate, 25% cruise, 25%
///           decelerate (slow at the 0.5 s release);
///   half circle: A -> B = A + 0.30 u around C = A + 0.15 u, radius 0.15, bulging to the
///           right of u, at 1.5 times line 1's cruise speed (velocity steps at A and B);
///   line 2: B -> F = B + 0.20 u over 2 s, trapezoid 25/50/25; then F is held.
///   Obstacle: a disc of radius 0.08 m at C.
struct PaperPath {
  static constexpr double kDirectionDeg = 36.61;
  static constexpr double kLine1Length = 0.25, kLine1Duration = 3.0;
  static constexpr double kLine1Accel = 0.50, kLine1Decel = 0.25;
  static constexpr double kArcRadius = 0.15, kArcSpeedFactor = 1.5;
  static constexpr double kLine2Length = 0.20, kLine2Duration = 2.0;
  static constexpr double kLine2Accel = 0.25, kLine2Decel = 0.25;
  static constexpr double kObstacleRadius = 0.08;

  static Eigen::Vector2d Start();           ///< S, m
  static Eigen::Vector2d Direction();       ///< u
  static Eigen::Vector2d ObstacleCenter();  ///< C, m
  /// Time at which the arc ends and line 2 begins, s.
  static double ArcDuration();
  /// The trajectory block flying the path from t = 0.
  static std::unique_ptr<EndEffectorTrajectory> MakeTrajectory(const std::string& name);
};

}  // namespace iac
