#include "blocks/end_effector_trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "framework/number_text.h"

namespace iac {

class EndEffectorTrajectory::Scratch : public BlockScratch {
 public:
  explicit Scratch(int dimension) : X(dimension), Xd(dimension), Xdd(dimension) {}
  std::uint64_t epoch = 0;
  Eigen::VectorXd X, Xd, Xdd;
};

EndEffectorTrajectory::EndEffectorTrajectory(
    std::string name, std::vector<std::shared_ptr<const TrajectorySegment>> segments,
    double start_time)
    : LeafBlock(std::move(name)), segments_(std::move(segments)) {
  if (segments_.empty()) {
    throw std::invalid_argument("EndEffectorTrajectory '" + this->name() +
                                "': the path has no segments");
  }
  if (!(start_time >= 0.0) || !std::isfinite(start_time)) {
    throw std::invalid_argument("EndEffectorTrajectory '" + this->name() +
                                "': start_time must be finite and >= 0 s, got " +
                                NumberText(start_time));
  }
  for (size_t k = 0; k < segments_.size(); ++k) {
    if (!segments_[k]) {
      throw std::invalid_argument("EndEffectorTrajectory '" + this->name() + "': segment " +
                                  std::to_string(k) + " is null");
    }
  }
  dimension_ = segments_.front()->dimension();
  // Scale for the continuity tolerance: the size of the path.
  double scale = 1.0;
  for (const auto& s : segments_) {
    if (s->dimension() == dimension_) {
      scale = std::max(
          {scale, s->start_point().cwiseAbs().maxCoeff(), s->end_point().cwiseAbs().maxCoeff()});
    }
  }
  boundaries_.push_back(start_time);
  for (size_t k = 0; k < segments_.size(); ++k) {
    const TrajectorySegment& s = *segments_[k];
    const std::string which =
        "EndEffectorTrajectory '" + this->name() + "': segment " + std::to_string(k);
    if (s.dimension() != dimension_) {
      throw std::invalid_argument(which + " has dimension " + std::to_string(s.dimension()) +
                                  " but segment 0 has " + std::to_string(dimension_));
    }
    if (!(s.duration() > 0.0) || !std::isfinite(s.duration())) {
      throw std::invalid_argument(which + " has duration " + NumberText(s.duration()) +
                                  " s; durations must be finite and > 0 s");
    }
    if (k > 0) {
      const double gap = (s.start_point() - segments_[k - 1]->end_point()).norm();
      if (!(gap <= 1e-9 * scale)) {
        throw std::invalid_argument(which + " starts " + NumberText(gap) +
                                    " m away from where segment " + std::to_string(k - 1) +
                                    " ends; the path must be continuous");
      }
    }
    boundaries_.push_back(boundaries_.back() + s.duration());
  }
  auto calc = [this](int which) {
    return [this, which](const BlockContext& context, Eigen::Ref<Eigen::VectorXd> out) {
      const Scratch& s = Update(context);
      out = which == 0 ? s.X : (which == 1 ? s.Xd : s.Xdd);
    };
  };
  DeclareOutput("X_d", dimension_, calc(0), Feedthrough::None());
  DeclareOutput("Xd_d", dimension_, calc(1), Feedthrough::None());
  DeclareOutput("Xdd_d", dimension_, calc(2), Feedthrough::None());
  // Discontinuities of Xd_d / Xdd_d: mark them so no integration step crosses one.
  DeclareEventTimes("breakpoint", boundaries_, EventHandler());
}

std::unique_ptr<BlockScratch> EndEffectorTrajectory::AllocateScratch() const {
  return std::make_unique<Scratch>(dimension_);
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

void EndEffectorTrajectory::Evaluate(double t, Eigen::Ref<Eigen::VectorXd> X,
                                     Eigen::Ref<Eigen::VectorXd> Xd,
                                     Eigen::Ref<Eigen::VectorXd> Xdd) const {
  if (t < boundaries_.front()) {
    segments_.front()->Evaluate(0.0, X, Xd, Xdd);
    Xd.setZero();
    Xdd.setZero();
    return;
  }
  if (t >= boundaries_.back()) {
    segments_.back()->Evaluate(segments_.back()->duration(), X, Xd, Xdd);
    Xd.setZero();
    Xdd.setZero();
    return;
  }
  // The segment k with t_k <= t < t_(k+1) (right-continuous at boundaries).
  const auto it = std::upper_bound(boundaries_.begin(), boundaries_.end(), t);
  const int k = static_cast<int>(it - boundaries_.begin()) - 1;
  segments_[k]->Evaluate(t - boundaries_[k], X, Xd, Xdd);
}

}  // namespace iac
