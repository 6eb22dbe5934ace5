#pragma once

#include <cmath>

#include <Eigen/Core>

namespace iac::testing {

/// Arbitrary, smooth, non-zero-mean joint torques at t (N m), the same for every plant test.
inline void ArbitraryTorques(double t, Eigen::Ref<Eigen::VectorXd> u) {
  for (int i = 0; i < u.size(); ++i) {
    u[i] = (20.0 - 7.0 * i) * std::sin((1.3 + 0.8 * i) * t + 0.4 * i) + 5.0 +
           8.0 * std::cos(2.9 * t) * (i % 2 ? -1.0 : 1.0);
  }
}

}  // namespace iac::testing
