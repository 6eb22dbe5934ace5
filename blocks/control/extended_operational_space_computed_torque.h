#pragma once

#include <memory>
#include <optional>
#include <string>

#include "blocks/control/operational_space_law.h"
#include "plant/dynamics_model.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// Operational-space computed torque without the spacecraft-acceleration loop (our
/// extension, beyond the paper), for n joints and a task of k <= n rows. Both accelerations
/// are linear in the torques, qdd_m = M u + b and vd_s = M_s u + b_s, so by eq. (48) the
/// task acceleration is
///   Xdd = (J_m M + J_s M_s) u + (J_m b + J_s b_s + bias) =: A u + d,
/// and the law is u = A^# (Xdd_c - d) (the inverse, or the minimum-norm solution for n > k),
/// damped least squares near a singularity of A (as in OperationalSpaceComputedTorque).
/// There is no measured vd_s in it, hence no delay and no sampled-loop gain: with exact
/// M, M_s, b, b_s, Xdd = Xdd_c at once. With n > k an optional null-space term
/// (NullSpacePosture, in torque units) pulls the joints toward "q_rest".
///
/// Two forms (nb = the base's velocity coordinates, plant/model/coordinates.h):
///  - Composed (constructed from a nominal RobotSetup or its DynamicsModel,
///    plant/dynamics_model.h): the estimator measures z = [qdd_m; vd_s] (n + nb rows); J_s,
///    J_m and the bias come from the nominal model.
///    Inputs "Xdd_c" (k), "xbar" ((n+1) x (n+nb): columns [m_i; b_i] of the joints, then of
///    the base's coordinates), "q" (nq), "v" (nv).
///  - Direct (constructed from n and k): the estimator measures the task acceleration itself,
///    z = Xdd = A u + d (k rows), so xbar = [A | d]^T ((n+1) x k) and no geometry is needed.
///    Inputs "Xdd_c" (k), "xbar"; with n > k also "q_m", "qd_m" (n) for the posture term.
/// Outputs: "u" (n, N m), "singular" (1: 1 when damping acts), feedthrough from all inputs.
/// Parameters: "singular_threshold" (1; default 1e-3) and "max_damping" (1; default 1e-2),
/// both relative to the largest singular value of A (DampedLeastSquares::Relative): A is in
/// task acceleration per N m and scales with the inertia, so absolute settings would not
/// carry from one payload to another; with n > k: "null_kp", "null_kv" (default 0: off),
/// "q_rest" (n).
class ExtendedOperationalSpaceComputedTorque : public OperationalSpaceLaw {
 public:
  /// The composed form, with a nominal model of its own, on Simbody (the reference). Throws
  /// std::invalid_argument if n < k.
  ExtendedOperationalSpaceComputedTorque(std::string name, const RobotSetup& nominal,
                                         DampedLeastSquares dls = DampedLeastSquares::Relative(),
                                         const NullSpacePosture::Defaults& posture = {});
  /// The composed form on a nominal model shared with other blocks (each context queries it
  /// with data of its own).
  ExtendedOperationalSpaceComputedTorque(std::string name,
                                         std::shared_ptr<const DynamicsModel> nominal,
                                         DampedLeastSquares dls = DampedLeastSquares::Relative(),
                                         const NullSpacePosture::Defaults& posture = {});
  /// The direct form, for `num_joints` joints and a task of `task_dimension` rows.
  ExtendedOperationalSpaceComputedTorque(std::string name, int num_joints, int task_dimension,
                                         DampedLeastSquares dls = DampedLeastSquares::Relative(),
                                         const NullSpacePosture::Defaults& posture = {});

  bool is_direct() const { return model_ == nullptr; }
  /// The composed form's nominal model; throws std::logic_error in the direct form.
  const DynamicsModel& model() const;

  /// A (k x n) and d (k) from xbar (column-major) and, in the composed form, the state
  /// (allocates; for tests and diagnostics).
  void CalcTaskModel(const Eigen::VectorXd& xbar, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& v, Eigen::MatrixXd* A, Eigen::VectorXd* d) const;

 private:
  class Scratch;
  ExtendedOperationalSpaceComputedTorque(std::string name,
                                         std::shared_ptr<const DynamicsModel> model, int num_joints,
                                         int task_dimension, DampedLeastSquares dls,
                                         const NullSpacePosture::Defaults& posture);
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Torques& Solve(const BlockContext& context) const override;
  void TaskModel(const Eigen::VectorXd& xbar, const Eigen::VectorXd* q, const Eigen::VectorXd* v,
                 Scratch* s) const;

  std::shared_ptr<const DynamicsModel> model_;  // null: the direct form
  int nb_;
  const InputPort* Xdd_c_ = nullptr;
  const InputPort* xbar_ = nullptr;
  const InputPort* q_ = nullptr;
  const InputPort* v_ = nullptr;
  const InputPort* q_m_ = nullptr;
  const InputPort* qd_m_ = nullptr;
};

}  // namespace iac
