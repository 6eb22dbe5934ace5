#include "blocks/trajectory/trajectory_segment.h"

namespace iac {

namespace {

Eigen::VectorXd PointAt(const TrajectorySegment& segment, double tau) {
  Eigen::VectorXd X(segment.dimension()), Xd(segment.dimension()), Xdd(segment.dimension());
  segment.Evaluate(tau, X, Xd, Xdd);
  return X;
}

}  // namespace

Eigen::VectorXd TrajectorySegment::start_point() const { return PointAt(*this, 0.0); }

Eigen::VectorXd TrajectorySegment::end_point() const { return PointAt(*this, duration()); }

}  // namespace iac
