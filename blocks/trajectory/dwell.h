#pragma once

#include <Eigen/Core>

#include "blocks/trajectory/trajectory_segment.h"

namespace iac {

/// A hold: the path stays at `point` (any dimension, at rest) for `duration` s, while its
/// progress runs at a constant rate, sigma = tau / duration, so a pose path turns its
/// attitude at a constant angular velocity during the hold (with angular-velocity steps at
/// both ends). For a rest-to-rest turn in place use TrapezoidalLine(point, point, T).
class Dwell : public TrajectorySegment {
 public:
  /// Requires a finite, nonempty point and a finite duration > 0; throws
  /// std::invalid_argument naming what is wrong.
  Dwell(const Eigen::VectorXd& point, double duration);

  int dimension() const override { return static_cast<int>(point_.size()); }
  double duration() const override { return duration_; }
  void Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                Eigen::Ref<Eigen::VectorXd> Xdd) const override;
  SegmentProgress Progress(double tau) const override;

  const Eigen::VectorXd& point() const { return point_; }

 private:
  Eigen::VectorXd point_;
  double duration_;
};

}  // namespace iac
