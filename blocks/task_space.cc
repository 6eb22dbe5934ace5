#include "blocks/task_space.h"

#include <cmath>

namespace iac {

Eigen::Vector3d RotationVector(const Eigen::Quaterniond& rotation) {
  const double s = rotation.vec().norm();  // |sin(theta / 2)| times the quaternion's norm
  if (s == 0.0) return Eigen::Vector3d::Zero();
  // The sign with w >= 0 is the short way; atan2 makes the angle independent of the norm.
  const double sign = rotation.w() < 0.0 ? -1.0 : 1.0;
  return (sign * 2.0 * std::atan2(s, std::abs(rotation.w())) / s) * rotation.vec();
}

Eigen::Vector3d AttitudeError(const Eigen::Quaterniond& actual, const Eigen::Quaterniond& desired) {
  return RotationVector(actual * desired.conjugate());
}

}  // namespace iac
