#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "framework/block_context.h"
#include "framework/parameter.h"

namespace iac {

/// Settings of the damped least-squares inverse used by the operational-space laws. With
/// s_min, s_max the singular values of the k x n task matrix (k <= n) and a scale s (1 for
/// absolute settings, s_max for relative ones):
///   singular  <=>  s_min < threshold * s,
///   lambda^2 = (1 - (s_min / (threshold s))^2) (max_damping s)^2 when singular, else 0
/// (Nakamura / Chiaverini), and y = A^T (A A^T + lambda^2 I)^-1 r.
struct DampedLeastSquares {
  /// Absolute (in the task matrix's units, e.g. m/rad for J_m) or relative to s_max.
  double threshold = 0.05;
  double max_damping = 0.1;
  /// Defaults for a Jacobian J_m in m/rad (OperationalSpaceComputedTorque).
  static DampedLeastSquares Absolute() { return {0.05, 0.1}; }
  /// Defaults relative to s_max, dimensionless (ExtendedOperationalSpaceComputedTorque,
  /// whose A = J_m M + J_s M_s is in m/s^2 per N m and scales with the inertia): damping
  /// acts when the condition number of A exceeds 1000.
  static DampedLeastSquares Relative() { return {1e-3, 1e-2}; }
};

/// y = A^T (A A^T + lambda^2 I)^-1 r for a k x n matrix A with k <= n (= A^-1 r when A is
/// square and not singular; the minimum-norm solution of A y = r when n > k), with the
/// settings above (`relative`: scale s = s_max). Returns true when singular (damping
/// active). Writes y (size n, preallocated); does not allocate for k = 2, 3 or 6 (the task
/// dimensions: fixed-size Eigen types). Throws std::invalid_argument if the settings are
/// not positive or the sizes disagree, NumericalFailure if A is zero.
bool SolveDampedLeastSquares(const Eigen::Ref<const Eigen::MatrixXd>& A,
                             const Eigen::Ref<const Eigen::VectorXd>& r, double threshold,
                             double max_damping, bool relative, Eigen::Ref<Eigen::VectorXd> y);

/// Throws std::invalid_argument "<law> '<block>': a task of k rows needs at least k joints,
/// the arm has n" when n < k: the laws that invert a k x n task matrix reject such an arm
/// when they are built.
void RequireEnoughJoints(const std::string& law, const std::string& block, int n, int k);

/// The block parameters "singular_threshold" and "max_damping" (1 each, > 0) of a law that
/// solves with DampedLeastSquares settings, so that every such law declares and reads them
/// the same way.
class DampedLeastSquaresParameters {
 public:
  /// The block's LeafBlock::DeclareScalarParameter (protected there: pass a lambda).
  using Declare = std::function<const Parameter&(std::string name, double default_value)>;

  DampedLeastSquaresParameters() = default;
  /// Declares both (positive) with `defaults` as default values; a non-positive default
  /// is rejected by the declaration (std::invalid_argument naming the parameter).
  DampedLeastSquaresParameters(const DampedLeastSquares& defaults, const Declare& declare);

  /// SolveDampedLeastSquares with the values of both parameters in `context`.
  bool Solve(const BlockContext& context, const Eigen::Ref<const Eigen::MatrixXd>& A,
             const Eigen::Ref<const Eigen::VectorXd>& r, bool relative,
             Eigen::Ref<Eigen::VectorXd> y) const;

 private:
  const Parameter* threshold_ = nullptr;
  const Parameter* damping_ = nullptr;
};

}  // namespace iac
