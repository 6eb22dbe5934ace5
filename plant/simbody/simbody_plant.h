#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "plant/free_floating_plant.h"
#include "plant/model/robot_setup.h"

namespace SimTK {
class State;
class Stage;
}  // namespace SimTK

namespace iac {

/// The true free-floating space robot (the port contract of plant/free_floating_plant.h) on
/// Simbody, the reference engine: a Simbody model of a RobotSetup (any base, any serial arm,
/// payloads with their schedules), the joint torques as mobility forces on the arm's joints.
///
/// Continuous state groups "q" and "u": Simbody's q and u of every mobilizer, the robot's
/// first, then each payload's (7 and 6, or 3 and 3 on a planar base) relative to its hold
/// pose, zero while it is held. Discrete state: a flag "held_<payload>" per payload. While
/// a payload is held its mobilizer is locked (a rigid grasp); "grasp_<payload>" locks it where
/// it is with the rigid-capture impulse; "release_<payload>" frees it with no impulse.
///
/// One Simbody State per Context lives in the block's scratch; it is re-realized only when
/// the context's epoch changes, so a derivative and any outputs at one instant cost one
/// realization (Velocity for state-only outputs, Acceleration once "u" is needed).
class SimbodyPlant : public FreeFloatingPlant {
 public:
  /// The robot starts at `q0` (robot nq; empty: the model's default) moving with `v0`
  /// (robot nv; empty: at rest), payloads at their hold poses moving with their frames.
  /// Throws RobotModelError or std::invalid_argument naming the bad field.
  SimbodyPlant(std::string name, const RobotSetup& setup, Eigen::VectorXd q0 = {},
               Eigen::VectorXd v0 = {});
  ~SimbodyPlant() override;

  const RobotSetup& setup() const;
  /// Sizes of the whole continuous state's q and u groups (with the payloads').
  int num_state_q() const;
  int num_state_u() const;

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

  // The outputs of the contract that are not parts of the state (FreeFloatingPlant).
  void CalcQddM(const BlockContext& context, VectorRef y) const override;
  void CalcXddS(const BlockContext& context, VectorRef y) const override;
  void CalcMomentum(const BlockContext& context, VectorRef y) const override;
  void CalcKineticEnergy(const BlockContext& context, VectorRef y) const override;
  void CalcEePose(const BlockContext& context, VectorRef y) const override;
  void CalcEeVelocity(const BlockContext& context, VectorRef y) const override;
  void CalcEeAcceleration(const BlockContext& context, VectorRef y) const override;
  void CalcH(const BlockContext& context, MatrixMap y) const override;
  void CalcV(const BlockContext& context, VectorRef y) const override;
  void CalcJ(const BlockContext& context, MatrixMap y) const override;
  void CalcJBias(const BlockContext& context, VectorRef y) const override;
  void CalcHm(const BlockContext& context, MatrixMap y) const override;
  void CalcVm(const BlockContext& context, VectorRef y) const override;
  void CalcXTrue(const BlockContext& context, MatrixMap y) const override;
  void CalcPayloadPoses(const BlockContext& context, VectorRef y) const override;
  void CalcPayloadVelocities(const BlockContext& context, VectorRef y) const override;
  /// The grasp of payload k: lock where it is, with the rigid-capture impulse.
  void Grasp(int k, const BlockContext& pre, StateUpdate& next) const override;
  /// Frees payload k (its mobilizer unlocked) with no impulse.
  void Release(int k, const BlockContext& pre, StateUpdate& next) const override;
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
