#include "blocks/damped_least_squares.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "framework/number_text.h"
#include "framework/numerical_failure.h"

namespace iac {

bool SolveDampedLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& A, const Eigen::Vector2d& r,
                             double threshold, double max_damping, bool relative,
                             Eigen::Ref<Eigen::VectorXd> y) {
  if (!(threshold > 0.0) || !(max_damping > 0.0)) {
    throw std::invalid_argument(
        "damped least squares: 'singular_threshold' and 'max_damping' must be > 0, got " +
        NumberText(threshold) + " and " + NumberText(max_damping));
  }
  Eigen::Matrix2d AAt;
  AAt.noalias() = A * A.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(AAt, Eigen::EigenvaluesOnly);
  const double s_min = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
  const double scale = relative ? std::sqrt(std::max(eig.eigenvalues()(1), 0.0)) : 1.0;
  const bool singular = s_min < threshold * scale;
  if (singular) {
    const double ratio = s_min / (threshold * scale);
    const double lambda = max_damping * scale;
    AAt.diagonal().array() += (1.0 - ratio * ratio) * lambda * lambda;
  }
  if (!(AAt.diagonal().minCoeff() > 0.0)) {
    throw NumericalFailure("damped least squares: the task matrix is zero");
  }
  const Eigen::Vector2d w = AAt.ldlt().solve(r);
  y.noalias() = A.transpose() * w;
  return singular;
}

DampedLeastSquaresParameters::DampedLeastSquaresParameters(const DampedLeastSquares& defaults,
                                                           const Declare& declare)
    : threshold_(&declare("singular_threshold", defaults.threshold)),
      damping_(&declare("max_damping", defaults.max_damping)) {}

bool DampedLeastSquaresParameters::Solve(const BlockContext& context,
                                         const Eigen::Ref<const Eigen::MatrixXd>& A,
                                         const Eigen::Vector2d& r, bool relative,
                                         Eigen::Ref<Eigen::VectorXd> y) const {
  return SolveDampedLeastSquares(A, r, threshold_->Scalar(context), damping_->Scalar(context),
                                 relative, y);
}

}  // namespace iac
