#pragma once

// Test helper: the row-major layout of the n x n matrix ports ("H" of NominalModel,
// InverseEstimate and the computed-torque laws): element (i, j) at index i * n + j.

#include <Eigen/Core>

namespace iac::testing {

using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// H as the value of a matrix port.
inline Eigen::VectorXd Flatten(const Eigen::MatrixXd& H) {
  Eigen::VectorXd out(H.size());
  Eigen::Map<RowMajor>(out.data(), H.rows(), H.cols()) = H;
  return out;
}

/// The n x n matrix of a matrix port's value.
inline Eigen::MatrixXd Unflatten(const Eigen::VectorXd& port, int n) {
  return Eigen::Map<const RowMajor>(port.data(), n, n);
}

}  // namespace iac::testing
