#pragma once

#include <cmath>

#include <Eigen/Core>

#include "blocks/trajectory_segment.h"

namespace iac {

/// A planar circular arc flown at constant speed: phi(tau) = start_angle + omega tau with
/// omega = sweep / duration, and
///   X   = center + r [cos phi, sin phi],
///   Xd  = r omega [-sin phi, cos phi]          (speed r |omega|),
///   Xdd = -r omega^2 [cos phi, sin phi]        (centripetal, |Xdd| = speed^2 / r).
/// An arc joined to a rest-to-rest line therefore starts and ends with a velocity step
/// (the paper's half circle around the obstacle, Sec. VI and Fig. 2). Angles in rad
/// (sweep > 0 is counterclockwise), lengths in m.
class CircularArc : public TrajectorySegment {
 public:
  /// Requires radius > 0, sweep != 0 (a zero-length arc is rejected), duration > 0, all
  /// finite; throws std::invalid_argument naming what is wrong.
  CircularArc(const Eigen::Vector2d& center, double radius, double start_angle, double sweep,
              double duration);
  /// The arc that starts at `start` and turns by `sweep` about `center`.
  static CircularArc FromStart(const Eigen::Vector2d& start, const Eigen::Vector2d& center,
                               double sweep, double duration);

  int dimension() const override { return 2; }
  double duration() const override { return duration_; }
  void Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                Eigen::Ref<Eigen::VectorXd> Xdd) const override;

  const Eigen::Vector2d& center() const { return center_; }
  double radius() const { return radius_; }
  double start_angle() const { return start_angle_; }
  double sweep() const { return sweep_; }
  /// Constant speed r |sweep| / duration, m/s.
  double speed() const { return radius_ * std::abs(sweep_) / duration_; }

 private:
  Eigen::Vector2d center_;
  double radius_, start_angle_, sweep_, duration_;
};

}  // namespace iac
