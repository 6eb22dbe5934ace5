#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/leaf_block.h"
#include "plant/model/robot_setup.h"

namespace SimTK {
class State;
class Stage;
}  // namespace SimTK

namespace iac {

/// The true free-floating space robot: a Simbody model of a RobotSetup (any base, any serial
/// arm, payloads with their schedules), zero gravity, no force or torque ever on the base,
/// the joint torques as mobility forces on the arm's joints. Coordinates as in
/// plant/model/coordinates.h: q (nq) and v (nv) of the robot, base first.
///
/// Input "u": joint torques u_m (n; N m, or N for prismatic joints).
///
/// Continuous state groups "q" and "u": Simbody's q and u of every mobilizer, the robot's
/// first, then each payload's (7 and 6, or 3 and 3 on a planar base) relative to its hold
/// pose, zero while it is held. Discrete state: a flag "held_<payload>" per payload.
/// Events: "grasp_<payload>" at its grasp time locks the payload where it is and applies the
/// rigid-capture impulse (the velocities jump so that it moves with its frame and the total
/// momentum is unchanged); "release_<payload>" at its release time frees it with no impulse.
/// While a payload is held its mobilizer is locked (a rigid grasp); a free payload flies with
/// no force on it.
///
/// Outputs (in W; state only, Feedthrough::None, unless marked "feedthrough"):
///  - "q" (nq), "v" (nv): the robot's coordinates and velocities;
///  - "q_m", "qd_m" (n): joint angles and rates; "qdd_m" (n, feedthrough): the estimator's
///    measurement z of eq. (12);
///  - "x_s" (base q), "xd_s" (base v), "xdd_s" (base v, feedthrough): the base;
///  - "ee_pose" (task pose size), "ee_velocity" (k), "ee_acceleration" (k, feedthrough): the
///    task frame, in the task coordinates of plant/model/coordinates.h;
///  - "momentum": [angular about the system's centre of mass; linear] of robot plus every
///    payload (held or free): (L_z, p_x, p_y) on a planar base, (L; p) (6) otherwise; kg m^2/s
///    and kg m/s; "kinetic_energy" (1, J) of the same;
///  - "payload_poses" (7 per payload: [quaternion; position] of each payload frame in W),
///    "payload_velocities" (6 per payload: [w; v of its frame origin] in W);
///  - the true model of the robot with the payloads it holds now (a free payload is not part
///    of it), from the plant's own state (no second Simbody system): "H" (nv x nv) and "V"
///    (nv) of H vd + V = [0; u]; "J" (k x nv) and "J_bias" (k) of the task; "H_m" (n x n) and
///    "V_m" (n) of eq. (46); "x_true" ((n+1) x n: [M | b]^T, eqs. 8-9). These cost a mass
///    matrix (and a factorization) each time the state changes: they are diagnostics.
///
/// One Simbody State per Context lives in the block's scratch; it is re-realized only when
/// the context's epoch changes, so a derivative and any outputs at one instant cost one
/// realization (Velocity for state-only outputs, Acceleration once "u" is needed).
class SimbodyPlant : public LeafBlock {
 public:
  /// The robot starts at `q0` (robot nq; empty: the model's default) moving with `v0`
  /// (robot nv; empty: at rest), payloads at their hold poses moving with their frames.
  /// Throws RobotModelError or std::invalid_argument naming the bad field.
  SimbodyPlant(std::string name, const RobotSetup& setup, Eigen::VectorXd q0 = {},
               Eigen::VectorXd v0 = {});
  ~SimbodyPlant() override;

  const RobotSetup& setup() const;
  int num_joints() const;
  /// Sizes of the robot's q and v.
  int num_q() const;
  int num_v() const;
  /// Sizes of the whole continuous state's q and u groups (with the payloads').
  int num_state_q() const;
  int num_state_u() const;
  int num_payloads() const;

  /// A continuous state with the robot at (q, v) (robot nq, nv) and the payloads held at
  /// their poses; for Context::mutable_continuous_state(*this).
  Eigen::VectorXd MakeContinuousState(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

  void CalcTimeDerivatives(const BlockContext& context,
                           Eigen::Ref<Eigen::VectorXd> xdot) const override;
  std::unique_ptr<BlockScratch> AllocateScratch() const override;

 private:
  struct Impl;
  class Scratch;
  void DeclareState(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0);
  void DeclareRobotOutputs();
  void DeclareTaskOutputs();
  void DeclareModelOutputs();
  void DeclarePayloadOutputs();
  void DeclarePayloadEvents();
  /// The grasp of payload k: lock where it is, with the rigid-capture impulse.
  void Grasp(int k, const BlockContext& pre, StateUpdate& next) const;
  // The scratch State with q, u (and the payload locks) from `context`, realized to Velocity
  // (state-only outputs) or Acceleration (torques from "u"), once per context epoch.
  const SimTK::State& RealizeVelocity(const BlockContext& context) const;
  const SimTK::State& RealizeAcceleration(const BlockContext& context) const;
  // system().realize(state, stage); a Simbody exception becomes a NumericalFailure.
  void Realize(SimTK::State& state, SimTK::Stage stage) const;
  // The true robot model (H, V, J, bias, reduced, x) at the context's state, cached per epoch.
  const Scratch& TrueModel(const BlockContext& context) const;

  std::unique_ptr<Impl> impl_;
  const InputPort* u_ = nullptr;
  const StateGroup* q_ = nullptr;
  const StateGroup* v_ = nullptr;
  std::vector<const DiscreteValue<bool>*> held_;
};

}  // namespace iac
