#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "blocks/trajectory/attitude_slerp.h"
#include "blocks/trajectory/trajectory_segment.h"
#include "framework/leaf_block.h"

namespace iac {

/// One segment of a pose path: the position of the task frame's origin in W (a segment of
/// dimension 3, m) and the task frame's attitude R_WT at its start and its end (unit
/// quaternions, w, x, y, z), moved by AttitudeSlerp on the segment's timing law.
struct PoseSegment {
  std::shared_ptr<const TrajectorySegment> path;
  Eigen::Vector4d q_start, q_end;
};

/// The desired end-effector motion X_d(t) of the paper's Sec. VI (Fig. 2): a chain of
/// segments (TrapezoidalLine, CircularArc, Dwell, ...) flown one after the other from
/// `start_time`. Before start_time it holds the first pose at rest, after the last
/// segment the last pose at rest. Two kinds of path:
///  - a position (vector) path of any dimension n (kPlanarPosition: 2, kPosition: 3):
///    X_d, Xd_d, Xdd_d are the segments' X, Xd, Xdd (n each);
///  - a pose path (kPose, PoseSegment): X_d = [q (4); p (3)], Xd_d = [w; v] and
///    Xdd_d = [dw/dt; dv/dt] (6 each, in W), the representation of blocks/task_space.h.
///
/// Outputs (no inputs, functions of time only):
///   "X_d"   desired pose (pose_size(): n or 7), m and unit quaternion
///   "Xd_d"  desired velocity (velocity_size(): n or 6), m/s and rad/s
///   "Xdd_d" desired acceleration (velocity_size()), m/s^2 and rad/s^2
/// At a segment boundary t_k the outputs are those of the segment that starts there
/// (right-continuous). Every boundary is declared as an event with no handler, so
/// integrators end a step exactly on each discontinuity of Xd_d or Xdd_d.
class EndEffectorTrajectory : public LeafBlock {
 public:
  /// How far (m) a segment may start from where the one before it ends, per metre of the
  /// path's size (its largest coordinate, at least 1 m).
  static constexpr double kContinuityTolerance = 1e-9;

  /// A position path. Requires at least one segment, all of one dimension, each starting
  /// where the previous one ends (to kContinuityTolerance of the path's size),
  /// start_time >= 0; throws
  /// std::invalid_argument naming the offending segment.
  EndEffectorTrajectory(std::string name,
                        std::vector<std::shared_ptr<const TrajectorySegment>> segments,
                        double start_time = 0.0);
  /// A pose path. Requires, besides the position path's conditions, paths of dimension 3
  /// and unit attitudes (to 1e-6), each segment starting at the attitude the previous one
  /// ends at (to 1e-9 rad, either sign); throws std::invalid_argument naming the segment.
  EndEffectorTrajectory(std::string name, const std::vector<PoseSegment>& segments,
                        double start_time = 0.0);

  /// Whether this is a pose path (kPose).
  bool has_attitude() const { return !attitudes_.empty(); }
  /// Size of X_d: the path's dimension, or 7 for a pose path.
  int pose_size() const { return has_attitude() ? 7 : dimension_; }
  /// Size of Xd_d and Xdd_d, the task dimension k: the path's dimension, or 6.
  int velocity_size() const { return has_attitude() ? 6 : dimension_; }
  /// The task dimension k (= velocity_size()).
  int dimension() const { return velocity_size(); }
  int num_segments() const { return static_cast<int>(segments_.size()); }
  /// The position path of segment k.
  const TrajectorySegment& segment(int k) const { return *segments_.at(k); }
  /// The attitude of segment k of a pose path.
  const AttitudeSlerp& attitude(int k) const { return attitudes_.at(k); }
  /// t_0 = start_time, t_k = t_(k-1) + duration of segment k-1, ..., the end time; s.
  const std::vector<double>& boundary_times() const { return boundaries_; }
  double end_time() const { return boundaries_.back(); }

  /// X_d (pose_size()), Xd_d and Xdd_d (velocity_size()) at time t (s), as on the output
  /// ports. Does not allocate.
  void Evaluate(double t, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                Eigen::Ref<Eigen::VectorXd> Xdd) const;

 private:
  class Scratch;
  EndEffectorTrajectory(std::string name,
                        std::vector<std::shared_ptr<const TrajectorySegment>> segments,
                        std::vector<AttitudeSlerp> attitudes, double start_time);
  void ValidatePath(double start_time) const;
  void ValidateAttitudes() const;
  std::string SegmentText(size_t k) const;
  void EvaluateSegment(int k, double tau, Eigen::Ref<Eigen::VectorXd> X,
                       Eigen::Ref<Eigen::VectorXd> Xd, Eigen::Ref<Eigen::VectorXd> Xdd) const;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Scratch& Update(const BlockContext& context) const;
  void CalcX(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> X) const;
  void CalcXd(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> Xd) const;
  void CalcXdd(const BlockContext& context, Eigen::Ref<Eigen::VectorXd> Xdd) const;

  std::vector<std::shared_ptr<const TrajectorySegment>> segments_;
  std::vector<AttitudeSlerp> attitudes_;  // one per segment for a pose path, else empty
  std::vector<double> boundaries_;
  int dimension_;  // of the position path
};

}  // namespace iac
