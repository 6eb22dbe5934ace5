#pragma once

#include <algorithm>

#include <Eigen/Core>

namespace iac::testing {

/// |a - b| / |b| in the Frobenius norm (|b| floored at 1e-300, so b = 0 gives |a| / 1e-300):
/// how far a computed matrix is from its reference.
inline double RelativeError(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).norm() / std::max(b.norm(), 1e-300);
}

}  // namespace iac::testing
