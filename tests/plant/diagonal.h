#pragma once

#include <Eigen/Core>

namespace iac::testing {

/// diag(a, b, c): a principal inertia (kg m^2), written as the tests read them.
inline Eigen::Matrix3d Diagonal(double a, double b, double c) {
  return Eigen::Vector3d(a, b, c).asDiagonal();
}

}  // namespace iac::testing
