#include "blocks/trajectory/dwell.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/number_text.h"

namespace iac {

Dwell::Dwell(const Eigen::VectorXd& point, double duration) : point_(point), duration_(duration) {
  if (point.size() == 0 || !point.allFinite()) {
    throw std::invalid_argument("Dwell: the point must be finite and nonempty");
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("Dwell: duration must be finite and > 0 s, got " +
                                NumberText(duration));
  }
}

void Dwell::Evaluate(double /*tau*/, Eigen::Ref<Eigen::VectorXd> X, Eigen::Ref<Eigen::VectorXd> Xd,
                     Eigen::Ref<Eigen::VectorXd> Xdd) const {
  X = point_;
  Xd.setZero();
  Xdd.setZero();
}

SegmentProgress Dwell::Progress(double tau) const {
  return {std::clamp(tau, 0.0, duration_) / duration_, 1.0 / duration_, 0.0};
}

}  // namespace iac
