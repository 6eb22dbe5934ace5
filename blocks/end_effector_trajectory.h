#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "blocks/trajectory_segment.h"
#include "framework/leaf_block.h"

namespace iac {

/// The desired end-effector motion X_d(t) of the paper's Sec. VI (Fig. 2): a chain of
/// segments (TrapezoidalLine, CircularArc, ...) flown one after the other from
/// `start_time`. Before start_time it holds the first point at rest, after the last
/// segment the last point at rest.
///
/// Outputs (each of the path's dimension, no inputs, functions of time only):
///   "X_d"   desired position, m
///   "Xd_d"  desired velocity, m/s
///   "Xdd_d" desired acceleration, m/s^2
/// At a segment boundary t_k the outputs are those of the segment that starts there
/// (right-continuous). Every boundary is declared as an event with no handler, so
/// integrators end a step exactly on each discontinuity of Xd_d or Xdd_d.
class EndEffectorTrajectory : public LeafBlock {
 public:
  /// Requires at least one segment, all of one dimension, each starting where the previous
  /// one ends (to 1e-9 of the path's size), start_time >= 0; throws std::invalid_argument
  /// naming the offending segment.
  EndEffectorTrajectory(std::string name,
                        std::vector<std::shared_ptr<const TrajectorySegment>> segments,
                        double start_time = 0.0);

  int dimension() const { return dimension_; }
  int num_segments() const { return static_cast<int>(segments_.size()); }
  const TrajectorySegment& segment(int k) const { return *segments_.at(k); }
  /// t_0 = start_time, t_k = t_(k-1) + duration of segment k-1, ..., the end time; s.
  const std::vector<double>& boundary_times() const { return boundaries_; }
  double end_time() const { return boundaries_.back(); }

  /// X_d, Xd_d and Xdd_d at time t (s), as on the output ports. Does not allocate.
  void Evaluate(double t, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                Eigen::Ref<Eigen::VectorXd> Xdd) const;

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Scratch& Update(const BlockContext& context) const;

  std::vector<std::shared_ptr<const TrajectorySegment>> segments_;
  std::vector<double> boundaries_;
  int dimension_;
};

}  // namespace iac
