#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/leaf_block.h"
#include "framework/state_update.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The true free-floating space robot as a block, whatever its engine: the port contract
/// that SimbodyPlant (plant/simbody/simbody_plant.h, the reference) and MujocoPlant
/// (plant/mujoco/mujoco_plant.h) both keep, written once, so that plant/make_plant.h can put
/// either in a diagram. Zero gravity, no force or torque ever on the base; the joint torques
/// act on the arm's joints. Coordinates as plant/model/coordinates.h: q (nq) and v (nv) of the
/// robot, base first; n joints, nb the base's velocity coordinates (6, 3 or 0), k the task's
/// rows.
///
/// Input "u": joint torques u_m (n; N m, or N for prismatic joints).
/// Discrete state: a flag "held_<payload>" per payload (an engine may add its own); events
/// "grasp_<payload>" at its grasp time (a rigid capture: the velocities jump so that it moves
/// with its frame and the total momentum is unchanged) and "release_<payload>" at its release
/// time (no impulse). A free payload flies with no force on it.
///
/// Outputs, in this order (in W; state only, Feedthrough::None, unless marked "feedthrough"):
///  - "q" (nq), "v" (nv): the robot's coordinates and velocities;
///  - "q_m", "qd_m" (n): joint angles and rates; "qdd_m" (n, feedthrough): the estimator's
///    measurement z of eq. (12);
///  - "x_s" (base q), "xd_s" (nb), "xdd_s" (nb, feedthrough): the base;
///  - "momentum": [angular about the system's centre of mass; linear] of robot plus every
///    payload (held or free): (L_z, p_x, p_y) on a planar base, (L; p) (6) otherwise; kg m^2/s
///    and kg m/s; "kinetic_energy" (1, J) of the same;
///  - "ee_pose" (task pose size), "ee_velocity" (k), "ee_acceleration" (k, feedthrough): the
///    task frame, in the task coordinates of plant/model/coordinates.h;
///  - the true model of the robot with the payloads it holds now (a free payload is not part
///    of it): "H" (nv x nv) and "V" (nv) of H vd + V = [0; u]; "J" (k x nv) and "J_bias" (k)
///    of the task; "H_m" (n x n) and "V_m" (n) of eq. (46); "x_true" ((n+1) x n: [M | b]^T,
///    eqs. 8-9). These cost a mass matrix (and a factorization) each time the state changes:
///    they are diagnostics;
///  - "payload_poses" (7 per payload: [quaternion; position] of each payload frame in W),
///    "payload_velocities" (6 per payload: [w; v of its frame origin] in W).
///
/// An engine declares "u" and its state, then DeclareOutputs(), and computes each output that
/// is not a part of the state in the Calc functions below.
class FreeFloatingPlant : public LeafBlock {
 public:
  int num_joints() const { return n_; }
  /// Sizes of the robot's q and v.
  int num_q() const { return nq_; }
  int num_v() const { return nv_; }
  int num_payloads() const { return payloads_; }

 protected:
  using VectorRef = Eigen::Ref<Eigen::VectorXd>;
  using MatrixMap = Eigen::Map<Eigen::MatrixXd>;

  /// The sizes of the ports, from `setup` (which the engine validates); `class_name` names
  /// the engine's class in messages.
  FreeFloatingPlant(std::string name, const char* class_name, const RobotSetup& setup);

  /// Throws std::invalid_argument naming the block if an initial q0 or v0 that is given
  /// (not empty) is not finite of the robot's nq or nv.
  void CheckInitialState(const Eigen::VectorXd& q0, const Eigen::VectorXd& v0) const;

  /// Declares every output of the contract, in its order. The robot's q and v are the heads
  /// of the continuous state groups `q` and `v` (an engine may keep more after them).
  void DeclareOutputs(const StateGroup& q, const StateGroup& v);

  /// Declares the events "grasp_<payload>" and "release_<payload>" of `payloads` (the
  /// setup's, in order) at their times, carried out by Grasp and Release.
  void DeclarePayloadEvents(const std::vector<Payload>& payloads);
  /// Payload k caught by its frame (the rigid-capture impulse), or let go (no impulse); each
  /// does nothing to a payload already in that state.
  virtual void Grasp(int k, const BlockContext& pre, StateUpdate& next) const = 0;
  virtual void Release(int k, const BlockContext& pre, StateUpdate& next) const = 0;

  virtual void CalcQddM(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcXddS(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcMomentum(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcKineticEnergy(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcEePose(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcEeVelocity(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcEeAcceleration(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcH(const BlockContext& context, MatrixMap y) const = 0;
  virtual void CalcV(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcJ(const BlockContext& context, MatrixMap y) const = 0;
  virtual void CalcJBias(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcHm(const BlockContext& context, MatrixMap y) const = 0;
  virtual void CalcVm(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcXTrue(const BlockContext& context, MatrixMap y) const = 0;
  virtual void CalcPayloadPoses(const BlockContext& context, VectorRef y) const = 0;
  virtual void CalcPayloadVelocities(const BlockContext& context, VectorRef y) const = 0;

 private:
  const char* class_name_;
  int n_, nq_, nv_, nbq_, nbv_, k_, pose_size_, payloads_;
  bool planar_;
};

}  // namespace iac
