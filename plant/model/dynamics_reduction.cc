#include "plant/model/dynamics_reduction.h"

#include "framework/numerical_failure.h"

namespace iac {

DynamicsReduction::DynamicsReduction(int num_base_v, int num_joints)
    : nb_(num_base_v),
      n_(num_joints),
      h_m_llt_(num_joints),
      solved_sm_(Eigen::MatrixXd::Zero(num_base_v, num_joints)),
      M_inverse_(num_joints, num_joints),
      b_(num_joints) {}

void DynamicsReduction::Reduce(const Eigen::Ref<const Eigen::MatrixXd>& H,
                               const Eigen::Ref<const Eigen::VectorXd>& V, ReducedDynamics* out) {
  out->H_ss = H.topLeftCorner(nb_, nb_);
  out->H_sm = H.topRightCorner(nb_, n_);
  out->H_mm = H.bottomRightCorner(n_, n_);
  out->V_s = V.head(nb_);
  out->V_mq = V.tail(n_);
  out->H_m = out->H_mm;
  out->V_m = out->V_mq;
  if (nb_ == 3) {
    EliminateBase<3>(out);
  } else if (nb_ == 6) {
    EliminateBase<6>(out);
  } else if (nb_ > 0) {
    EliminateBase<Eigen::Dynamic>(out);
  }
  // Symmetric in exact arithmetic; remove round-off asymmetry for Cholesky users.
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < i; ++j) {
      const double mean = 0.5 * (out->H_m(i, j) + out->H_m(j, i));
      out->H_m(i, j) = mean;
      out->H_m(j, i) = mean;
    }
  }
}

template <int NB>
void DynamicsReduction::EliminateBase(ReducedDynamics* out) {
  const Eigen::LLT<Eigen::Matrix<double, NB, NB>> llt(out->H_ss);
  if (llt.info() != Eigen::Success) {
    throw NumericalFailure("the base's inertia H_ss is not positive definite");
  }
  solved_sm_ = out->H_sm;
  llt.solveInPlace(solved_sm_);
  Eigen::Matrix<double, NB, 1> solved_s = out->V_s;  // H_ss^-1 V_s
  llt.solveInPlace(solved_s);
  // eq. (46)
  out->H_m.noalias() -= out->H_sm.transpose() * solved_sm_;
  out->V_m.noalias() -= out->H_sm.transpose() * solved_s;
}

void DynamicsReduction::GeneralizedParameters(const ReducedDynamics& reduced, Eigen::VectorXd* x) {
  h_m_llt_.compute(reduced.H_m);
  if (h_m_llt_.info() != Eigen::Success) {
    throw NumericalFailure("the reduced inertia H_m is not positive definite");
  }
  M_inverse_.setIdentity();
  h_m_llt_.solveInPlace(M_inverse_);
  b_ = reduced.V_m;
  h_m_llt_.solveInPlace(b_);
  x->resize(n_ * (n_ + 1));
  for (int i = 0; i < n_; ++i) {
    for (int j = 0; j < n_; ++j) (*x)[i * (n_ + 1) + j] = M_inverse_(i, j);
    (*x)[i * (n_ + 1) + n_] = -b_[i];
  }
}

}  // namespace iac
