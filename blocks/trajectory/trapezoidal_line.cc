#include "blocks/trajectory/trapezoidal_line.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/number_text.h"

namespace iac {

TrapezoidalLine::TrapezoidalLine(const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                                 double duration, double accel_fraction, double decel_fraction)
    : from_(from), to_(to), duration_(duration) {
  if (from.size() == 0 || from.size() != to.size()) {
    throw std::invalid_argument(
        "TrapezoidalLine: 'from' and 'to' must have the same, nonzero size; got " +
        std::to_string(from.size()) + " and " + std::to_string(to.size()));
  }
  if (!from.allFinite() || !to.allFinite()) {
    throw std::invalid_argument("TrapezoidalLine: 'from' and 'to' must be finite");
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("TrapezoidalLine: duration must be finite and > 0 s, got " +
                                NumberText(duration));
  }
  if (!(accel_fraction >= 0.0 && decel_fraction >= 0.0 && accel_fraction + decel_fraction <= 1.0)) {
    throw std::invalid_argument(
        "TrapezoidalLine: accel_fraction and decel_fraction must be >= 0 with a sum <= 1, got " +
        NumberText(accel_fraction) + " and " + NumberText(decel_fraction));
  }
  length_ = (to - from).norm();
  direction_ =
      length_ > 0.0 ? Eigen::VectorXd((to - from) / length_) : Eigen::VectorXd::Zero(from.size());
  accel_time_ = accel_fraction * duration;
  decel_time_ = decel_fraction * duration;
  peak_speed_ = length_ / (duration * (1.0 - 0.5 * (accel_fraction + decel_fraction)));
  peak_rate_ = 1.0 / (duration * (1.0 - 0.5 * (accel_fraction + decel_fraction)));
}

void TrapezoidalLine::Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X,
                               Eigen::Ref<Eigen::VectorXd> Xd,
                               Eigen::Ref<Eigen::VectorXd> Xdd) const {
  const Profile p = ProfileAt(tau, peak_speed_, length_);
  X = from_ + p.s * direction_;
  Xd = p.s_dot * direction_;
  Xdd = p.s_ddot * direction_;
}

SegmentProgress TrapezoidalLine::Progress(double tau) const {
  const Profile p = ProfileAt(tau, peak_rate_, 1.0);
  return {p.s, p.s_dot, p.s_ddot};
}

TrapezoidalLine::Profile TrapezoidalLine::ProfileAt(double tau, double v, double length) const {
  tau = std::clamp(tau, 0.0, duration_);
  if (tau < accel_time_) {
    const double a = v / accel_time_;
    return {0.5 * a * tau * tau, a * tau, a};
  }
  if (tau <= duration_ - decel_time_ || decel_time_ == 0.0) {
    return {0.5 * v * accel_time_ + v * (tau - accel_time_), v, 0.0};
  }
  const double d = v / decel_time_;
  const double r = duration_ - tau;
  return {length - 0.5 * d * r * r, d * r, -d};
}

}  // namespace iac
