#include "blocks/control/joint_space_computed_torque.h"

#include <memory>
#include <stdexcept>

namespace iac {

class JointSpaceComputedTorque::Scratch : public BlockScratch {
 public:
  explicit Scratch(int n) : qdd_c(n) {}
  Eigen::VectorXd qdd_c;
};

JointSpaceComputedTorque::JointSpaceComputedTorque(std::string name, int num_joints)
    : JointSpaceComputedTorque(std::move(name),
                               Eigen::VectorXd::Constant(std::max(num_joints, 0), 4.0),
                               Eigen::VectorXd::Constant(std::max(num_joints, 0), 4.0)) {}

JointSpaceComputedTorque::JointSpaceComputedTorque(std::string name, const Eigen::VectorXd& k_p,
                                                   const Eigen::VectorXd& k_v)
    : LeafBlock(std::move(name)), n_(static_cast<int>(k_p.size())) {
  if (n_ == 0 || k_v.size() != k_p.size()) {
    throw std::invalid_argument("JointSpaceComputedTorque '" + path() +
                                "': k_p and k_v must have the same, nonzero size (the number of "
                                "joints); got " +
                                std::to_string(k_p.size()) + " and " + std::to_string(k_v.size()));
  }
  if (!k_p.allFinite() || !k_v.allFinite()) {
    throw std::invalid_argument("JointSpaceComputedTorque '" + path() +
                                "': k_p and k_v must be finite");
  }
  q_ = &DeclareInput("q", n_);
  v_ = &DeclareInput("v", n_);
  q_d_ = &DeclareInput("q_d", n_);
  v_d_ = &DeclareInput("v_d", n_);
  qdd_d_ = &DeclareInput("qdd_d", n_);
  H_ = &DeclareMatrixInput("H", n_, n_);
  V_ = &DeclareInput("V", n_);
  k_p_ = &DeclareParameter("k_p", k_p);
  k_v_ = &DeclareParameter("k_v", k_v);
  DeclareOutput("u", n_, &JointSpaceComputedTorque::CalcU);
}

void JointSpaceComputedTorque::CalcU(const BlockContext& context,
                                     Eigen::Ref<Eigen::VectorXd> u) const {
  auto& s = context.scratch<Scratch>();
  const Eigen::VectorXd& kp = k_p_->Eval(context);
  const Eigen::VectorXd& kv = k_v_->Eval(context);
  // Eq. (4): u = Hbar (qdd_d - k_v e_dot - k_p e) + Vbar.
  s.qdd_c = qdd_d_->Eval(context) - kv.cwiseProduct(v_->Eval(context) - v_d_->Eval(context)) -
            kp.cwiseProduct(q_->Eval(context) - q_d_->Eval(context));
  u = V_->Eval(context);
  u.noalias() += H_->EvalMatrix(context) * s.qdd_c;
}

std::unique_ptr<BlockScratch> JointSpaceComputedTorque::AllocateScratch() const {
  return std::make_unique<Scratch>(n_);
}

}  // namespace iac
