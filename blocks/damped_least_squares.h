#pragma once

#include <Eigen/Core>

namespace iac {

/// Settings of the damped least-squares inverse used by the operational-space laws.
struct DampedLeastSquares {
  /// Smallest singular value (of the 2 x n task matrix) below which damping acts and the
  /// "singular" flag is raised; in the task matrix's units (m/rad for J_m).
  double threshold = 0.05;
  /// Damping lambda at a singular value of zero; lambda^2 = (1 - (s_min/threshold)^2)
  /// lambda_max^2 in between (Nakamura / Chiaverini), 0 above the threshold.
  double max_damping = 0.1;
};

/// y = A^T (A A^T + lambda^2 I)^-1 r for a 2 x n matrix A (= A^-1 r when A is square and
/// s_min >= threshold). Returns true when s_min < threshold (damping active). Writes y
/// (size n, preallocated); does not allocate. Throws std::invalid_argument if the settings
/// are not positive.
bool SolveDampedLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Vector2d& r,
                             double threshold, double max_damping, Eigen::Ref<Eigen::VectorXd> y);

}  // namespace iac
