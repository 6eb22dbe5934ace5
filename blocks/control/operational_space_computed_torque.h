#pragma once

#include <memory>
#include <string>

#include "blocks/control/operational_space_law.h"
#include "plant/dynamics_model.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// Operational-space computed torque for the free-floating robot, eqs. (49) and (51), for n
/// joints and a task of k <= n rows (plant/model/coordinates.h):
///   qdd_c = J_m^# (Xdd_c - J_s_dot xd_s - J_m_dot qd_m - J_s xdd_s)       (49)
///   u_m   = Hbar qdd_c + Vbar                                              (51)
/// with J_s, J_m and the bias J_s_dot xd_s + J_m_dot qd_m from the nominal geometry at the
/// measured state (a DynamicsModel of `nominal`, plant/dynamics_model.h, on Simbody or
/// MuJoCo; only its kinematics are used), and
/// xdd_s the measured spacecraft acceleration. J_m^# is the inverse (n = k) or the
/// minimum-norm right inverse J_m^T (J_m J_m^T)^-1 (n > k), replaced near a kinematic
/// singularity (smallest singular value of J_m below "singular_threshold") by the damped
/// least-squares inverse, and then "singular" is 1. With n > k an optional null-space term
/// (NullSpacePosture) pulls the joints toward "q_rest" without disturbing the task.
///
/// xdd_s depends on u at the same instant, so a diagram feeds it through a ZeroOrderHold
/// (one sample of delay). With exact Hbar = H_m the held loop iterates
/// qdd_k = G qdd_(k-1) + const with G = J_m^# J_s H_ss^-1 H_sm, whose spectral radius
/// nears 1 when the payload is heavy next to the spacecraft: eq. (51) as printed can then
/// diverge however fast it samples (see ExtendedOperationalSpaceComputedTorque).
///
/// Inputs: "Xdd_c" (k), "H" (n x n, Hbar), "V" (n, Vbar), "q" (nq) and "v" (nv) measured
/// (plant/model/coordinates.h), "xdd_s" (base v) measured base acceleration.
/// Outputs: "u" (n, N m), "singular" (1: 1 when damping acts). Both feed through all inputs.
/// Parameters (OperationalSpaceLaw): "singular_threshold" (1, in J_m's units, m/rad; default
/// 0.05), "max_damping" (1; default 0.1); with n > k: "null_kp", "null_kv" (default 0: off),
/// "q_rest" (n).
class OperationalSpaceComputedTorque : public OperationalSpaceLaw {
 public:
  /// With a model of `nominal` of its own, on Simbody (the reference). Throws std::invalid_argument
  /// naming the block, n and k if the arm has fewer joints than the task has rows.
  OperationalSpaceComputedTorque(std::string name, const RobotSetup& nominal,
                                 DampedLeastSquares dls = DampedLeastSquares::Absolute(),
                                 const NullSpacePosture::Defaults& posture = {});
  /// On a nominal model shared with other blocks (each context queries it with data of its
  /// own).
  OperationalSpaceComputedTorque(std::string name, std::shared_ptr<const DynamicsModel> nominal,
                                 DampedLeastSquares dls = DampedLeastSquares::Absolute(),
                                 const NullSpacePosture::Defaults& posture = {});

  const DynamicsModel& model() const { return *model_; }

 private:
  class Scratch;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;
  const Torques& Solve(const BlockContext& context) const override;

  std::shared_ptr<const DynamicsModel> model_;
  const InputPort* Xdd_c_;
  const InputPort* H_;
  const InputPort* V_;
  const InputPort* q_;
  const InputPort* v_;
  const InputPort* xdd_s_;
};

}  // namespace iac
