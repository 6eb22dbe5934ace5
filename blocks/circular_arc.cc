#include "blocks/circular_arc.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "framework/number_text.h"

namespace iac {

CircularArc::CircularArc(const Eigen::Vector2d& center, double radius, double start_angle,
                         double sweep, double duration)
    : center_(center),
      radius_(radius),
      start_angle_(start_angle),
      sweep_(sweep),
      duration_(duration) {
  if (!center.allFinite() || !std::isfinite(start_angle) || !std::isfinite(sweep)) {
    throw std::invalid_argument("CircularArc: center, start_angle and sweep must be finite");
  }
  if (!(radius > 0.0) || !std::isfinite(radius)) {
    throw std::invalid_argument(
        "CircularArc: radius must be finite and > 0 m (a zero-length arc), got " +
        NumberText(radius));
  }
  if (sweep == 0.0) {
    throw std::invalid_argument("CircularArc: sweep must be nonzero (a zero-length arc)");
  }
  if (!(duration > 0.0) || !std::isfinite(duration)) {
    throw std::invalid_argument("CircularArc: duration must be finite and > 0 s, got " +
                                NumberText(duration));
  }
}

CircularArc CircularArc::FromStart(const Eigen::Vector2d& start, const Eigen::Vector2d& center,
                                   double sweep, double duration) {
  const Eigen::Vector2d r = start - center;
  return CircularArc(center, r.norm(), std::atan2(r.y(), r.x()), sweep, duration);
}

void CircularArc::Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X,
                           Eigen::Ref<Eigen::VectorXd> Xd, Eigen::Ref<Eigen::VectorXd> Xdd) const {
  tau = std::clamp(tau, 0.0, duration_);
  const double omega = sweep_ / duration_;
  const double phi = start_angle_ + omega * tau;
  const double c = std::cos(phi), s = std::sin(phi);
  X << center_.x() + radius_ * c, center_.y() + radius_ * s;
  Xd << -radius_ * omega * s, radius_ * omega * c;
  Xdd << -radius_ * omega * omega * c, -radius_ * omega * omega * s;
}

}  // namespace iac
