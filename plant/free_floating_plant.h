#pragma once

#include <memory>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "framework/leaf_block.h"
#include "plant/free_floating_model.h"
#include "plant/reduced_dynamics.h"
#include "plant/robot_parameters.h"

namespace SimTK {
class State;
class Stage;
}  // namespace SimTK

namespace iac {

/// The true free-floating space robot (Sec. VI): a Simbody model of the planar base and
/// its N-link arm, zero gravity, no force or torque ever on the base, joint torques as
/// mobility forces on the pin joints, and an optional point-mass payload held rigidly at
/// the tip and released at `release_time`.
///
/// Input "u": joint torques u_m (n, N m).
/// Continuous state: Simbody's [q; u] of every mobilizer (u = dq/dt for all of them):
///   q = [theta, x, y, q_m(1..n), (payload: theta_p, x_p, y_p)], u likewise,
/// where the payload's coordinates are relative to the tip frame of link n (zero while it
/// is held). Derivatives come from Simbody's forward dynamics (O(n) articulated body).
/// Continuous state groups "q" and "u" (Simbody's). Discrete state: the flag "released",
/// set by the event "release" at `release_time`; while it is false the payload mobilizer
/// is locked (rigid grasp), then free. The release
/// keeps every q and u, so the payload leaves with the tip's velocity and the total
/// momentum is unchanged.
///
/// Outputs (inertial frame; rad, m, s):
///  - "q_m", "qd_m" (n): joint angles and rates; "x_s", "xd_s" (3): base (theta, x, y) and
///    its rates; "ee_position", "ee_velocity" (2): the tip; "momentum" (3): (p_x, p_y, L_z)
///    of robot plus payload, kg m/s and kg m^2/s about the inertial origin;
///    "kinetic_energy" (1, J) of robot plus payload; "payload_position",
///    "payload_velocity" (2): the payload's centre (the tip when there is no payload).
///    These depend on the state only (Feedthrough::None).
///  - "qdd_m" (n, rad/s^2) and "xdd_s" (3): accelerations, direct feedthrough from "u"
///    (qdd_m is the estimator's measurement z of eq. 12); "ee_acceleration" (2, m/s^2): the
///    tip's, J_s xdd_s + J_m qdd_m + bias (eq. 48), the measurement of the direct extended law.
///  - Diagnostics, state only: the true reduced model of eq. (46) of the robot with its
///    payload (before the release) or without it (after): "H_m" (n x n matrix), "V_m"
///    (n), and the true x of eq. (13), "x_true" (n*(n+1), FreeFloatingModel's layout).
///
/// One Simbody State per Context lives in the block's scratch; it is re-realized only when
/// the context's epoch changes, so a derivative and any outputs at one instant cost one
/// realization (Velocity for state-only outputs, Acceleration once "u" is needed).
class FreeFloatingPlant : public LeafBlock {
 public:
  /// Throws std::invalid_argument if `truth` is invalid (naming the field) or if
  /// `release_time` is negative or not finite. A release without payload does nothing.
  FreeFloatingPlant(std::string name, const RobotParameters& truth,
                    std::optional<double> release_time = std::nullopt);
  ~FreeFloatingPlant() override;

  int num_joints() const;
  const RobotParameters& parameters() const;
  std::optional<double> release_time() const;
  /// True when payload_mass > 0 (the state then holds the payload's 3 coordinates).
  bool has_payload() const;
  /// Sizes of Simbody's q and u in the continuous state [q; u]: 3 + n (+ 3 with payload).
  int num_q() const;
  int num_u() const;

  /// A continuous state with the robot at q = [theta, x, y, q_m] (size 3 + n), v = dq/dt,
  /// and the payload (if any) held at the tip; for Context::mutable_continuous_state().
  Eigen::VectorXd MakeContinuousState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// The robot's q and v (size 3 + n each) from this block's continuous state.
  void ReadRobotState(const Eigen::Ref<const Eigen::VectorXd>& continuous_state, Eigen::VectorXd* q,
                      Eigen::VectorXd* v) const;
  /// The robot's q and v (size 3 + n each) in `context`.
  void ReadRobotState(const BlockContext& context, Eigen::VectorXd* q, Eigen::VectorXd* v) const;

  void CalcTimeDerivatives(const BlockContext& context,
                           Eigen::Ref<Eigen::VectorXd> xdot) const override;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;

 private:
  struct Impl;
  class Scratch;
  // The scratch State with q, u (and the payload lock) from `context`, realized to Velocity
  // (state-only outputs) or Acceleration (torques from "u"), once per context epoch.
  const SimTK::State& RealizeVelocity(const BlockContext& context) const;
  // system().realize(state, stage); a Simbody exception becomes a NumericalFailure.
  void Realize(SimTK::State& state, SimTK::Stage stage) const;
  const SimTK::State& RealizeAcceleration(const BlockContext& context) const;
  // The true reduced model: with the payload while it is held, without it after release.
  const FreeFloatingModel& TrueModel(const BlockContext& context) const;
  const ReducedDynamics& TrueReducedDynamics(const BlockContext& context) const;
  std::unique_ptr<Impl> impl_;
  const InputPort* u_ = nullptr;
  const StateGroup* q_ = nullptr;
  const StateGroup* v_ = nullptr;
  const DiscreteValue<bool>* released_ = nullptr;
};

}  // namespace iac
