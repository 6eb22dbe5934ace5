#pragma once

#include <cmath>

#include <Eigen/Core>

#include "blocks/trajectory/trajectory_segment.h"

namespace iac {

/// A circular arc flown at constant speed, in the plane (dimension 2) or in any plane of
/// 3-D space (dimension 3): phi(tau) = start_angle + omega tau with omega = sweep / duration,
/// and, with the in-plane unit vectors e1, e2 (e2 = normal x e1),
///   X   = center + r (cos phi e1 + sin phi e2),
///   Xd  = r omega (-sin phi e1 + cos phi e2)        (speed r |omega|),
///   Xdd = -r omega^2 (cos phi e1 + sin phi e2)      (centripetal, |Xdd| = speed^2 / r).
/// In the plane e1 = (1, 0), e2 = (0, 1) (the normal is +z: sweep > 0 is counterclockwise);
/// in 3-D e1 is the start direction, start_angle is 0 and sweep > 0 turns right-handedly
/// about the normal. An arc joined to a rest-to-rest line therefore starts and ends with a
/// velocity step (the paper's half circle around the obstacle, Sec. VI and Fig. 2). Angles
/// in rad, lengths in m. Progress: sigma = tau / duration (constant rate, as the speed).
class CircularArc : public TrajectorySegment {
 public:
  /// The planar arc. Requires radius > 0, sweep != 0 (a zero-length arc is rejected),
  /// duration > 0, all finite; throws std::invalid_argument naming what is wrong.
  CircularArc(const Eigen::Vector2d& center, double radius, double start_angle, double sweep,
              double duration);
  /// The arc in 3-D about `center` in the plane normal to `normal`, starting at
  /// center + radius * start_direction. normal and start_direction need not be unit (they
  /// are normalized) but must be nonzero and perpendicular (|n.u| <= 1e-9 for the unit
  /// vectors); the other requirements are the planar constructor's.
  CircularArc(const Eigen::Vector3d& center, double radius, const Eigen::Vector3d& normal,
              const Eigen::Vector3d& start_direction, double sweep, double duration);
  /// The planar arc that starts at `start` and turns by `sweep` about `center`.
  static CircularArc FromStart(const Eigen::Vector2d& start, const Eigen::Vector2d& center,
                               double sweep, double duration);
  /// The 3-D arc that starts at `start` and turns by `sweep` about the axis through
  /// `center` along `normal`; start - center must be perpendicular to the normal.
  static CircularArc FromStart(const Eigen::Vector3d& start, const Eigen::Vector3d& center,
                               const Eigen::Vector3d& normal, double sweep, double duration);

  int dimension() const override { return static_cast<int>(center_.size()); }
  double duration() const override { return duration_; }
  void Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                Eigen::Ref<Eigen::VectorXd> Xdd) const override;
  SegmentProgress Progress(double tau) const override;

  /// m, of dimension().
  const Eigen::VectorXd& center() const { return center_; }
  double radius() const { return radius_; }
  /// The unit normal of the arc's plane ((0, 0, 1) for a planar arc).
  const Eigen::Vector3d& normal() const { return normal_; }
  double start_angle() const { return start_angle_; }
  double sweep() const { return sweep_; }
  /// Constant speed r |sweep| / duration, m/s.
  double speed() const { return radius_ * std::abs(sweep_) / duration_; }

 private:
  void Validate() const;

  Eigen::VectorXd center_, e1_, e2_;
  Eigen::Vector3d normal_;
  double radius_, start_angle_, sweep_, duration_;
};

}  // namespace iac
