#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "blocks/trajectory/trajectory_segment.h"

namespace iac {

/// The attitude of a pose path over one segment, moved by slerp on the segment's own timing
/// law sigma(t) (TrajectorySegment::Progress):
///   q(t)     = slerp(q_start, q_end, sigma) = exp(sigma theta a / 2) * q_start,
///   w(t)     = sigma_dot theta a        (rad/s, in W),
///   dw/dt(t) = sigma_ddot theta a       (rad/s^2, in W),
/// with theta a (theta in [0, pi], a a unit axis in W) the rotation vector of
/// q_end * q_start^-1 the short way (RotationVector, blocks/task_space.h). Quaternions are
/// (w, x, y, z), attitudes R_WT of the task frame T in the world W. q(t) is continuous and
/// starts at q_start as given; it ends at end() = q_end or -q_end, whichever the short way
/// reaches. An immutable value; Evaluate does not allocate.
class AttitudeSlerp {
 public:
  /// Requires finite quaternions of norm 1 to 1e-6 (they are normalized); throws
  /// std::invalid_argument saying which one is wrong.
  AttitudeSlerp(const Eigen::Vector4d& q_start, const Eigen::Vector4d& q_end);

  /// The normalized start attitude, as given.
  const Eigen::Quaterniond& start() const { return start_; }
  /// The normalized end attitude, with the sign the path arrives at.
  const Eigen::Quaterniond& end() const { return end_; }
  /// theta, rad, in [0, pi].
  double angle() const { return angle_; }
  /// a, unit, in W; zero when angle() == 0.
  const Eigen::Vector3d& axis() const { return axis_; }

  /// q (4: w, x, y, z), w (3, rad/s, in W) and dw/dt (3, rad/s^2, in W) at `progress`.
  void Evaluate(const SegmentProgress& progress, Eigen::Ref<Eigen::VectorXd> q,
                Eigen::Ref<Eigen::VectorXd> w, Eigen::Ref<Eigen::VectorXd> w_dot) const;

 private:
  Eigen::Quaterniond start_, end_;
  Eigen::Vector3d axis_;
  double angle_;
};

}  // namespace iac
