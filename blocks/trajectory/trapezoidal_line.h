#pragma once

#include <Eigen/Core>

#include "blocks/trajectory/trajectory_segment.h"

namespace iac {

/// A straight line from `from` to `to` (any dimension) in `duration` s with a trapezoidal
/// speed profile: constant acceleration over the first accel_fraction of the duration,
/// cruise at the peak speed, constant deceleration over the last decel_fraction. With both
/// fractions > 0 it is rest-to-rest; a zero fraction starts (or ends) the line at the peak
/// speed, i.e. with a velocity step. from == to is a dwell (at rest for the duration).
///
/// Peak speed v = L / (T (1 - (f_a + f_d) / 2)), L = |to - from|, T = duration.
/// Progress: sigma = s / L, the same trapezoidal law for a unit length (also when L = 0:
/// a dwell whose attitude turns rest-to-rest; Dwell is the constant-rate alternative).
class TrapezoidalLine : public TrajectorySegment {
 public:
  /// Requires duration > 0, fractions in [0, 1] with accel_fraction + decel_fraction <= 1,
  /// equal sizes and finite values; throws std::invalid_argument naming what is wrong.
  TrapezoidalLine(const Eigen::VectorXd& from, const Eigen::VectorXd& to, double duration,
                  double accel_fraction = 0.25, double decel_fraction = 0.25);

  int dimension() const override { return static_cast<int>(from_.size()); }
  double duration() const override { return duration_; }
  void Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                Eigen::Ref<Eigen::VectorXd> Xdd) const override;
  SegmentProgress Progress(double tau) const override;

  const Eigen::VectorXd& from() const { return from_; }
  const Eigen::VectorXd& to() const { return to_; }
  double length() const { return length_; }
  /// Cruise speed, m/s.
  double peak_speed() const { return peak_speed_; }
  double accel_time() const { return accel_time_; }
  double decel_time() const { return decel_time_; }

 private:
  /// Arc length s along a line of `length` with peak speed v, its rate and acceleration.
  struct Profile {
    double s, s_dot, s_ddot;
  };
  Profile ProfileAt(double tau, double v, double length) const;

  Eigen::VectorXd from_, to_, direction_;
  double duration_, length_, accel_time_, decel_time_, peak_speed_;
  double peak_rate_;  // of sigma, 1/s: peak_speed_ for a unit length
};

}  // namespace iac
