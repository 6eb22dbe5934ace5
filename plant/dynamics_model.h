#pragma once

#include <memory>

#include <Eigen/Core>

#include "plant/model/reduced_dynamics.h"
#include "plant/model/robot_setup.h"
#include "plant/model/system_momentum.h"
#include "plant/model/task_kinematics.h"
#include "plant/plant_engine.h"

namespace iac {

class DynamicsModel;

/// The workspace of one caller's DynamicsModel queries, whatever the engine: made by
/// DynamicsModel::MakeData, movable, not copyable. It holds the engine's own workspace (a
/// Simbody State, an mjData, ...) behind DynamicsModelData::Workspace, and the model that
/// made it: a query with data of another model (or a moved-from data) throws.
class DynamicsModelData {
 public:
  /// What an engine keeps per caller (derived by each DynamicsModel implementation).
  class Workspace {
   public:
    virtual ~Workspace() = default;
  };

  ~DynamicsModelData();
  DynamicsModelData(DynamicsModelData&&) noexcept;
  DynamicsModelData& operator=(DynamicsModelData&&) noexcept;

 private:
  friend class DynamicsModel;
  DynamicsModelData(const DynamicsModel* owner, std::unique_ptr<Workspace> workspace);
  const DynamicsModel* owner_ = nullptr;
  std::unique_ptr<Workspace> workspace_;
};

/// The model queries of a free-floating space robot (any base, any serial arm) that
/// controllers and estimators use, on any engine: the reduced joint-space dynamics of eq.
/// (46), the task kinematics of eqs. (47)-(48) with the generalized Jacobian, the generalized
/// parameters x of eq. (13), the momentum and the kinetic energy. SimbodyModel
/// (plant/simbody/simbody_model.h) is the reference; MujocoDynamicsModel
/// (plant/mujoco/mujoco_dynamics_model.h) computes the same from MuJoCo;
/// plant/make_dynamics_model.h builds the one an engine names.
///
/// Built from a RobotSetup that may be wrong (the "nominal" model of a controller); its
/// payloads are held rigidly at Payload::pose, whatever their schedule. Independent of any
/// plant's state: every query takes the configuration explicitly, in the coordinates of
/// plant/model/coordinates.h: q (num_q()), v (num_v()).
///
/// The model and its data, as in Pinocchio (Model / Data) and MuJoCo (mjModel / mjData): the
/// model is built once and never changes (not copyable, not movable: share it by pointer);
/// every query writes only the DynamicsModelData it is given, so one model serves any number
/// of callers at once, each with its own data (one per context, one per thread). Data made by
/// one model must not be passed to another (checked).
///
/// Every query checks its arguments first and throws std::invalid_argument naming the model,
/// the query and the argument: data of another model, q or v of the wrong size or not finite,
/// a zero base quaternion, a null output. Outputs are resized to the robot's sizes (no
/// allocation when they already have them: ReducedDynamics::Sized, TaskKinematics::Sized).
/// An engine's numerical failure (H_ss or H_m not positive definite) is a NumericalFailure.
class DynamicsModel {
 public:
  virtual ~DynamicsModel();
  DynamicsModel(const DynamicsModel&) = delete;
  DynamicsModel& operator=(const DynamicsModel&) = delete;

  /// The engine that answers the queries.
  PlantEngine engine() const { return engine_; }
  /// "SimbodyModel", "MujocoDynamicsModel": how messages name the model.
  const char* class_name() const { return class_name_; }
  const RobotSetup& setup() const { return setup_; }
  const RobotModel& robot() const { return setup_.robot; }
  int num_joints() const { return num_joints_; }
  /// The base's velocity coordinates: 6, 3 or 0.
  int num_base_v() const { return num_base_v_; }
  int num_q() const { return num_q_; }
  int num_v() const { return num_v_; }
  TaskKind task_kind() const { return setup_.task.kind; }
  /// k, the task's rows.
  int task_dimension() const { return TaskDimension(task_kind()); }

  /// A workspace for the queries below, at no configuration yet.
  DynamicsModelData MakeData() const;

  /// H, V partitions and the reduced H_m, V_m of eq. (46) at (q, v).
  void CalcReducedDynamics(DynamicsModelData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, ReducedDynamics* out) const;
  /// The task's pose, velocity, J_s, J_m and bias (eqs. 47-48) at (q, v): no mass matrix.
  void CalcTaskKinematics(DynamicsModelData& data, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v, TaskKinematics* out) const;
  /// k x n, the generalized Jacobian J* = J_m - J_s H_ss^-1 H_sm at q (v only realizes the
  /// data): Xd = J* qd_m when the system's momentum is zero (free floating from rest); J_m
  /// for a fixed base. It costs the mass matrix, which CalcTaskKinematics does not.
  void CalcGeneralizedJacobian(DynamicsModelData& data, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v, Eigen::MatrixXd* J_star) const;
  /// The true x of eq. (13) at (q, v), size n (n + 1), in the estimator's layout: the
  /// column-major (n+1) x n matrix [M | b]^T, i.e. x = [m_1; b_1; m_2; b_2; ...] with m_i^T
  /// row i of M = H_m^-1 (eq. 8) and b = -H_m^-1 V_m (eq. 9). (The paper stacks
  /// [m_1; ...; m_n; b]; the estimator's C matrix of eq. 13 is permuted to match.)
  void CalcGeneralizedParameters(DynamicsModelData& data, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v, Eigen::VectorXd* x) const;
  /// The whole model's momentum about its centre of mass, and the centre of mass, in W.
  SystemMomentum CalcMomentum(DynamicsModelData& data, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v) const;
  /// Kinetic energy, J, at (q, v).
  double CalcKineticEnergy(DynamicsModelData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v) const;

  /// x = [M | b]^T column-major (M n x n, b size n); x is resized to n (n + 1).
  static void PackGeneralizedParameters(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                                        Eigen::VectorXd* x);
  /// Inverse of PackGeneralizedParameters; x must have size n (n + 1) for some n >= 1.
  static void UnpackGeneralizedParameters(const Eigen::VectorXd& x, Eigen::MatrixXd* M,
                                          Eigen::VectorXd* b);

 protected:
  using Workspace = DynamicsModelData::Workspace;

  /// Validates `setup` (RobotSetup::Validate: throws RobotModelError naming the field) and
  /// keeps it; `class_name` names the implementation in messages.
  DynamicsModel(const RobotSetup& setup, PlantEngine engine, const char* class_name);

  /// The engine's part of each query, after the checks above: `workspace` is one this model
  /// made with MakeWorkspace, q and v have the robot's sizes and are finite, and the outputs
  /// have the robot's sizes.
  virtual std::unique_ptr<Workspace> MakeWorkspace() const = 0;
  virtual void DoCalcReducedDynamics(Workspace& workspace, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& v, ReducedDynamics* out) const = 0;
  virtual void DoCalcTaskKinematics(Workspace& workspace, const Eigen::VectorXd& q,
                                    const Eigen::VectorXd& v, TaskKinematics* out) const = 0;
  virtual void DoCalcGeneralizedJacobian(Workspace& workspace, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v,
                                         Eigen::MatrixXd* J_star) const = 0;
  virtual void DoCalcGeneralizedParameters(Workspace& workspace, const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& v, Eigen::VectorXd* x) const = 0;
  virtual SystemMomentum DoCalcMomentum(Workspace& workspace, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v) const = 0;
  virtual double DoCalcKineticEnergy(Workspace& workspace, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& v) const = 0;

 private:
  /// The data's workspace, after checking that this model made it and that q and v have
  /// the robot's sizes, are finite, and a free base's quaternion is not zero.
  Workspace& Checked(DynamicsModelData& data, const char* query, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& v) const;
  /// Throws naming the model and the query if `out` is null.
  void CheckOutput(const void* out, const char* query) const;

  RobotSetup setup_;
  PlantEngine engine_;
  const char* class_name_;
  int num_joints_, num_base_v_, num_q_, num_v_;
};

}  // namespace iac
