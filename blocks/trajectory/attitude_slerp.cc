#include "blocks/trajectory/attitude_slerp.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "blocks/task_space.h"
#include "framework/number_text.h"
#include "plant/model/coordinates.h"

namespace iac {

namespace {

Eigen::Quaterniond CheckedUnit(const Eigen::Vector4d& wxyz, const char* which) {
  if (!wxyz.allFinite()) {
    throw std::invalid_argument(std::string("AttitudeSlerp: ") + which + " must be finite");
  }
  const double norm = wxyz.norm();
  if (!(std::abs(norm - 1.0) <= 1e-6)) {
    throw std::invalid_argument(std::string("AttitudeSlerp: ") + which +
                                " must be a unit quaternion (w, x, y, z); its norm is " +
                                NumberText(norm));
  }
  return QuaternionFromWxyz(wxyz / norm);
}

}  // namespace

AttitudeSlerp::AttitudeSlerp(const Eigen::Vector4d& q_start, const Eigen::Vector4d& q_end)
    : start_(CheckedUnit(q_start, "q_start")), end_(CheckedUnit(q_end, "q_end")) {
  const Eigen::Quaterniond turn = end_ * start_.conjugate();
  if (turn.w() < 0.0) end_.coeffs() = -end_.coeffs();  // the sign the short way arrives at
  const Eigen::Vector3d rotation = RotationVector(turn);
  angle_ = rotation.norm();
  axis_ = angle_ > 0.0 ? Eigen::Vector3d(rotation / angle_) : Eigen::Vector3d::Zero();
}

void AttitudeSlerp::Evaluate(const SegmentProgress& progress, Eigen::Ref<Eigen::VectorXd> q,
                             Eigen::Ref<Eigen::VectorXd> w,
                             Eigen::Ref<Eigen::VectorXd> w_dot) const {
  const double half = 0.5 * progress.sigma * angle_;
  Eigen::Quaterniond turn;
  turn.w() = std::cos(half);
  turn.vec() = std::sin(half) * axis_;
  q = WxyzFromQuaternion(turn * start_);
  w = (progress.sigma_dot * angle_) * axis_;
  w_dot = (progress.sigma_ddot * angle_) * axis_;
}

}  // namespace iac
