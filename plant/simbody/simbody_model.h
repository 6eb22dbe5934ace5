#pragma once

#include <memory>

#include <Eigen/Core>

#include "plant/model/reduced_dynamics.h"
#include "plant/model/robot_setup.h"
#include "plant/model/system_momentum.h"
#include "plant/model/task_kinematics.h"

namespace iac {

/// Model queries of a free-floating space robot (any base, any serial arm), for controllers
/// and estimators: the reduced joint-space dynamics of eq. (46), the task kinematics of eqs.
/// (47)-(48) with the generalized Jacobian, the generalized parameters x of eq. (13), the
/// momentum and the kinetic energy.
///
/// Built from a RobotSetup that may be wrong (the "nominal" model of a controller); its
/// payloads are held rigidly, whatever their schedule. It has its own Simbody system and is
/// independent of any plant's state: every query takes the configuration explicitly, in the
/// coordinates of plant/model/coordinates.h: q (robot().num_q()), v (robot().num_v()).
///
/// The model and its data, as in Pinocchio (Model / Data) and MuJoCo (mjModel / mjData): the
/// model (the Simbody system) is built once and never changes; every query writes only the
/// SimbodyModelData it is given (a Simbody State, re-realized only when q or v differ from
/// that data's previous query, and the workspaces). One model serves any number of callers
/// at once, each with its own data (one per context, one per thread): a block keeps its data
/// in its scratch. Data made by one model must not be passed to another (checked).
///
/// Heap allocation, after the first call with outputs sized by ReducedDynamics::Sized /
/// TaskKinematics::Sized: our code and the realization of a new (q, v) allocate nothing, but
/// Simbody's matrix operators allocate temporaries on every call. Measured with Simbody 3.7
/// for the paper's robot (tests/plant/simbody/simbody_model_test.cc):
///  - CalcReducedDynamics, CalcGeneralizedParameters: at a new (q, v), ~31 allocations
///    (calcM 19, calcResidualForceIgnoringConstraints 12; once per (q, v), shared by both
///    queries); none when (q, v) equals the previous query's.
///  - CalcTaskKinematics: ~19 allocations on every call (the station or frame Jacobian), plus
///    the ~31 above at a new (q, v), because it also needs H_ss^-1 H_sm for J*.
///  - CalcMomentum, CalcKineticEnergy: none.
class SimbodyModel;

/// The workspace of one caller's SimbodyModel queries (see SimbodyModel); made by
/// SimbodyModel::MakeData, movable, not copyable.
class SimbodyModelData {
 public:
  ~SimbodyModelData();
  SimbodyModelData(SimbodyModelData&&) noexcept;
  SimbodyModelData& operator=(SimbodyModelData&&) noexcept;

 private:
  friend class SimbodyModel;
  struct Impl;
  explicit SimbodyModelData(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class SimbodyModel {
 public:
  /// Throws RobotModelError (naming the field) if `setup` is invalid.
  explicit SimbodyModel(const RobotSetup& setup);
  ~SimbodyModel();
  SimbodyModel(SimbodyModel&&) noexcept;
  SimbodyModel& operator=(SimbodyModel&&) noexcept;

  const RobotSetup& setup() const;
  const RobotModel& robot() const { return setup().robot; }
  int num_joints() const;
  /// The base's velocity coordinates: 6, 3 or 0.
  int num_base_v() const;
  int num_q() const;
  int num_v() const;
  TaskKind task_kind() const { return setup().task.kind; }
  /// k, the task's rows.
  int task_dimension() const { return TaskDimension(task_kind()); }

  /// A workspace for the queries below, at no configuration yet.
  SimbodyModelData MakeData() const;

  /// H, V partitions and the reduced H_m, V_m of eq. (46) at (q, v).
  void CalcReducedDynamics(SimbodyModelData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v, ReducedDynamics* out) const;
  /// The task's pose, velocity, J_s, J_m, bias (eqs. 47-48) and J* at (q, v).
  void CalcTaskKinematics(SimbodyModelData& data, const Eigen::VectorXd& q,
                          const Eigen::VectorXd& v, TaskKinematics* out) const;
  /// The true x of eq. (13) at (q, v), size n (n + 1), in the estimator's layout: the
  /// column-major (n+1) x n matrix [M | b]^T, i.e. x = [m_1; b_1; m_2; b_2; ...] with m_i^T
  /// row i of M = H_m^-1 (eq. 8) and b = -H_m^-1 V_m (eq. 9). (The paper stacks
  /// [m_1; ...; m_n; b]; the estimator's C matrix of eq. 13 is permuted to match.)
  void CalcGeneralizedParameters(SimbodyModelData& data, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v, Eigen::VectorXd* x) const;

  /// The whole model's momentum about its centre of mass, and the centre of mass, in W.
  SystemMomentum CalcMomentum(SimbodyModelData& data, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v) const;
  /// Kinetic energy, J, at (q, v).
  double CalcKineticEnergy(SimbodyModelData& data, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v) const;

  /// x = [M | b]^T column-major (M n x n, b size n); x is resized to n (n + 1).
  static void PackGeneralizedParameters(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                                        Eigen::VectorXd* x);
  /// Inverse of PackGeneralizedParameters; x must have size n (n + 1) for some n >= 1.
  static void UnpackGeneralizedParameters(const Eigen::VectorXd& x, Eigen::MatrixXd* M,
                                          Eigen::VectorXd* b);

 private:
  friend class SimbodyModelData;
  struct Impl;
  /// The data's workspace, after checking that this model made it and that q and v have
  /// the robot's sizes; realized at (q, v).
  SimbodyModelData::Impl& At(SimbodyModelData& data, const char* query, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& v) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iac
