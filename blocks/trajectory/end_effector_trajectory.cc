#include "blocks/trajectory/end_effector_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "blocks/task_space.h"
#include "framework/number_text.h"
#include "plant/model/coordinates.h"

namespace iac {

namespace {

std::vector<std::shared_ptr<const TrajectorySegment>> Paths(
    const std::vector<PoseSegment>& segments) {
  std::vector<std::shared_ptr<const TrajectorySegment>> paths;
  for (const PoseSegment& s : segments) paths.push_back(s.path);
  return paths;
}

// The segments' attitudes; a bad quaternion is reported with its segment's index.
std::vector<AttitudeSlerp> Attitudes(const std::string& name,
                                     const std::vector<PoseSegment>& segments) {
  std::vector<AttitudeSlerp> attitudes;
  for (size_t k = 0; k < segments.size(); ++k) {
    try {
      attitudes.emplace_back(segments[k].q_start, segments[k].q_end);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("EndEffectorTrajectory '" + name + "': segment " +
                                  std::to_string(k) + ": " + e.what());
    }
  }
  return attitudes;
}

}  // namespace

class EndEffectorTrajectory::Scratch : public BlockScratch {
 public:
  Scratch(int pose_size, int velocity_size) : X(pose_size), Xd(velocity_size), Xdd(velocity_size) {}
  std::uint64_t epoch = 0;
  Eigen::VectorXd X, Xd, Xdd;
};

EndEffectorTrajectory::EndEffectorTrajectory(
    std::string name, std::vector<std::shared_ptr<const TrajectorySegment>> segments,
    double start_time)
    : EndEffectorTrajectory(std::move(name), std::move(segments), {}, start_time) {}

EndEffectorTrajectory::EndEffectorTrajectory(std::string name,
                                             const std::vector<PoseSegment>& segments,
                                             double start_time)
    : EndEffectorTrajectory(name, Paths(segments), Attitudes(name, segments), start_time) {}

EndEffectorTrajectory::EndEffectorTrajectory(
    std::string name, std::vector<std::shared_ptr<const TrajectorySegment>> segments,
    std::vector<AttitudeSlerp> attitudes, double start_time)
    : LeafBlock(std::move(name)), segments_(std::move(segments)), attitudes_(std::move(attitudes)) {
  ValidatePath(start_time);
  dimension_ = segments_.front()->dimension();
  boundaries_.push_back(start_time);
  for (const auto& s : segments_) boundaries_.push_back(boundaries_.back() + s->duration());
  ValidateAttitudes();
  DeclareOutput("X_d", pose_size(), &EndEffectorTrajectory::CalcX, Feedthrough::None());
  DeclareOutput("Xd_d", velocity_size(), &EndEffectorTrajectory::CalcXd, Feedthrough::None());
  DeclareOutput("Xdd_d", velocity_size(), &EndEffectorTrajectory::CalcXdd, Feedthrough::None());
  // Discontinuities of Xd_d / Xdd_d: mark them so no integration step crosses one.
  DeclareEventTimes("breakpoint", boundaries_, EventHandler());
}

std::string EndEffectorTrajectory::SegmentText(size_t k) const {
  return "EndEffectorTrajectory '" + name() + "': segment " + std::to_string(k);
}

void EndEffectorTrajectory::ValidatePath(double start_time) const {
  if (segments_.empty()) {
    throw std::invalid_argument("EndEffectorTrajectory '" + name() + "': the path has no segments");
  }
  if (!(start_time >= 0.0) || !std::isfinite(start_time)) {
    throw std::invalid_argument("EndEffectorTrajectory '" + name() +
                                "': start_time must be finite and >= 0 s, got " +
                                NumberText(start_time));
  }
  for (size_t k = 0; k < segments_.size(); ++k) {
    if (!segments_[k]) throw std::invalid_argument(SegmentText(k) + " is null");
  }
  const int dimension = has_attitude() ? 3 : segments_.front()->dimension();
  // Scale for the continuity tolerance: the size of the path.
  double scale = 1.0;
  for (const auto& s : segments_) {
    if (s->dimension() == dimension) {
      scale = std::max(
          {scale, s->start_point().cwiseAbs().maxCoeff(), s->end_point().cwiseAbs().maxCoeff()});
    }
  }
  for (size_t k = 0; k < segments_.size(); ++k) {
    const TrajectorySegment& s = *segments_[k];
    if (s.dimension() != dimension) {
      throw std::invalid_argument(
          SegmentText(k) + " has dimension " + std::to_string(s.dimension()) +
          (has_attitude() ? " but a pose path's positions have 3"
                          : " but segment 0 has " + std::to_string(dimension)));
    }
    if (!(s.duration() > 0.0) || !std::isfinite(s.duration())) {
      throw std::invalid_argument(SegmentText(k) + " has duration " + NumberText(s.duration()) +
                                  " s; durations must be finite and > 0 s");
    }
    if (k > 0) {
      const double gap = (s.start_point() - segments_[k - 1]->end_point()).norm();
      if (!(gap <= kContinuityTolerance * scale)) {
        throw std::invalid_argument(SegmentText(k) + " starts " + NumberText(gap) +
                                    " m away from where segment " + std::to_string(k - 1) +
                                    " ends; the path must be continuous");
      }
    }
  }
}

void EndEffectorTrajectory::ValidateAttitudes() const {
  for (size_t k = 1; k < attitudes_.size(); ++k) {
    const double gap = AttitudeError(attitudes_[k].start(), attitudes_[k - 1].end()).norm();
    if (!(gap <= 1e-9)) {
      throw std::invalid_argument(SegmentText(k) + " starts at an attitude " + NumberText(gap) +
                                  " rad away from the one segment " + std::to_string(k - 1) +
                                  " ends at; the attitude must be continuous (q_start of a "
                                  "segment = +-q_end of the one before)");
    }
  }
}

std::unique_ptr<BlockScratch> EndEffectorTrajectory::AllocateScratch() const {
  return std::make_unique<Scratch>(pose_size(), velocity_size());
}

const EndEffectorTrajectory::Scratch& EndEffectorTrajectory::Update(
    const BlockContext& context) const {
  auto& s = context.scratch<Scratch>();
  if (s.epoch != context.epoch()) {
    Evaluate(context.time(), s.X, s.Xd, s.Xdd);
    s.epoch = context.epoch();
  }
  return s;
}

void EndEffectorTrajectory::CalcX(const BlockContext& context,
                                  Eigen::Ref<Eigen::VectorXd> X) const {
  X = Update(context).X;
}

void EndEffectorTrajectory::CalcXd(const BlockContext& context,
                                   Eigen::Ref<Eigen::VectorXd> Xd) const {
  Xd = Update(context).Xd;
}

void EndEffectorTrajectory::CalcXdd(const BlockContext& context,
                                    Eigen::Ref<Eigen::VectorXd> Xdd) const {
  Xdd = Update(context).Xdd;
}

void EndEffectorTrajectory::Evaluate(double t, Eigen::Ref<Eigen::VectorXd> X,
                                     Eigen::Ref<Eigen::VectorXd> Xd,
                                     Eigen::Ref<Eigen::VectorXd> Xdd) const {
  if (t < boundaries_.front()) {
    EvaluateSegment(0, 0.0, X, Xd, Xdd);
    Xd.setZero();
    Xdd.setZero();
    return;
  }
  if (t >= boundaries_.back()) {
    EvaluateSegment(num_segments() - 1, segments_.back()->duration(), X, Xd, Xdd);
    if (has_attitude()) X.head<4>() = WxyzFromQuaternion(attitudes_.back().end());  // exactly
    Xd.setZero();
    Xdd.setZero();
    return;
  }
  // The segment k with t_k <= t < t_(k+1) (right-continuous at boundaries).
  const auto it = std::upper_bound(boundaries_.begin(), boundaries_.end(), t);
  const int k = static_cast<int>(it - boundaries_.begin()) - 1;
  EvaluateSegment(k, t - boundaries_[k], X, Xd, Xdd);
}

void EndEffectorTrajectory::EvaluateSegment(int k, double tau, Eigen::Ref<Eigen::VectorXd> X,
                                            Eigen::Ref<Eigen::VectorXd> Xd,
                                            Eigen::Ref<Eigen::VectorXd> Xdd) const {
  const TrajectorySegment& segment = *segments_[k];
  if (!has_attitude()) {
    segment.Evaluate(tau, X, Xd, Xdd);
    return;
  }
  // [q; p], [w; v], [dw/dt; dv/dt] (blocks/task_space.h).
  segment.Evaluate(tau, X.tail<3>(), Xd.tail<3>(), Xdd.tail<3>());
  attitudes_[k].Evaluate(segment.Progress(tau), X.head<4>(), Xd.head<3>(), Xdd.head<3>());
}

}  // namespace iac
