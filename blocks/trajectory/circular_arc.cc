#include "blocks/trajectory/circular_arc.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "framework/number_text.h"

namespace iac {

CircularArc::CircularArc(const Eigen::Vector2d& center, double radius, double start_angle,
                         double sweep, double duration)
    : center_(center),
      e1_(Eigen::Vector2d::UnitX()),
      e2_(Eigen::Vector2d::UnitY()),
      normal_(Eigen::Vector3d::UnitZ()),
      radius_(radius),
      start_angle_(start_angle),
      sweep_(sweep),
      duration_(duration) {
  if (!center.allFinite() || !std::isfinite(start_angle) || !std::isfinite(sweep)) {
    throw std::invalid_argument("CircularArc: center, start_angle and sweep must be finite");
  }
  Validate();
}

CircularArc::CircularArc(const Eigen::Vector3d& center, double radius,
                         const Eigen::Vector3d& normal, const Eigen::Vector3d& start_direction,
                         double sweep, double duration)
    : center_(center), radius_(radius), start_angle_(0.0), sweep_(sweep), duration_(duration) {
  if (!center.allFinite() || !normal.allFinite() || !start_direction.allFinite() ||
      !std::isfinite(sweep)) {
    throw std::invalid_argument(
        "CircularArc: center, normal, start_direction and sweep must be finite");
  }
  Validate();
  if (!(normal.norm() > 0.0) || !(start_direction.norm() > 0.0)) {
    throw std::invalid_argument("CircularArc: the normal and the start direction must be nonzero");
  }
  normal_ = normal.normalized();
  const Eigen::Vector3d u = start_direction.normalized();
  const double off_plane = normal_.dot(u);
  if (!(std::abs(off_plane) <= 1e-9)) {
    throw std::invalid_argument(
        "CircularArc: the start radius must be perpendicular to the normal; the cosine of "
        "the angle between them is " +
        NumberText(off_plane) + " (at most 1e-9 allowed)");
  }
  const Eigen::Vector3d e1 = (u - off_plane * normal_).normalized();
  e1_ = e1;
  e2_ = normal_.cross(e1);
}

CircularArc CircularArc::FromStart(const Eigen::Vector2d& start, const Eigen::Vector2d& center,
                                   double sweep, double duration) {
  const Eigen::Vector2d r = start - center;
  return CircularArc(center, r.norm(), std::atan2(r.y(), r.x()), sweep, duration);
}

CircularArc CircularArc::FromStart(const Eigen::Vector3d& start, const Eigen::Vector3d& center,
                                   const Eigen::Vector3d& normal, double sweep, double duration) {
  const Eigen::Vector3d r = start - center;
  return CircularArc(center, r.norm(), normal, r, sweep, duration);
}

void CircularArc::Validate() const {
  if (!(radius_ > 0.0) || !std::isfinite(radius_)) {
    throw std::invalid_argument(
        "CircularArc: radius must be finite and > 0 m (a zero-length arc), got " +
        NumberText(radius_));
  }
  if (sweep_ == 0.0) {
    throw std::invalid_argument("CircularArc: sweep must be nonzero (a zero-length arc)");
  }
  if (!(duration_ > 0.0) || !std::isfinite(duration_)) {
    throw std::invalid_argument("CircularArc: duration must be finite and > 0 s, got " +
                                NumberText(duration_));
  }
}

void CircularArc::Evaluate(double tau, Eigen::Ref<Eigen::VectorXd> X,
                           Eigen::Ref<Eigen::VectorXd> Xd, Eigen::Ref<Eigen::VectorXd> Xdd) const {
  tau = std::clamp(tau, 0.0, duration_);
  const double omega = sweep_ / duration_;
  const double phi = start_angle_ + omega * tau;
  const double c = std::cos(phi), s = std::sin(phi);
  // In the plane (e1, e2 the unit axes) these are, to the bit, center + r (c, s) etc.
  X = center_ + radius_ * (c * e1_ + s * e2_);
  Xd = radius_ * omega * (-s * e1_ + c * e2_);
  Xdd = -radius_ * omega * omega * (c * e1_ + s * e2_);
}

SegmentProgress CircularArc::Progress(double tau) const {
  return {std::clamp(tau, 0.0, duration_) / duration_, 1.0 / duration_, 0.0};
}

}  // namespace iac
