#pragma once

#include <memory>

#include <Eigen/Core>

#include "plant/dynamics_model.h"
#include "plant/model/robot_setup.h"

namespace iac {

/// The model queries of plant/dynamics_model.h on Simbody: the reference implementation of
/// DynamicsModel, with a Simbody system of its own (its payloads welded at Payload::pose).
/// Each caller's DynamicsModelData holds a Simbody State, re-realized only when q or v differ
/// from that data's previous query, and the workspaces.
///
/// Heap allocation, after the first call with outputs sized by ReducedDynamics::Sized /
/// TaskKinematics::Sized: our code and the realization of a new (q, v) allocate nothing, but
/// Simbody's matrix operators allocate temporaries on every call. Measured with Simbody 3.7
/// for the paper's robot (tests/plant/simbody/simbody_model_test.cc):
///  - CalcReducedDynamics, CalcGeneralizedParameters: at a new (q, v), ~31 allocations
///    (calcM 19, calcResidualForceIgnoringConstraints 12; once per (q, v), shared by both
///    queries); none when (q, v) equals the previous query's.
///  - CalcTaskKinematics: ~19 allocations on every call (the station or frame Jacobian);
///    CalcGeneralizedJacobian those and the ~31 above at a new (q, v) (J* needs H_ss^-1 H_sm).
///  - CalcMomentum, CalcKineticEnergy: none.
class SimbodyModel : public DynamicsModel {
 public:
  /// Throws RobotModelError (naming the field) if `setup` is invalid.
  explicit SimbodyModel(const RobotSetup& setup);
  ~SimbodyModel() override;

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
  /// The workspace (made by this model: DynamicsModel checked) realized at (q, v).
  Data& At(Workspace& workspace, const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iac
