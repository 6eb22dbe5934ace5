#pragma once

#include <memory>

#include <Eigen/Core>

#include "plant/end_effector_kinematics.h"
#include "plant/reduced_dynamics.h"
#include "plant/robot_parameters.h"

namespace iac {

/// Model queries of a planar free-floating space robot, for controllers and estimators:
/// the reduced joint-space dynamics of eq. (46), the end-effector kinematics of eqs.
/// (47)-(48) with the generalized Jacobian, and the generalized parameters x of eq. (13).
///
/// Built from a parameter set that may be wrong (the "nominal" model); a payload with
/// payload_mass > 0 is rigidly attached at the tip. It has its own Simbody system and is
/// independent of any plant's state: every query takes the configuration explicitly.
///
/// Coordinates (all queries): q = [theta, x, y, q_m(1..n)] (rad, m, m, rad: base attitude,
/// base centre-of-mass position in the inertial frame, joint angles), v = dq/dt.
///
/// Queries are const but use a mutable Simbody State inside (re-realized only when q or v
/// differ from the previous query's): one FreeFloatingModel must not be queried from two
/// threads at once.
///
/// Heap allocation, after the first call with outputs sized by ReducedDynamics::Sized /
/// EndEffectorKinematics::Sized: our code and the realization of a new (q, v) allocate
/// nothing, but Simbody's matrix operators allocate temporaries on every call. Measured with
/// Simbody 3.7 for the paper's robot (tests/plant/free_floating_model_test.cc):
///  - CalcReducedDynamics, CalcGeneralizedParameters: at a new (q, v), ~31 allocations
///    (calcM 19, calcResidualForceIgnoringConstraints 12; once per (q, v), shared by both
///    queries); none when (q, v) equals the previous query's.
///  - CalcEndEffector: ~19 allocations on every call (calcStationJacobian), plus the ~31
///    above at a new (q, v), because it also needs H_ss^-1 H_sm for J*.
///  - CalcMomentum, CalcKineticEnergy: none.
class FreeFloatingModel {
 public:
  /// Throws std::invalid_argument (naming the field) if `nominal` is invalid.
  explicit FreeFloatingModel(const RobotParameters& nominal);
  ~FreeFloatingModel();
  FreeFloatingModel(FreeFloatingModel&&) noexcept;
  FreeFloatingModel& operator=(FreeFloatingModel&&) noexcept;

  int num_joints() const;
  /// 3 + num_joints().
  int num_coordinates() const { return 3 + num_joints(); }
  const RobotParameters& parameters() const;

  /// H, V partitions and the reduced H_m, V_m of eq. (46) at (q, v).
  void CalcReducedDynamics(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                           ReducedDynamics* out) const;
  /// Tip position, velocity, J_s, J_m, bias (eqs. 47-48) and J* at (q, v).
  void CalcEndEffector(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                       EndEffectorKinematics* out) const;
  /// The true x of eq. (13) at (q, v), size n (n + 1), in the project's layout: the
  /// row-wise flatten of the n x (n+1) matrix [M | b] with M = H_m^-1 (kg^-1 m^-2) and
  /// b = -H_m^-1 V_m (rad/s^2), i.e. x = [m_1; b_1; m_2; b_2; ...] where m_i^T is row i
  /// of M (eq. 8). (The paper stacks [m_1; ...; m_n; b]; the estimator's C matrix of
  /// eq. 13 is permuted to match, see PackGeneralizedParameters.)
  void CalcGeneralizedParameters(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                 Eigen::VectorXd* x) const;

  /// Linear momentum (p_x, p_y, kg m/s) and angular momentum about the inertial origin
  /// (L_z, kg m^2/s) of the whole model (robot and rigid payload) at (q, v).
  Eigen::Vector3d CalcMomentum(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;
  /// Kinetic energy, J, at (q, v).
  double CalcKineticEnergy(const Eigen::VectorXd& q, const Eigen::VectorXd& v) const;

  /// x = row-wise flatten of [M | b] (M n x n, b size n); x is resized to n (n + 1).
  static void PackGeneralizedParameters(const Eigen::MatrixXd& M, const Eigen::VectorXd& b,
                                        Eigen::VectorXd* x);
  /// Inverse of PackGeneralizedParameters; x must have size n (n + 1) for n = M's size.
  static void UnpackGeneralizedParameters(const Eigen::VectorXd& x, Eigen::MatrixXd* M,
                                          Eigen::VectorXd* b);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace iac
