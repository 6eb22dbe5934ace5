#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "plant/free_floating_plant.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The true free-floating space robot (the port contract of plant/free_floating_plant.h)
/// computed by MuJoCo 2.2 instead of Simbody: the same block as SimbodyPlant to a diagram,
/// so plant/make_plant.h can put either in its place. The robot is the MJCF of
/// plant/mujoco/mujoco_mjcf.h, queried in our coordinates (plant/mujoco/mujoco_coordinates.h); zero
/// gravity, no contact, no limits.
///
/// Continuous state (a layout of its own; MakeContinuousState builds one):
///  - "q" (nq), "u" (nv): the robot's q and v (plant/model/coordinates.h), nothing else;
///  - per payload, "pose_<payload>" (7) and "twist_<payload>" (6): while it flies free, its
///    frame P's pose [quaternion; position] and twist [w; v of P's origin] in W, integrated
///    here (plant/model/free_rigid_body.h; on a planar base it turns at a constant rate, as the
///    Simbody plant's Planar payload mobilizer); while it is held, frozen and unused.
/// Discrete state: "held_<payload>" (as SimbodyPlant) and "hold_<payload>" (7): X_FP,
/// the payload frame in its robot frame F while held, [quaternion; position] (m): first
/// Payload::pose, then where its last grasp caught it.
/// Events: "grasp_<payload>" holds it at X_FP = X_WF^-1 X_WP with the rigid-capture impulse
/// (v+ = v- + M^-1 J_P^T M_P (V_P - J_P v-), M the mass matrix of the robot holding it, J_P its
/// frame's Jacobian at P, M_P its spatial inertia, V_P its twist: momentum conserved);
/// "release_<payload>" starts its free flight where it is, with its frame's twist (no
/// impulse). A grasp of a held payload, or a release of a free one, changes nothing.
///
/// MuJoCo: every payload is a jointless body on its frame's body; each Context's scratch
/// holds a copy of the mjModel in which a held payload sits at its hold pose with its mass
/// and a free one is massless (body_mass, body_inertia, body_pos, body_quat and
/// body_subtreemass rewritten when the flags or hold poses change), and an mjData realized
/// once per context epoch: kinematics and velocities (mj_kinematics, mj_comPos, mj_comVel)
/// for state-only outputs, then mj_crb, mj_factorM, mj_rne and mj_solveM once "u" is read
/// (MuJoCo's qacc = M^-1 (u - qfrc_bias), no mj_forward). After the first evaluation nothing
/// allocates. A MuJoCo warning (e.g. a mass matrix too close to singular), an acceleration
/// beyond mjMAXVAL (1e10) or a zero base quaternion is a NumericalFailure.
///
/// Requires, on a planar base, that a payload which ever flies free keep its frame's z axis
/// along the plane normal (the arm's revolute axes along it, prismatic axes in the plane):
/// the motion for which both plants' planar payloads agree. Throws std::invalid_argument.
class MujocoPlant : public FreeFloatingPlant {
 public:
  /// The robot starts at `q0` (robot nq; empty: the model's default) moving with `v0`
  /// (robot nv; empty: at rest), payloads at their hold poses moving with their frames.
  /// Throws RobotModelError or std::invalid_argument naming the bad field.
  MujocoPlant(std::string name, const RobotSetup& setup, Eigen::VectorXd q0 = {},
              Eigen::VectorXd v0 = {});
  ~MujocoPlant() override;

  const RobotSetup& setup() const;

  /// A continuous state with the robot at (q, v) (robot nq, nv) and every payload at its
  /// hold pose (Payload::pose) moving with its frame; for Context::mutable_continuous_state.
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
  void CalcPayloadPoses(const BlockContext& context, VectorRef y) const override;
  void CalcPayloadVelocities(const BlockContext& context, VectorRef y) const override;
  void CalcH(const BlockContext& context, MatrixMap y) const override;
  void CalcV(const BlockContext& context, VectorRef y) const override;
  void CalcJ(const BlockContext& context, MatrixMap y) const override;
  void CalcJBias(const BlockContext& context, VectorRef y) const override;
  void CalcHm(const BlockContext& context, MatrixMap y) const override;
  void CalcVm(const BlockContext& context, VectorRef y) const override;
  void CalcXTrue(const BlockContext& context, MatrixMap y) const override;

  void Grasp(int k, const BlockContext& pre, StateUpdate& next) const override;
  void Release(int k, const BlockContext& pre, StateUpdate& next) const override;

  // The context's scratch realized, once per (q, v, payloads held): positions and velocities; then
  // the mass matrix, its factorization and MuJoCo's bias; then the accelerations under "u";
  // the task's Jacobian and bias; the true model (H, V, J, bias, eq. 46, x). The
  // accelerations, which depend on "u" too, once per context epoch.
  Scratch& Kinematics(const BlockContext& context) const;
  Scratch& Dynamics(const BlockContext& context) const;
  Scratch& Acceleration(const BlockContext& context) const;
  Scratch& Task(const BlockContext& context) const;
  Scratch& TrueModel(const BlockContext& context) const;
  // The scratch's model made to hold the context's held payloads at their hold poses;
  // whether that changed it.
  bool SyncPayloads(const BlockContext& context, Scratch& s) const;
  // The robot's (q, v) into the scratch's mjData, then its kinematics and velocities.
  void RunKinematics(Scratch& s, const Eigen::Ref<const Eigen::VectorXd>& q,
                     const Eigen::Ref<const Eigen::VectorXd>& v) const;
  // The payloads' pose and twist as they move with their frames in the scratch's data.
  void HeldPayloadState(const Scratch& s, int k, VectorRef pose, VectorRef twist) const;

  std::unique_ptr<Impl> impl_;
  const InputPort* u_ = nullptr;
  const StateGroup* q_ = nullptr;
  const StateGroup* v_ = nullptr;
  std::vector<const StateGroup*> pose_;
  std::vector<const StateGroup*> twist_;
  std::vector<const StateGroup*> hold_;
  std::vector<const DiscreteValue<bool>*> held_;
};

}  // namespace iac
