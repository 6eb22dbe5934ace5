#pragma once

#include <Eigen/Core>

namespace iac {

/// A segment's normalized progress sigma (0 at its start, 1 at its end) and its first two
/// time derivatives (1/s, 1/s^2): the timing law a pose path moves its attitude on.
struct SegmentProgress {
  double sigma = 0.0, sigma_dot = 0.0, sigma_ddot = 0.0;
};

/// One piece of an EndEffectorTrajectory: a path point X(tau), its velocity and its
/// acceleration for the local time tau in [0, duration()] (s). Positions in m, velocities
/// in m/s, accelerations in m/s^2 (or whatever units the task coordinates have).
/// Segments are immutable values; Evaluate and Progress must not allocate.
class TrajectorySegment {
 public:
  virtual ~TrajectorySegment() = default;

  /// Number of task coordinates.
  virtual int dimension() const = 0;
  /// Duration, s (> 0).
  virtual double duration() const = 0;
  /// X, Xd and Xdd at local time tau (clamped to [0, duration()]); each has dimension().
  virtual void Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                        Eigen::Ref<Eigen::VectorXd> Xdd) const = 0;
  /// sigma(tau) and its derivatives at local time tau (clamped to [0, duration()]):
  /// sigma(0) = 0 and sigma(duration()) = 1, on the segment's own timing law.
  virtual SegmentProgress Progress(double tau) const = 0;

  /// X(0) and X(duration()).
  Eigen::VectorXd start_point() const;
  Eigen::VectorXd end_point() const;
};

}  // namespace iac
