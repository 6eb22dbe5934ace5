#pragma once

#include <memory>
#include <optional>
#include <string>

#include "blocks/damped_least_squares.h"
#include "framework/leaf_block.h"
#include "plant/free_floating_model.h"
#include "plant/robot_parameters.h"

namespace iac {

/// Operational-space computed torque without the spacecraft-acceleration loop (our
/// extension, beyond the paper). Both accelerations are linear in the torques,
/// qdd_m = M u + b and xdd_s = M_s u + b_s, so by eq. (48) the end-effector acceleration is
///   Xdd = (J_m M + J_s M_s) u + (J_m b + J_s b_s + bias) =: A u + d,
/// and the law is u = A^-1 (Xdd_c - d), damped least squares near a singularity of A (as in
/// OperationalSpaceComputedTorque). There is no measured xdd_s in it, hence no delay and no
/// sampled-loop gain: with exact M, M_s, b, b_s, Xdd = Xdd_c at once.
///
/// Two forms:
///  - Composed (constructed from nominal geometry): the estimator measures
///    z = [qdd_m; xdd_s] (m = n + 3 rows, IntegratedAdaptiveEstimator with
///    num_measurements = n + 3); J_s, J_m and the bias come from the nominal model.
///    Inputs "Xdd_c" (2), "xbar" ((n+1) x (n+3): columns [m_i; b_i] of the joints, then of
///    theta, x, y of the base), "q" (3+n), "v" (3+n).
///  - Direct (constructed from the number of joints): the estimator measures the
///    end-effector acceleration itself, z = Xdd = A u + d (m = 2 rows; in the sampled form
///    from increments of the end-effector velocity), so xbar = [A | d]^T and no
///    geometry is needed. Inputs "Xdd_c" (2), "xbar" ((n+1) x 2).
/// Outputs: "u" (n, N m), "singular" (1: 1 when damping acts), feedthrough from all inputs.
/// Parameters: "singular_threshold" (1; default 1e-3) and "max_damping" (1; default 1e-2),
/// both relative to the largest singular value of A (DampedLeastSquares::Relative): A is in
/// m/s^2 per N m and scales with the inertia (its singular values are ~2e-3 for the paper's
/// robot with its 200 kg payload, larger without), so absolute settings would not carry
/// from one payload to another. Damping acts when s_min(A) < 1e-3 s_max(A).
class ExtendedOperationalSpaceComputedTorque : public LeafBlock {
 public:
  /// The composed form.
  ExtendedOperationalSpaceComputedTorque(std::string name, const RobotParameters& nominal,
                                         DampedLeastSquares dls = DampedLeastSquares::Relative());
  /// The direct form.
  ExtendedOperationalSpaceComputedTorque(std::string name, int num_joints,
                                         DampedLeastSquares dls = DampedLeastSquares::Relative());

  int num_joints() const { return n_; }
  bool is_direct() const { return !model_.has_value(); }

  /// A (2 x n) and d (2) from xbar and, in the composed form, the state (allocates; for
  /// tests and diagnostics).
  void CalcTaskModel(const Eigen::VectorXd& xbar, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& v, Eigen::MatrixXd* A, Eigen::Vector2d* d) const;

 private:
  class Scratch;
  ExtendedOperationalSpaceComputedTorque(std::string name, std::optional<FreeFloatingModel> model,
                                         int num_joints, DampedLeastSquares dls);
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Scratch& Update(const BlockContext& context) const;
  void TaskModel(const Eigen::VectorXd& xbar, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                 Scratch* s) const;

  std::optional<FreeFloatingModel> model_;
  int n_;
  DampedLeastSquaresParameters dls_;
  const InputPort* Xdd_c_ = nullptr;
  const InputPort* xbar_ = nullptr;
  const InputPort* q_ = nullptr;
  const InputPort* v_ = nullptr;
};

}  // namespace iac
