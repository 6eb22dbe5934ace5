#pragma once

#include <memory>

#include <Eigen/Core>

#include "plant/dynamics_model.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The model queries of plant/dynamics_model.h on MuJoCo 2.2: the same numbers as
/// SimbodyModel (tested to 1e-9 on every shipped robot), from the MJCF of
/// plant/mujoco/mujoco_mjcf.h with every payload of the setup held (a jointless body on its
/// frame's body at Payload::pose, whatever its schedule), queried in our coordinates
/// (plant/mujoco/mujoco_coordinates.h: v = T qvel):
///  - H = T M_mujoco T^T (mj_crb, mj_fullM) and V = T qfrc_bias (mj_rne at qacc = 0), then
///    the partitions and eq. (46) by DynamicsReduction, as SimbodyModel;
///  - the task's pose and velocity from the body's xpos, xmat and cvel; J = [J_s, J_m] from
///    mj_jac at the task frame's origin; the bias J_dot v as that point's acceleration at zero
///    generalized acceleration (mj_rnePostConstraint's cacc, made classical); J* = J_m - J_s
///    H_ss^-1 H_sm;
///  - x of eq. (13) from H_m and V_m; the momentum about the centre of mass from
///    mj_subtreeVel of the world body; the kinetic energy 0.5 qvel^T M qvel (mj_mulM).
///
/// Each caller's DynamicsModelData holds an mjData (about 0.4 MB) and fixed-size workspaces,
/// realized in stages only when q or v differ from that data's previous query: positions and
/// velocities (mj_kinematics, mj_comPos, mj_comVel), then the mass matrix, then the bias and
/// eq. (46), then the task's Jacobian and bias. After MakeData, queries allocate nothing
/// (MuJoCo works in its mjData's arena), except error messages.
class MujocoDynamicsModel : public DynamicsModel {
 public:
  /// Writes and loads the MJCF. Throws RobotModelError naming the field if `setup` is
  /// invalid, and with MuJoCo's message if MuJoCo rejects the model.
  explicit MujocoDynamicsModel(const RobotSetup& setup);
  ~MujocoDynamicsModel() override;

 private:
  struct Impl;
  struct Data;
  std::unique_ptr<Workspace> MakeWorkspace() const override;
  void DoCalcReducedDynamics(Workspace& workspace, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& v, ReducedDynamics* out) const override;
  void DoCalcTaskKinematics(Workspace& workspace, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, TaskKinematics* out) const override;
  void DoCalcGeneralizedJacobian(Workspace& workspace, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v, Eigen::MatrixXd* J_star) const override;
  void DoCalcGeneralizedParameters(Workspace& workspace, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& v, Eigen::VectorXd* x) const override;
  SystemMomentum DoCalcMomentum(Workspace& workspace, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v) const override;
  double DoCalcKineticEnergy(Workspace& workspace, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& v) const override;
  /// The workspace (made by this model: DynamicsModel checked) with its positions and
  /// velocities at (q, v).
  Data& At(Workspace& workspace, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iac
