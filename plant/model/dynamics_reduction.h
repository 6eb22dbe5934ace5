#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "plant/model/reduced_dynamics.h"

namespace iac {

/// Eqs. (46) and (8)-(9) from a robot's full dynamics H vd + V = [0; u], without allocating
/// after construction: the partitions, H_m = H_mm - H_ms H_ss^-1 H_sm,
/// V_m = V_mq - H_ms H_ss^-1 V_s (made exactly symmetric), and x = [M | b]^T with
/// M = H_m^-1, b = -H_m^-1 V_m. Shared by the model queries and the plant's true model.
class DynamicsReduction {
 public:
  /// For `num_base_v` base and `num_joints` joint velocity coordinates.
  DynamicsReduction(int num_base_v, int num_joints);

  /// `H` (nv x nv) and `V` (nv) at one state; writes every field of `out` (sized by
  /// ReducedDynamics::Sized). Throws NumericalFailure if H_ss is not positive definite.
  void Reduce(const Eigen::Ref<const Eigen::MatrixXd>& H,
              const Eigen::Ref<const Eigen::VectorXd>& V, ReducedDynamics* out);
  /// H_ss^-1 H_sm of the last Reduce (nb x n): the base's share of the joint inertia, for
  /// the generalized Jacobian J* = J_m - J_s H_ss^-1 H_sm.
  const Eigen::MatrixXd& base_solve() const { return solved_sm_; }
  /// x of eq. (13) from `reduced` (size n (n + 1)); throws NumericalFailure if H_m is not
  /// positive definite.
  void GeneralizedParameters(const ReducedDynamics& reduced, Eigen::VectorXd* x);

 private:
  /// Eq. (46)'s base elimination with an NB x NB factorization of H_ss (fixed-size for the
  /// free and planar bases, NB = 6 or 3: allocation-free and faster; Eigen::Dynamic else).
  template <int NB>
  void EliminateBase(ReducedDynamics* out);

  int nb_, n_;
  Eigen::LLT<Eigen::MatrixXd> h_m_llt_;
  Eigen::MatrixXd solved_sm_;  // H_ss^-1 H_sm
  Eigen::MatrixXd M_inverse_;
  Eigen::VectorXd b_;
};

}  // namespace iac
