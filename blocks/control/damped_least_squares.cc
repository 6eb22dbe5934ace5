#include "blocks/control/damped_least_squares.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "framework/number_text.h"
#include "framework/numerical_failure.h"

namespace iac {

namespace {

/// The solve for a task of K rows (Eigen::Dynamic: any).
template <int K>
bool SolveRows(const Eigen::Ref<const Eigen::MatrixXd>& A,
               const Eigen::Ref<const Eigen::VectorXd>& r, double threshold, double max_damping,
               bool relative, Eigen::Ref<Eigen::VectorXd> y) {
  using Square = Eigen::Matrix<double, K, K>;
  using Column = Eigen::Matrix<double, K, 1>;
  Square AAt(A.rows(), A.rows());
  AAt.noalias() = A * A.transpose();
  const Eigen::SelfAdjointEigenSolver<Square> eig(AAt, Eigen::EigenvaluesOnly);
  const Eigen::Index k = A.rows();
  const double s_min = std::sqrt(std::max(eig.eigenvalues()(0), 0.0));
  const double scale = relative ? std::sqrt(std::max(eig.eigenvalues()(k - 1), 0.0)) : 1.0;
  const bool singular = s_min < threshold * scale;
  if (singular) {
    const double ratio = s_min / (threshold * scale);
    const double lambda = max_damping * scale;
    AAt.diagonal().array() += (1.0 - ratio * ratio) * lambda * lambda;
  }
  if (!(AAt.diagonal().minCoeff() > 0.0)) {
    throw NumericalFailure("damped least squares: the task matrix is zero");
  }
  const Column w = AAt.ldlt().solve(Column(r));
  y.noalias() = A.transpose() * w;
  return singular;
}

}  // namespace

bool SolveDampedLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& A,
                             const Eigen::Ref<const Eigen::VectorXd>& r, double threshold,
                             double max_damping, bool relative, Eigen::Ref<Eigen::VectorXd> y) {
  if (!(threshold > 0.0) || !(max_damping > 0.0)) {
    throw std::invalid_argument(
        "damped least squares: 'singular_threshold' and 'max_damping' must be > 0, got " +
        NumberText(threshold) + " and " + NumberText(max_damping));
  }
  if (r.size() != A.rows() || y.size() != A.cols() || A.rows() > A.cols() || A.rows() == 0) {
    throw std::invalid_argument(
        "damped least squares: a " + std::to_string(A.rows()) + " x " + std::to_string(A.cols()) +
        " task matrix needs rows <= columns, r of " + "size rows and y of size columns, got " +
        std::to_string(r.size()) + " and " + std::to_string(y.size()));
  }
  switch (A.rows()) {
    case 2:
      return SolveRows<2>(A, r, threshold, max_damping, relative, y);
    case 3:
      return SolveRows<3>(A, r, threshold, max_damping, relative, y);
    case 6:
      return SolveRows<6>(A, r, threshold, max_damping, relative, y);
    default:
      return SolveRows<Eigen::Dynamic>(A, r, threshold, max_damping, relative, y);
  }
}

void RequireEnoughJoints(const std::string& law, const std::string& block, int n, int k) {
  if (n < k) {
    throw std::invalid_argument(law + " '" + block + "': a task of " + std::to_string(k) +
                                " rows needs at least " + std::to_string(k) +
                                " joints, the arm has " + std::to_string(n));
  }
}

DampedLeastSquaresParameters::DampedLeastSquaresParameters(const DampedLeastSquares& defaults,
                                                           const Declare& declare)
    : threshold_(&declare("singular_threshold", defaults.threshold)),
      damping_(&declare("max_damping", defaults.max_damping)) {}

bool DampedLeastSquaresParameters::Solve(const BlockContext& context,
                                         const Eigen::Ref<const Eigen::MatrixXd>& A,
                                         const Eigen::Ref<const Eigen::VectorXd>& r, bool relative,
                                         Eigen::Ref<Eigen::VectorXd> y) const {
  return SolveDampedLeastSquares(A, r, threshold_->Scalar(context), damping_->Scalar(context),
                                 relative, y);
}

}  // namespace iac
